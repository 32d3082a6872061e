// The descriptor of hevc_vps.hpp and its instantiations.
#include "v3c/syntax/video/hevc_vps.hpp"

namespace v3c {

template <class V, class P>
Status hevc_video_parameter_set_rbsp(V& v, P& p) {
  auto scope = v.scope("video_parameter_set_rbsp", "ITU-T H.265 7.3.2.1");
  TRY(v.u(4, "vps_video_parameter_set_id", p.vps_video_parameter_set_id));
  TRY(v.u(1, "vps_base_layer_internal_flag", p.vps_base_layer_internal_flag));
  TRY(v.u(1, "vps_base_layer_available_flag", p.vps_base_layer_available_flag));
  TRY(v.u(6, "vps_max_layers_minus1", p.vps_max_layers_minus1));
  TRY(v.u(3, "vps_max_sub_layers_minus1", p.vps_max_sub_layers_minus1));
  if (p.vps_max_sub_layers_minus1 > 6) return v.fail("vps_max_sub_layers_minus1 shall be in 0..6");
  TRY(v.u(1, "vps_temporal_id_nesting_flag", p.vps_temporal_id_nesting_flag));
  TRY(v.reserved(16, "vps_reserved_0xffff_16bits", p.vps_reserved_0xffff_16bits, 0xffff));
  TRY(hevc_profile_tier_level(v, p.profile_tier_level, true, p.vps_max_sub_layers_minus1));
  TRY(v.u(1, "vps_sub_layer_ordering_info_present_flag",
          p.vps_sub_layer_ordering_info_present_flag));
  const unsigned sub_layers = p.vps_max_sub_layers_minus1 + 1u;
  TRY(v.resize(p.sub_layer_ordering, sub_layers, 0, "vps_max_sub_layers_minus1"));
  for (unsigned i = p.vps_sub_layer_ordering_info_present_flag ? 0 : sub_layers - 1; i < sub_layers;
       ++i) {
    auto& o = p.sub_layer_ordering[i];
    TRY(v.ue(Name("vps_max_dec_pic_buffering_minus1", i), o.vps_max_dec_pic_buffering_minus1));
    TRY(v.ue(Name("vps_max_num_reorder_pics", i), o.vps_max_num_reorder_pics));
    TRY(v.ue(Name("vps_max_latency_increase_plus1", i), o.vps_max_latency_increase_plus1));
  }
  TRY(v.u(6, "vps_max_layer_id", p.vps_max_layer_id));
  TRY(v.ue("vps_num_layer_sets_minus1", p.vps_num_layer_sets_minus1));
  if (p.vps_num_layer_sets_minus1 > 1023)
    return v.fail("vps_num_layer_sets_minus1 shall be in 0..1023");
  const unsigned layers = p.vps_max_layer_id + 1u;
  TRY(v.resize(p.layer_id_included_flag, p.vps_num_layer_sets_minus1, layers,
               "vps_num_layer_sets_minus1"));
  for (unsigned i = 1; i <= p.vps_num_layer_sets_minus1; ++i) {
    auto& flags = p.layer_id_included_flag[i - 1];
    TRY(v.resize(flags, layers, 1, "vps_max_layer_id"));
    for (unsigned j = 0; j < layers; ++j)
      TRY(v.u(1, Name("layer_id_included_flag", i, j), flags[j]));
  }
  TRY(v.u(1, "vps_timing_info_present_flag", p.vps_timing_info_present_flag));
  if (p.vps_timing_info_present_flag) {
    TRY(v.u(32, "vps_num_units_in_tick", p.vps_num_units_in_tick));
    TRY(v.u(32, "vps_time_scale", p.vps_time_scale));
    TRY(v.u(1, "vps_poc_proportional_to_timing_flag", p.vps_poc_proportional_to_timing_flag));
    if (p.vps_poc_proportional_to_timing_flag)
      TRY(v.ue("vps_num_ticks_poc_diff_one_minus1", p.vps_num_ticks_poc_diff_one_minus1));
    TRY(v.ue("vps_num_hrd_parameters", p.vps_num_hrd_parameters));
    if (p.vps_num_hrd_parameters > p.vps_num_layer_sets_minus1 + 1)
      return v.fail("vps_num_hrd_parameters shall be at most vps_num_layer_sets_minus1 + 1");
    TRY(v.resize(p.hrd, p.vps_num_hrd_parameters, 2, "vps_num_hrd_parameters"));
    for (unsigned i = 0; i < p.vps_num_hrd_parameters; ++i) {
      auto& h = p.hrd[i];
      TRY(v.ue(Name("hrd_layer_set_idx", i), h.hrd_layer_set_idx));
      if (i > 0) {
        TRY(v.u(1, Name("cprms_present_flag", i), h.cprms_present_flag));
      } else {
        TRY(v.infer(Name("cprms_present_flag", i), h.cprms_present_flag, 1));
      }
      TRY(hevc_hrd_parameters(v, h.hrd_parameters, h.cprms_present_flag,
                              p.vps_max_sub_layers_minus1));
    }
  }
  TRY(v.u(1, "vps_extension_flag", p.vps_extension_flag));
  if (p.vps_extension_flag) {
    v.diagnose(Severity::info, "extension-not-parsed",
               "vps_extension (multi-layer HEVC) is kept as vps_extension_data_flag bits");
    TRY(extension_data_flags(v, "vps_extension_data_flag", p.vps_extension_data_flag));
  }
  return v.rbsp_trailing_bits();
}

template Status hevc_video_parameter_set_rbsp(Measurer&, HevcVps&);
template Status hevc_video_parameter_set_rbsp(Reader&, HevcVps&);
template Status hevc_video_parameter_set_rbsp(Writer&, HevcVps&);
template Status hevc_video_parameter_set_rbsp(Writer&, const HevcVps&);

}  // namespace v3c
