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

template <class V, class C>
Status atlas_camera_parameters(V& v, C& c) {
  auto scope = v.scope("atlas_camera_parameters", "ISO/IEC 23090-5 H.7.3.6.2.2");
  TRY(v.u(8, "acp_camera_model", c.acp_camera_model));
  if (c.acp_camera_model == 0 || c.acp_camera_model > 1)
    v.diagnose(Severity::warning, "reserved-value",
               "acp_camera_model " + std::to_string(c.acp_camera_model) +
                   (c.acp_camera_model == 0 ? " is unspecified" : " is reserved"));
  if (c.acp_camera_model == 1) {
    TRY(v.u(1, "acp_scale_enabled_flag", c.acp_scale_enabled_flag));
    TRY(v.u(1, "acp_offset_enabled_flag", c.acp_offset_enabled_flag));
    TRY(v.u(1, "acp_rotation_enabled_flag", c.acp_rotation_enabled_flag));
    if (c.acp_scale_enabled_flag) {
      for (unsigned d = 0; d < 3; ++d)
        TRY(v.u(32, Name("acp_scale_on_axis", d), c.acp_scale_on_axis[d]));
    }
    if (c.acp_offset_enabled_flag) {
      for (unsigned d = 0; d < 3; ++d)
        TRY(v.u(32, Name("acp_offset_on_axis", d), c.acp_offset_on_axis[d]));
    }
    if (c.acp_rotation_enabled_flag) {
      TRY(v.u(16, "acp_rotation_qx", c.acp_rotation_qx));
      TRY(v.u(16, "acp_rotation_qy", c.acp_rotation_qy));
      TRY(v.u(16, "acp_rotation_qz", c.acp_rotation_qz));
    }
  }
  return {};
}

template <class V, class E>
Status aaps_vpcc_extension(V& v, E& e) {
  auto scope = v.scope("aaps_vpcc_extension", "ISO/IEC 23090-5 H.7.3.6.2.1");
  TRY(v.u(1, "aaps_vpcc_camera_parameters_present_flag",
          e.aaps_vpcc_camera_parameters_present_flag));
  if (e.aaps_vpcc_camera_parameters_present_flag) TRY(atlas_camera_parameters(v, e.acp));
  return {};
}

// The RBSP of NAL_AAPS (nal_unit_type 47).
template <class V, class A>
Status atlas_adaptation_parameter_set_rbsp(V& v, A& a) {
  auto scope = v.scope("atlas_adaptation_parameter_set_rbsp", "ISO/IEC 23090-5 8.3.6.3");
  TRY(v.ue("aaps_atlas_adaptation_parameter_set_id", a.aaps_atlas_adaptation_parameter_set_id));
  if (a.aaps_atlas_adaptation_parameter_set_id > 63)
    v.diagnose(Severity::error, "parameter-set-id-range",
               "aaps_atlas_adaptation_parameter_set_id shall be in 0..63");
  TRY(v.u(1, "aaps_log2_max_afoc_present_flag", a.aaps_log2_max_afoc_present_flag));
  if (a.aaps_log2_max_afoc_present_flag) {
    TRY(v.ue("aaps_log2_max_atlas_frame_order_cnt_lsb_minus4",
             a.aaps_log2_max_atlas_frame_order_cnt_lsb_minus4));
    if (a.aaps_log2_max_atlas_frame_order_cnt_lsb_minus4 > 12)
      v.diagnose(Severity::error, "value-range",
                 "aaps_log2_max_atlas_frame_order_cnt_lsb_minus4 shall be in 0..12");
  }
  TRY(v.u(1, "aaps_extension_present_flag", a.aaps_extension_present_flag));
  if (a.aaps_extension_present_flag) {
    TRY(v.u(1, "aaps_vpcc_extension_present_flag", a.aaps_vpcc_extension_present_flag));
    TRY(v.u(1, "aaps_miv_extension_present_flag", a.aaps_miv_extension_present_flag));
    TRY(v.u(6, "aaps_extension_6bits", a.aaps_extension_6bits));
  }
  if (a.aaps_vpcc_extension_present_flag) TRY(aaps_vpcc_extension(v, a.vpcc));
  if (a.aaps_miv_extension_present_flag) {
    // ISO/IEC 23090-12 defines it; what follows cannot be parsed without it.
    v.diagnose(Severity::info, "miv-extension-not-parsed",
               "aaps_miv_extension is kept as bits, not parsed; so is what follows it");
    TRY(extension_data_flags(v, "aaps_miv_extension_bit", a.aaps_miv_extension_bits));
  } else if (a.aaps_extension_6bits) {
    TRY(extension_data_flags(v, "aaps_extension_data_flag", a.aaps_extension_data_flag));
  }
  return v.rbsp_trailing_bits();
}

}  // namespace v3c
