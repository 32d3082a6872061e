// The descriptors of hevc_hrd_parameters.hpp and their instantiations.
#include "v3c/syntax/video/hevc_hrd_parameters.hpp"

namespace v3c {

template <class V, class S>
Status hevc_sub_layer_hrd_parameters(V& v, S& s, unsigned sub_layer_id, uint32_t cpb_cnt_minus1,
                                     bool sub_pic_hrd_params_present_flag) {
  auto scope = v.scope(Name("sub_layer_hrd_parameters", sub_layer_id), "ITU-T H.265 E.2.3");
  const uint64_t n = uint64_t{cpb_cnt_minus1} + 1;
  TRY(v.resize(s.bit_rate_value_minus1, n, 3, "cpb_cnt_minus1"));
  TRY(v.resize(s.cpb_size_value_minus1, n, 0, "cpb_cnt_minus1"));
  TRY(v.resize(s.cbr_flag, n, 0, "cpb_cnt_minus1"));
  const uint64_t n_du = sub_pic_hrd_params_present_flag ? n : 0;
  TRY(v.resize(s.cpb_size_du_value_minus1, n_du, 0, "cpb_cnt_minus1"));
  TRY(v.resize(s.bit_rate_du_value_minus1, n_du, 0, "cpb_cnt_minus1"));
  for (uint64_t i = 0; i < n; ++i) {
    TRY(v.ue(Name("bit_rate_value_minus1", i), s.bit_rate_value_minus1[i]));
    TRY(v.ue(Name("cpb_size_value_minus1", i), s.cpb_size_value_minus1[i]));
    if (sub_pic_hrd_params_present_flag) {
      TRY(v.ue(Name("cpb_size_du_value_minus1", i), s.cpb_size_du_value_minus1[i]));
      TRY(v.ue(Name("bit_rate_du_value_minus1", i), s.bit_rate_du_value_minus1[i]));
    }
    TRY(v.u(1, Name("cbr_flag", i), s.cbr_flag[i]));
  }
  return {};
}

template <class V, class H>
Status hevc_hrd_parameters(V& v, H& h, bool common_inf_present_flag,
                           unsigned max_num_sub_layers_minus1) {
  auto scope = v.scope("hrd_parameters", "ITU-T H.265 E.2.2");
  if (common_inf_present_flag) {
    TRY(v.u(1, "nal_hrd_parameters_present_flag", h.nal_hrd_parameters_present_flag));
    TRY(v.u(1, "vcl_hrd_parameters_present_flag", h.vcl_hrd_parameters_present_flag));
    if (h.nal_hrd_parameters_present_flag || h.vcl_hrd_parameters_present_flag) {
      TRY(v.u(1, "sub_pic_hrd_params_present_flag", h.sub_pic_hrd_params_present_flag));
      if (h.sub_pic_hrd_params_present_flag) {
        TRY(v.u(8, "tick_divisor_minus2", h.tick_divisor_minus2));
        TRY(v.u(5, "du_cpb_removal_delay_increment_length_minus1",
                h.du_cpb_removal_delay_increment_length_minus1));
        TRY(v.u(1, "sub_pic_cpb_params_in_pic_timing_sei_flag",
                h.sub_pic_cpb_params_in_pic_timing_sei_flag));
        TRY(v.u(5, "dpb_output_delay_du_length_minus1", h.dpb_output_delay_du_length_minus1));
      }
      TRY(v.u(4, "bit_rate_scale", h.bit_rate_scale));
      TRY(v.u(4, "cpb_size_scale", h.cpb_size_scale));
      if (h.sub_pic_hrd_params_present_flag) TRY(v.u(4, "cpb_size_du_scale", h.cpb_size_du_scale));
      TRY(v.u(5, "initial_cpb_removal_delay_length_minus1",
              h.initial_cpb_removal_delay_length_minus1));
      TRY(v.u(5, "au_cpb_removal_delay_length_minus1", h.au_cpb_removal_delay_length_minus1));
      TRY(v.u(5, "dpb_output_delay_length_minus1", h.dpb_output_delay_length_minus1));
    }
  }
  TRY(v.resize(h.sub_layers, uint64_t{max_num_sub_layers_minus1} + 1, 2, "maxNumSubLayersMinus1"));
  for (unsigned i = 0; i <= max_num_sub_layers_minus1; ++i) {
    auto& s = h.sub_layers[i];
    TRY(v.u(1, Name("fixed_pic_rate_general_flag", i), s.fixed_pic_rate_general_flag));
    if (!s.fixed_pic_rate_general_flag) {
      TRY(v.u(1, Name("fixed_pic_rate_within_cvs_flag", i), s.fixed_pic_rate_within_cvs_flag));
    } else {
      TRY(v.infer(Name("fixed_pic_rate_within_cvs_flag", i), s.fixed_pic_rate_within_cvs_flag, 1));
    }
    if (s.fixed_pic_rate_within_cvs_flag) {
      TRY(v.ue(Name("elemental_duration_in_tc_minus1", i), s.elemental_duration_in_tc_minus1));
      if (s.elemental_duration_in_tc_minus1 > 2047)
        return v.fail("elemental_duration_in_tc_minus1 shall be in 0..2047");
    } else {
      TRY(v.u(1, Name("low_delay_hrd_flag", i), s.low_delay_hrd_flag));
    }
    if (!s.low_delay_hrd_flag) {
      TRY(v.ue(Name("cpb_cnt_minus1", i), s.cpb_cnt_minus1));
      if (s.cpb_cnt_minus1 > 31) return v.fail("cpb_cnt_minus1 shall be in 0..31");
    }
    if (h.nal_hrd_parameters_present_flag)
      TRY(hevc_sub_layer_hrd_parameters(v, s.nal, i, s.cpb_cnt_minus1,
                                        h.sub_pic_hrd_params_present_flag));
    if (h.vcl_hrd_parameters_present_flag)
      TRY(hevc_sub_layer_hrd_parameters(v, s.vcl, i, s.cpb_cnt_minus1,
                                        h.sub_pic_hrd_params_present_flag));
  }
  return {};
}

template Status hevc_hrd_parameters(Measurer&, HevcHrdParameters&, bool, unsigned int);
template Status hevc_hrd_parameters(Reader&, HevcHrdParameters&, bool, unsigned int);
template Status hevc_hrd_parameters(Writer&, HevcHrdParameters&, bool, unsigned int);
template Status hevc_hrd_parameters(Writer&, const HevcHrdParameters&, bool, unsigned int);

}  // namespace v3c
