// v3c_parameter_set (ISO/IEC 23090-5 8.3.4.1) with both framings of its extensions: the first
// edition's vps_extension_8bits followed by opaque data bytes, and the typed list of the second
// edition (vps_extension_count, then type, length and payload per extension) used by V-DMC.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/v3c/names.hpp"
#include "v3c/syntax/v3c/packing_information.hpp"
#include "v3c/syntax/v3c/profile_tier_level.hpp"
#include "v3c/syntax/v3c/video_component_information.hpp"
#include "v3c/syntax/v3c/vps_vdmc_extension.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

enum VpsExtensionType : uint8_t {
  VPS_EXT_PACKED = 1,
  VPS_EXT_MIV = 2,
  VPS_EXT_MIV2 = 3,
  VPS_EXT_VDMC = 4,
};

struct VpsAtlas {
  uint8_t vps_atlas_id = 0;
  uint32_t vps_frame_width = 0;
  uint32_t vps_frame_height = 0;
  uint8_t vps_map_count_minus1 = 0;
  bool vps_multiple_map_streams_present_flag = false;
  std::vector<uint8_t> vps_map_absolute_coding_enabled_flag;  // [map index]
  std::vector<uint32_t> vps_map_predictor_index_diff;         // [map index]
  bool vps_auxiliary_video_present_flag = false;
  bool vps_occupancy_video_present_flag = false;
  bool vps_geometry_video_present_flag = false;
  bool vps_attribute_video_present_flag = false;
  OccupancyInformation occupancy;
  GeometryInformation geometry;
  AttributeInformation attribute;
};

struct VpsExtension {
  uint8_t vps_extension_type = 0;
  uint16_t vps_extension_length = 0;  // bytes of the payload
  VpsPackedVideoExtension packed;     // VPS_EXT_PACKED
  VpsVdmcExtension vdmc;              // VPS_EXT_VDMC
  Bytes vps_extension_data_byte;      // any other type: not parsed
};

struct V3cParameterSet {
  ProfileTierLevel ptl;
  uint8_t vps_v3c_parameter_set_id = 0;
  uint8_t vps_reserved_zero_8bits = 0;
  uint8_t vps_atlas_count_minus1 = 0;
  std::vector<VpsAtlas> atlases;  // by atlas index k; vps_atlas_id gives j
  bool vps_extension_present_flag = false;
  // Typed (second edition): vps_extension_count. First edition: vps_extension_8bits.
  uint8_t vps_extension_count = 0;
  uint32_t vps_extension_length_minus1 = 0;
  bool typed_extensions = true;
  std::vector<VpsExtension> extensions;  // typed framing
  Bytes vps_extension_data_byte;         // first-edition framing

  const VpsExtension* find_extension(uint8_t type) const {
    for (const auto& e : extensions)
      if (e.vps_extension_type == type) return &e;
    return nullptr;
  }
  const VpsAtlas* find_atlas(unsigned atlas_id) const {
    for (const auto& a : atlases)
      if (a.vps_atlas_id == atlas_id) return &a;
    return nullptr;
  }
};

// Whether the extension bytes that follow are a typed list: `count` entries of type, length and
// payload that tile the signalled length exactly. Looks ahead without moving the reader. With a
// count of 0 nothing tells the framings apart, and `prefer_typed` decides.
bool looks_like_typed_vps_extensions(const BitReader& at_count, bool prefer_typed);

namespace detail {
// The number of attribute frame sizes the V-DMC extension signals for atlas k.
template <class S>
unsigned attribute_nominal_frame_size_count(const S& s, size_t ext_index, size_t k,
                                            bool consistent) {
  unsigned n = 0;
  const auto& atlas = s.atlases[k];
  if (atlas.vps_attribute_video_present_flag) {
    n = atlas.attribute.ai_attribute_count;
  } else {
    for (size_t e = 0; e < ext_index; ++e) {
      const auto& ext = s.extensions[e];
      if (ext.vps_extension_type != VPS_EXT_PACKED || k >= ext.packed.packing.size()) continue;
      if (ext.packed.vps_packed_video_present_flag[k] &&
          ext.packed.packing[k].pin_attribute_present_flag)
        n = ext.packed.packing[k].pin_attribute_count;
    }
  }
  return consistent && n > 1 ? 1 : n;
}
}  // namespace detail

template <class V, class A>
Status vps_atlas(V& v, A& a);

template <class V, class S>
Status v3c_parameter_set(V& v, S& s);

}  // namespace v3c
