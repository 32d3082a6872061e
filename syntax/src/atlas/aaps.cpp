// The descriptors of aaps.hpp and their instantiations.
#include "v3c/syntax/atlas/aaps.hpp"

namespace v3c {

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

template Status atlas_adaptation_parameter_set_rbsp(Measurer&, const AtlasAdaptationParameterSet&);
template Status atlas_adaptation_parameter_set_rbsp(Reader&, AtlasAdaptationParameterSet&);
template Status atlas_adaptation_parameter_set_rbsp(Writer&, AtlasAdaptationParameterSet&);
template Status atlas_adaptation_parameter_set_rbsp(Writer&, const AtlasAdaptationParameterSet&);

}  // namespace v3c
