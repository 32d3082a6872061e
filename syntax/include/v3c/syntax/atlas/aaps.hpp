// atlas_adaptation_parameter_set_rbsp (ISO/IEC 23090-5 8.3.6.3) with its V-PCC extension
// aaps_vpcc_extension (H.7.3.6.2.1) and atlas_camera_parameters (H.7.3.6.2.2); the MIV
// extension is recognised and kept as bits, as in the ASPS and AFPS.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct AtlasCameraParameters {
  uint8_t acp_camera_model = 0;
  bool acp_scale_enabled_flag = false;
  bool acp_offset_enabled_flag = false;
  bool acp_rotation_enabled_flag = false;
  std::array<uint32_t, 3> acp_scale_on_axis{};  // u(32), by axis d
  // i(32) and i(16): the coded two's complement bits, visited as u(n) (the visitors have no i(n));
  // the signed values are offset_on_axis(d) and rotation_qx() ...
  std::array<uint32_t, 3> acp_offset_on_axis{};
  uint16_t acp_rotation_qx = 0;
  uint16_t acp_rotation_qy = 0;
  uint16_t acp_rotation_qz = 0;

  int32_t offset_on_axis(unsigned d) const {
    return static_cast<int32_t>(acp_offset_on_axis.at(d));
  }
  int16_t rotation_qx() const { return static_cast<int16_t>(acp_rotation_qx); }
  int16_t rotation_qy() const { return static_cast<int16_t>(acp_rotation_qy); }
  int16_t rotation_qz() const { return static_cast<int16_t>(acp_rotation_qz); }
};

struct AapsVpccExtension {
  bool aaps_vpcc_camera_parameters_present_flag = false;
  AtlasCameraParameters acp;
};

struct AtlasAdaptationParameterSet {
  uint32_t aaps_atlas_adaptation_parameter_set_id = 0;
  bool aaps_log2_max_afoc_present_flag = false;
  uint32_t aaps_log2_max_atlas_frame_order_cnt_lsb_minus4 = 0;
  bool aaps_extension_present_flag = false;
  bool aaps_vpcc_extension_present_flag = false;
  bool aaps_miv_extension_present_flag = false;
  uint8_t aaps_extension_6bits = 0;
  AapsVpccExtension vpcc;
  std::vector<uint8_t> aaps_miv_extension_bits;  // not parsed: the bits up to the trailing bits
  std::vector<uint8_t> aaps_extension_data_flag;
};

// The RBSP of NAL_AAPS (nal_unit_type 47).
template <class V, class A>
Status atlas_adaptation_parameter_set_rbsp(V& v, A& a);

}  // namespace v3c
