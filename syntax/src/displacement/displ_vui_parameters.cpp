// The descriptors of displ_vui_parameters.hpp and their instantiations.
#include "v3c/syntax/displacement/displ_vui_parameters.hpp"

namespace v3c {

// `k` is 0 for the NAL, 1 for the CL parameters of sub-layer `i`.
template <class V, class S>
Status displ_hrd_sub_layer_parameters(V& v, S& s, unsigned k, size_t i, uint32_t cnt_minus1) {
  auto scope = v.scope(Name("displ_hrd_sub_layer_parameters", k, i), "ISO/IEC 23090-29 J.13.2.3");
  const uint64_t count = uint64_t{cnt_minus1} + 1;
  TRY(v.resize(s.dhrd_bit_rate_value_minus1, count, 3, "dhrd_cdispld_cnt_minus1"));
  TRY(v.resize(s.dhrd_cdisplb_size_value_minus1, count, 0, "dhrd_cdispld_cnt_minus1"));
  TRY(v.resize(s.dhrd_cbr_flag, count, 0, "dhrd_cdispld_cnt_minus1"));
  for (size_t j = 0; j < count; ++j) {
    TRY(v.ue(Name("dhrd_bit_rate_value_minus1", k, i, j), s.dhrd_bit_rate_value_minus1[j]));
    TRY(v.ue(Name("dhrd_cdisplb_size_value_minus1", k, i, j), s.dhrd_cdisplb_size_value_minus1[j]));
    TRY(v.u(1, Name("dhrd_cbr_flag", k, i, j), s.dhrd_cbr_flag[j]));
  }
  return {};
}

// `max_sub_layers_minus1` is dsps_max_sub_layers_minus1.
template <class V, class H>
Status displ_hrd_parameters(V& v, H& h, unsigned max_sub_layers_minus1) {
  auto scope = v.scope("displ_hrd_parameters", "ISO/IEC 23090-29 J.13.2.2");
  TRY(v.u(1, "dhrd_nal_parameters_present_flag", h.dhrd_nal_parameters_present_flag));
  TRY(v.u(1, "dhrd_cl_parameters_present_flag", h.dhrd_cl_parameters_present_flag));
  if (h.dhrd_nal_parameters_present_flag || h.dhrd_cl_parameters_present_flag) {
    TRY(v.u(4, "dhrd_bit_rate_scale", h.dhrd_bit_rate_scale));
    TRY(v.u(4, "dhrd_cdisplb_size_scale", h.dhrd_cdisplb_size_scale));
    TRY(v.u(5, "dhrd_initial_cdisplb_removal_delay_length_minus1",
            h.dhrd_initial_cdisplb_removal_delay_length_minus1));
    TRY(v.u(5, "dhrd_au_cdisplb_removal_delay_length_minus1",
            h.dhrd_au_cdisplb_removal_delay_length_minus1));
    TRY(v.u(5, "dhrd_ddisplb_output_delay_length_minus1",
            h.dhrd_ddisplb_output_delay_length_minus1));
  }
  TRY(v.resize(h.sub_layers, uint64_t{max_sub_layers_minus1} + 1, 1, "dsps_max_sub_layers_minus1"));
  for (size_t i = 0; i < h.sub_layers.size(); ++i) {
    auto& s = h.sub_layers[i];
    TRY(v.u(1, Name("dhrd_fixed_rate_general_flag", i), s.dhrd_fixed_rate_general_flag));
    if (!s.dhrd_fixed_rate_general_flag) {
      TRY(v.u(1, Name("dhrd_fixed_rate_within_cdisplbs_flag", i),
              s.dhrd_fixed_rate_within_cdisplbs_flag));
    } else {
      TRY(v.infer(Name("dhrd_fixed_rate_within_cdisplbs_flag", i),
                  s.dhrd_fixed_rate_within_cdisplbs_flag, 1));
    }
    if (s.dhrd_fixed_rate_within_cdisplbs_flag) {
      TRY(v.ue(Name("dhrd_elemental_duration_in_tc_minus1", i),
               s.dhrd_elemental_duration_in_tc_minus1));
      TRY(v.infer(Name("dhrd_low_delay_flag", i), s.dhrd_low_delay_flag, 0));
    } else {
      TRY(v.u(1, Name("dhrd_low_delay_flag", i), s.dhrd_low_delay_flag));
    }
    if (!s.dhrd_low_delay_flag) {
      TRY(v.ue(Name("dhrd_cdispld_cnt_minus1", i), s.dhrd_cdispld_cnt_minus1));
    } else {
      TRY(v.infer(Name("dhrd_cdispld_cnt_minus1", i), s.dhrd_cdispld_cnt_minus1, 0));
    }
    if (h.dhrd_nal_parameters_present_flag)
      TRY(displ_hrd_sub_layer_parameters(v, s.nal, 0, i, s.dhrd_cdispld_cnt_minus1));
    if (h.dhrd_cl_parameters_present_flag)
      TRY(displ_hrd_sub_layer_parameters(v, s.cl, 1, i, s.dhrd_cdispld_cnt_minus1));
  }
  return {};
}

template <class V, class P>
Status displ_vui_parameters(V& v, P& p, unsigned max_sub_layers_minus1) {
  auto scope = v.scope("displ_vui_parameters", "ISO/IEC 23090-29 J.13.2.1");
  TRY(v.u(1, "dvui_timing_info_present_flag", p.dvui_timing_info_present_flag));
  if (p.dvui_timing_info_present_flag) {
    TRY(v.u(32, "dvui_num_units_in_tick", p.dvui_num_units_in_tick));
    TRY(v.u(32, "dvui_time_scale", p.dvui_time_scale));
    TRY(v.u(1, "dvui_dfoc_proportional_to_timing_flag", p.dvui_dfoc_proportional_to_timing_flag));
    if (p.dvui_dfoc_proportional_to_timing_flag)
      TRY(v.ue("dvui_num_ticks_dfoc_diff_one_minus1", p.dvui_num_ticks_dfoc_diff_one_minus1));
    TRY(v.u(1, "dvui_hrd_parameters_present_flag", p.dvui_hrd_parameters_present_flag));
    if (p.dvui_hrd_parameters_present_flag)
      TRY(displ_hrd_parameters(v, p.hrd, max_sub_layers_minus1));
  }
  return {};
}

template Status displ_vui_parameters(Measurer&, const DisplVuiParameters&, unsigned int);
template Status displ_vui_parameters(Reader&, DisplVuiParameters&, unsigned int);
template Status displ_vui_parameters(Writer&, DisplVuiParameters&, unsigned int);
template Status displ_vui_parameters(Writer&, const DisplVuiParameters&, unsigned int);

}  // namespace v3c
