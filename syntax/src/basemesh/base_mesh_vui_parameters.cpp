// The descriptors of base_mesh_vui_parameters.hpp and their instantiations.
#include "v3c/syntax/basemesh/base_mesh_vui_parameters.hpp"

namespace v3c {

// `k` is 0 for the NAL HRD, 1 for the coded-layer HRD; `i` the sub-layer.
template <class V, class S>
Status base_mesh_hrd_sub_layer_parameters(V& v, S& s, unsigned k, unsigned i, uint32_t cnt_minus1,
                                          bool submesh_hrd) {
  auto scope =
      v.scope(Name("base_mesh_hrd_sub_layer_parameters", k, i), "ISO/IEC 23090-29 H.15.2.3");
  const uint64_t count = uint64_t{cnt_minus1} + 1;
  TRY(v.resize(s.bm_bit_rate_value_minus1, count, 3, "cbmb_cnt_minus1"));
  TRY(v.resize(s.cbmb_size_value_minus1, count, 0, "cbmb_cnt_minus1"));
  TRY(v.resize(s.cbmb_size_du_value_minus1, count, 0, "cbmb_cnt_minus1"));
  TRY(v.resize(s.bm_bit_rate_du_value_minus1, count, 0, "cbmb_cnt_minus1"));
  TRY(v.resize(s.bm_cbr_flag, count, 0, "cbmb_cnt_minus1"));
  for (uint64_t j = 0; j < count; ++j) {
    TRY(v.ue(Name("bm_bit_rate_value_minus1", k, i, j), s.bm_bit_rate_value_minus1[j]));
    TRY(v.ue(Name("cbmb_size_value_minus1", k, i, j), s.cbmb_size_value_minus1[j]));
    if (submesh_hrd) {
      TRY(v.ue(Name("cbmb_size_du_value_minus1", k, i, j), s.cbmb_size_du_value_minus1[j]));
      TRY(v.ue(Name("bm_bit_rate_du_value_minus1", k, i, j), s.bm_bit_rate_du_value_minus1[j]));
    }
    TRY(v.u(1, Name("bm_cbr_flag", k, i, j), s.bm_cbr_flag[j]));
  }
  return {};
}

// `common_inf_present` is commonInfPresentFlag (1 from the VUI); `max_sub_layers_minus1` is
// bmsps_max_sub_layers_minus1.
template <class V, class H>
Status base_mesh_hrd_parameters(V& v, H& h, bool common_inf_present,
                                unsigned max_sub_layers_minus1) {
  auto scope = v.scope("base_mesh_hrd_parameters", "ISO/IEC 23090-29 H.15.2.2");
  if (common_inf_present) {
    TRY(v.u(1, "bm_nal_parameters_present_flag", h.bm_nal_parameters_present_flag));
    TRY(v.u(1, "bm_cl_parameters_present_flag", h.bm_cl_parameters_present_flag));
    if (h.bm_nal_parameters_present_flag || h.bm_cl_parameters_present_flag) {
      TRY(v.u(1, "submesh_hrd_parameters_present_flag", h.submesh_hrd_parameters_present_flag));
      if (h.submesh_hrd_parameters_present_flag) {
        TRY(v.u(8, "bm_tick_divisor_minus2", h.bm_tick_divisor_minus2));
        TRY(v.u(5, "du_cbmb_removal_delay_increment_length_minus1",
                h.du_cbmb_removal_delay_increment_length_minus1));
        TRY(v.u(1, "submesh_cbmb_params_in_bm_timing_sei_flag",
                h.submesh_cbmb_params_in_bm_timing_sei_flag));
        TRY(v.u(5, "dbmb_output_du_delay_length_minus1", h.dbmb_output_du_delay_length_minus1));
      }
      TRY(v.u(4, "bm_bit_rate_scale", h.bm_bit_rate_scale));
      TRY(v.u(4, "cbmb_size_scale", h.cbmb_size_scale));
      if (h.submesh_hrd_parameters_present_flag)
        TRY(v.u(4, "cbmb_size_du_scale", h.cbmb_size_du_scale));
      TRY(v.u(5, "initial_cbmb_removal_delay_length_minus1",
              h.initial_cbmb_removal_delay_length_minus1));
      TRY(v.u(5, "au_cbmb_removal_delay_length_minus1", h.au_cbmb_removal_delay_length_minus1));
      TRY(v.u(5, "dbmb_output_delay_length_minus1", h.dbmb_output_delay_length_minus1));
    }
  }
  TRY(v.resize(h.sub_layers, max_sub_layers_minus1 + 1u, 1, "bmsps_max_sub_layers_minus1"));
  for (unsigned i = 0; i <= max_sub_layers_minus1; ++i) {
    auto& s = h.sub_layers[i];
    TRY(v.u(1, Name("bm_fixed_rate_general_flag", i), s.bm_fixed_rate_general_flag));
    if (!s.bm_fixed_rate_general_flag) {
      TRY(v.u(1, Name("bm_fixed_rate_within_cbms_flag", i), s.bm_fixed_rate_within_cbms_flag));
    } else {
      TRY(v.infer(Name("bm_fixed_rate_within_cbms_flag", i), s.bm_fixed_rate_within_cbms_flag, 1));
    }
    if (s.bm_fixed_rate_within_cbms_flag) {
      TRY(v.ue(Name("bm_elemental_duration_in_tc_minus1", i),
               s.bm_elemental_duration_in_tc_minus1));
      TRY(v.infer(Name("bm_low_delay_flag", i), s.bm_low_delay_flag, 0));
    } else {
      TRY(v.u(1, Name("bm_low_delay_flag", i), s.bm_low_delay_flag));
    }
    if (!s.bm_low_delay_flag) {
      TRY(v.ue(Name("cbmb_cnt_minus1", i), s.cbmb_cnt_minus1));
      if (s.cbmb_cnt_minus1 > 31) return v.fail("cbmb_cnt_minus1 shall be in 0..31");
    } else {
      TRY(v.infer(Name("cbmb_cnt_minus1", i), s.cbmb_cnt_minus1, 0));
    }
    if (h.bm_nal_parameters_present_flag)
      TRY(base_mesh_hrd_sub_layer_parameters(v, s.nal, 0, i, s.cbmb_cnt_minus1,
                                             h.submesh_hrd_parameters_present_flag));
    if (h.bm_cl_parameters_present_flag)
      TRY(base_mesh_hrd_sub_layer_parameters(v, s.cl, 1, i, s.cbmb_cnt_minus1,
                                             h.submesh_hrd_parameters_present_flag));
  }
  return {};
}

template <class V, class P>
Status base_mesh_vui_parameters(V& v, P& p, unsigned max_sub_layers_minus1) {
  auto scope = v.scope("base_mesh_vui_parameters", "ISO/IEC 23090-29 H.15.2.1");
  TRY(v.u(1, "bmvui_timing_info_present_flag", p.bmvui_timing_info_present_flag));
  if (p.bmvui_timing_info_present_flag) {
    TRY(v.u(32, "bmvui_num_units_in_tick", p.bmvui_num_units_in_tick));
    if (p.bmvui_num_units_in_tick == 0)
      v.diagnose(Severity::error, "value-range", "bmvui_num_units_in_tick shall be greater than 0");
    TRY(v.u(32, "bmvui_time_scale", p.bmvui_time_scale));
    if (p.bmvui_time_scale == 0)
      v.diagnose(Severity::error, "value-range", "bmvui_time_scale shall be greater than 0");
    TRY(v.u(1, "bmvui_mfoc_proportional_to_timing_flag", p.bmvui_mfoc_proportional_to_timing_flag));
    if (p.bmvui_mfoc_proportional_to_timing_flag)
      TRY(v.ue("bmvui_num_ticks_mfoc_diff_one_minus1", p.bmvui_num_ticks_mfoc_diff_one_minus1));
    TRY(v.u(1, "bmvui_hrd_parameters_present_flag", p.bmvui_hrd_parameters_present_flag));
    if (p.bmvui_hrd_parameters_present_flag)
      TRY(base_mesh_hrd_parameters(v, p.hrd, true, max_sub_layers_minus1));
  }
  return {};
}

template Status base_mesh_vui_parameters(Reader&, BaseMeshVuiParameters&, unsigned int);
template Status base_mesh_vui_parameters(Writer&, BaseMeshVuiParameters&, unsigned int);
template Status base_mesh_vui_parameters(Writer&, const BaseMeshVuiParameters&, unsigned int);

}  // namespace v3c
