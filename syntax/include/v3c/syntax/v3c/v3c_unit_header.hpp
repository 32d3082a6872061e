// V3C unit header, ISO/IEC 23090-5 8.3.2.2 (V-DMC unit types from ISO/IEC 23090-29).
#pragma once

#include <cstdint>

#include "v3c/syntax/v3c/names.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

enum V3cUnitType : uint8_t {
  V3C_VPS = 0,
  V3C_AD = 1,
  V3C_OVD = 2,
  V3C_GVD = 3,
  V3C_AVD = 4,
  V3C_PVD = 5,
  V3C_CAD = 6,
  V3C_BMD = 7,
  V3C_ADD = 8,
};

constexpr bool has_parameter_set_id(uint64_t t) { return t >= V3C_AD && t <= V3C_ADD; }
constexpr bool has_atlas_id(uint64_t t) { return has_parameter_set_id(t) && t != V3C_CAD; }
constexpr bool is_video_unit(uint64_t t) {
  return t == V3C_OVD || t == V3C_GVD || t == V3C_AVD || t == V3C_PVD;
}
constexpr bool is_nal_sample_stream_unit(uint64_t t) {
  return t == V3C_AD || t == V3C_CAD || t == V3C_BMD || t == V3C_ADD;
}
constexpr bool is_reserved_unit_type(uint64_t t) { return t > V3C_ADD; }

struct V3cUnitHeader {
  uint8_t vuh_unit_type = 0;
  uint8_t vuh_v3c_parameter_set_id = 0;
  uint8_t vuh_atlas_id = 0;
  uint8_t vuh_attribute_index = 0;
  uint8_t vuh_attribute_partition_index = 0;
  uint8_t vuh_map_index = 0;
  bool vuh_auxiliary_video_flag = false;
  uint32_t vuh_reserved_zero_bits = 0;  // 12, 17, 23 or 27 bits, by unit type

  bool operator==(const V3cUnitHeader&) const = default;
};

constexpr unsigned reserved_header_bits(uint64_t unit_type) {
  switch (unit_type) {
    case V3C_AVD:
      return 0;
    case V3C_GVD:
      return 12;
    case V3C_OVD:
    case V3C_AD:
    case V3C_PVD:
    case V3C_BMD:
    case V3C_ADD:
      return 17;
    case V3C_CAD:
      return 23;
    default:
      return 27;
  }
}

template <class V, class H>
Status v3c_unit_header(V& v, H& h);

}  // namespace v3c
