// The descriptors of dsps.hpp and their instantiations.
#include "v3c/syntax/displacement/dsps.hpp"

namespace v3c {

template <class V, class E>
Status dsps_extension(V& v, E& e, size_t i) {
  auto scope = v.scope(Name("dsps_extension", i), "ISO/IEC 23090-29 J.7.1.2");
  TRY(v.u(8, "dsps_extension_type", e.dsps_extension_type));
  TRY(v.u(16, "dsps_extension_length", e.dsps_extension_length));
  return v.bytes("dsps_extension_data_byte", e.dsps_extension_data_byte, e.dsps_extension_length);
}

template <class V, class S>
Status displ_sequence_parameter_set_rbsp(V& v, S& s) {
  auto scope = v.scope("displ_sequence_parameter_set_rbsp", "ISO/IEC 23090-29 J.7.1.2");
  TRY(v.u(4, "dsps_sequence_parameter_set_id", s.dsps_sequence_parameter_set_id));
  TRY(v.u(3, "dsps_max_sub_layers_minus1", s.dsps_max_sub_layers_minus1));
  TRY(displ_profile_tier_level(v, s.profile_tier_level));
  TRY(v.u(1, "dsps_single_dimension_flag", s.dsps_single_dimension_flag));
  TRY(v.ue("dsps_log2_max_displ_frame_order_cnt_lsb_minus4",
           s.dsps_log2_max_displ_frame_order_cnt_lsb_minus4));
  if (s.dsps_log2_max_displ_frame_order_cnt_lsb_minus4 > 12)
    return v.fail("dsps_log2_max_displ_frame_order_cnt_lsb_minus4 is " +
                  std::to_string(s.dsps_log2_max_displ_frame_order_cnt_lsb_minus4) +
                  ", shall be in the range 0 to 12");
  TRY(v.resize(s.sub_layers, uint64_t{s.dsps_max_sub_layers_minus1} + 1, 3,
               "dsps_max_sub_layers_minus1"));
  for (size_t i = 0; i < s.sub_layers.size(); ++i) {
    auto& o = s.sub_layers[i];
    TRY(v.ue(Name("dsps_max_dec_displ_frame_buffering_minus1", i),
             o.dsps_max_dec_displ_frame_buffering_minus1));
    TRY(v.ue(Name("dsps_max_num_reorder_frames", i), o.dsps_max_num_reorder_frames));
    TRY(v.ue(Name("dsps_max_latency_increase_plus1", i), o.dsps_max_latency_increase_plus1));
  }
  TRY(v.u(1, "dsps_long_term_ref_displ_frames_flag", s.dsps_long_term_ref_displ_frames_flag));
  TRY(v.ue("dsps_num_ref_displ_frame_lists_in_dsps", s.dsps_num_ref_displ_frame_lists_in_dsps));
  TRY(v.resize(s.ref_lists, s.dsps_num_ref_displ_frame_lists_in_dsps, 1,
               "dsps_num_ref_displ_frame_lists_in_dsps"));
  for (size_t i = 0; i < s.ref_lists.size(); ++i)
    TRY(displ_ref_list_struct(v, s.ref_lists[i], i, s.dsps_long_term_ref_displ_frames_flag,
                              s.dfoc_bits()));
  TRY(v.u(5, "dsps_geometry_3d_bit_depth_minus1", s.dsps_geometry_3d_bit_depth_minus1));
  TRY(v.u(1, "dsps_subdivision_present_flag", s.dsps_subdivision_present_flag));
  if (s.dsps_subdivision_present_flag) {
    TRY(v.u(3, "dsps_subdivision_iteration_count", s.dsps_subdivision_iteration_count));
  } else {
    TRY(v.infer("dsps_subdivision_iteration_count", s.dsps_subdivision_iteration_count, 0));
  }
  TRY(v.se("dsps_displacement_reference_qp_minus49", s.dsps_displacement_reference_qp_minus49));
  TRY(v.u(1, "dsps_inverse_quantization_offset_present_flag",
          s.dsps_inverse_quantization_offset_present_flag));
  TRY(displ_quantization_parameters(v, s.quantization, s.dsps_subdivision_iteration_count + 1u,
                                    s.components()));
  TRY(v.u(1, "dsps_vui_parameters_present_flag", s.dsps_vui_parameters_present_flag));
  if (s.dsps_vui_parameters_present_flag)
    TRY(displ_vui_parameters(v, s.vui, s.dsps_max_sub_layers_minus1));
  TRY(v.u(1, "dsps_extension_present_flag", s.dsps_extension_present_flag));
  if (s.dsps_extension_present_flag) {
    TRY(v.u(8, "dsps_extension_count", s.dsps_extension_count));
  } else {
    TRY(v.infer("dsps_extension_count", s.dsps_extension_count, 0));
  }
  if (s.dsps_extension_count) {
    TRY(v.ue("dsps_extensions_length_minus1", s.dsps_extensions_length_minus1));
    TRY(v.resize(s.extensions, s.dsps_extension_count, 24, "dsps_extension_count"));
    for (size_t i = 0; i < s.extensions.size(); ++i) TRY(dsps_extension(v, s.extensions[i], i));
  }
  return v.rbsp_trailing_bits();
}

template Status displ_sequence_parameter_set_rbsp(Measurer&, const DisplSequenceParameterSet&);
template Status displ_sequence_parameter_set_rbsp(Reader&, DisplSequenceParameterSet&);
template Status displ_sequence_parameter_set_rbsp(Writer&, DisplSequenceParameterSet&);
template Status displ_sequence_parameter_set_rbsp(Writer&, const DisplSequenceParameterSet&);

}  // namespace v3c
