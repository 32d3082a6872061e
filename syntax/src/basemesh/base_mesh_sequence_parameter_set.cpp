// The descriptors of base_mesh_sequence_parameter_set.hpp and their instantiations.
#include "v3c/syntax/basemesh/base_mesh_sequence_parameter_set.hpp"

namespace v3c {

template <class V, class S>
Status base_mesh_sequence_parameter_set_rbsp(V& v, S& s) {
  auto scope = v.scope("base_mesh_sequence_parameter_set_rbsp", "ISO/IEC 23090-29 H.8.1.3.1.1");
  TRY(v.u(4, "bmsps_sequence_parameter_set_id", s.bmsps_sequence_parameter_set_id));
  TRY(v.u(3, "bmsps_max_sub_layers_minus1", s.bmsps_max_sub_layers_minus1));
  TRY(v.u(1, "bmsps_temporal_id_nesting_flag", s.bmsps_temporal_id_nesting_flag));
  const unsigned max_sub_layers_minus1 = s.bmsps_max_sub_layers_minus1;
  TRY(base_mesh_profile_tier_level(v, s.ptl, max_sub_layers_minus1));
  TRY(v.u(8, "bmsps_intra_mesh_codec_id", s.bmsps_intra_mesh_codec_id));
  TRY(v.u(8, "bmsps_inter_mesh_codec_id", s.bmsps_inter_mesh_codec_id));
  TRY(v.u(5, "bmsps_geometry_3d_bit_depth_minus1", s.bmsps_geometry_3d_bit_depth_minus1));
  TRY(v.u(1, "bmsps_geometry_msb_align_flag", s.bmsps_geometry_msb_align_flag));
  TRY(v.u(7, "bmsps_mesh_attribute_count", s.bmsps_mesh_attribute_count));
  TRY(v.resize(s.attributes, s.bmsps_mesh_attribute_count, 23, "bmsps_mesh_attribute_count"));
  for (unsigned i = 0; i < s.bmsps_mesh_attribute_count; ++i) {
    auto& a = s.attributes[i];
    TRY(v.u(7, Name("bmsps_mesh_attribute_index", i), a.bmsps_mesh_attribute_index));
    TRY(v.u(4, Name("bmsps_mesh_attribute_type_id", i), a.bmsps_mesh_attribute_type_id,
            names::base_mesh_attribute_type));
    if (a.bmsps_mesh_attribute_type_id >= 7 && a.bmsps_mesh_attribute_type_id <= 14)
      v.diagnose(Severity::warning, "reserved-value",
                 "bmsps_mesh_attribute_type_id " + std::to_string(a.bmsps_mesh_attribute_type_id) +
                     " is reserved");
    TRY(v.u(6, Name("bmsps_mesh_attribute_dimension_minus1", i),
            a.bmsps_mesh_attribute_dimension_minus1));
    TRY(v.u(5, Name("bmsps_attribute_bit_depth_minus1", i), a.bmsps_attribute_bit_depth_minus1));
    TRY(v.u(1, Name("bmsps_attribute_msb_align_flag", i), a.bmsps_attribute_msb_align_flag));
  }
  TRY(v.ue("bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4",
           s.bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4));
  if (s.bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4 > 12)
    return v.fail("bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4 shall be in 0..12");
  TRY(v.u(1, "bmsps_sub_layer_ordering_info_present_flag",
          s.bmsps_sub_layer_ordering_info_present_flag));
  TRY(v.resize(s.sub_layer_ordering, max_sub_layers_minus1 + 1u, 0, "bmsps_max_sub_layers_minus1"));
  const unsigned first = s.bmsps_sub_layer_ordering_info_present_flag ? 0 : max_sub_layers_minus1;
  for (unsigned i = first; i <= max_sub_layers_minus1; ++i) {
    auto& o = s.sub_layer_ordering[i];
    TRY(v.ue(Name("bmsps_max_dec_mesh_frame_buffering_minus1", i),
             o.bmsps_max_dec_mesh_frame_buffering_minus1));
    TRY(v.ue(Name("bmsps_max_num_reorder_frames", i), o.bmsps_max_num_reorder_frames));
    if (o.bmsps_max_num_reorder_frames > o.bmsps_max_dec_mesh_frame_buffering_minus1)
      v.diagnose(Severity::error, "value-range",
                 "bmsps_max_num_reorder_frames shall not exceed "
                 "bmsps_max_dec_mesh_frame_buffering_minus1");
    TRY(v.ue(Name("bmsps_max_latency_increase_plus1", i), o.bmsps_max_latency_increase_plus1));
  }
  TRY(v.u(1, "bmsps_long_term_ref_mesh_frames_flag", s.bmsps_long_term_ref_mesh_frames_flag));
  TRY(v.ue("bmsps_num_ref_mesh_frame_lists_in_bmsps", s.bmsps_num_ref_mesh_frame_lists_in_bmsps));
  if (s.bmsps_num_ref_mesh_frame_lists_in_bmsps > 64)
    return v.fail("bmsps_num_ref_mesh_frame_lists_in_bmsps shall be in 0..64");
  TRY(v.resize(s.ref_lists, s.bmsps_num_ref_mesh_frame_lists_in_bmsps, 1,
               "bmsps_num_ref_mesh_frame_lists_in_bmsps"));
  for (unsigned i = 0; i < s.bmsps_num_ref_mesh_frame_lists_in_bmsps; ++i)
    TRY(base_mesh_ref_list_struct(v, s.ref_lists[i], i, s.bmsps_long_term_ref_mesh_frames_flag,
                                  s.mfoc_lsb_bits()));
  TRY(v.u(3, "bmsps_inter_mesh_max_num_neighbours_minus1",
          s.bmsps_inter_mesh_max_num_neighbours_minus1));
  TRY(v.u(1, "bmsps_codec_specific_parameters_present_flag",
          s.bmsps_codec_specific_parameters_present_flag));
  if (s.bmsps_codec_specific_parameters_present_flag) {
    TRY(v.u(8, "bmsps_mesh_codec_prefix_length_minus1", s.bmsps_mesh_codec_prefix_length_minus1));
    TRY(v.resize(s.bmsps_mesh_codec_prefix_data, s.bmsps_mesh_codec_prefix_length_minus1 + 1u, 8,
                 "bmsps_mesh_codec_prefix_length_minus1"));
    for (unsigned i = 0; i <= s.bmsps_mesh_codec_prefix_length_minus1; ++i)
      TRY(v.u(8, Name("bmsps_mesh_codec_prefix_data", i), s.bmsps_mesh_codec_prefix_data[i]));
  }
  TRY(v.u(1, "bmsps_motion_codec_specific_parameters_present_flag",
          s.bmsps_motion_codec_specific_parameters_present_flag));
  if (s.bmsps_motion_codec_specific_parameters_present_flag) {
    TRY(v.u(8, "bmsps_motion_codec_prefix_length_minus1",
            s.bmsps_motion_codec_prefix_length_minus1));
    TRY(v.resize(s.bmsps_motion_codec_prefix_data, s.bmsps_motion_codec_prefix_length_minus1 + 1u,
                 8, "bmsps_motion_codec_prefix_length_minus1"));
    for (unsigned i = 0; i <= s.bmsps_motion_codec_prefix_length_minus1; ++i)
      TRY(v.u(8, Name("bmsps_motion_codec_prefix_data", i), s.bmsps_motion_codec_prefix_data[i]));
  }
  TRY(v.u(1, "bmsps_vui_parameters_present_flag", s.bmsps_vui_parameters_present_flag));
  if (s.bmsps_vui_parameters_present_flag)
    TRY(base_mesh_vui_parameters(v, s.vui, max_sub_layers_minus1));
  TRY(v.u(1, "bmsps_extension_present_flag", s.bmsps_extension_present_flag));
  if (s.bmsps_extension_present_flag) {
    TRY(v.u(8, "bmsps_extension_count", s.bmsps_extension_count));
  } else {
    TRY(v.infer("bmsps_extension_count", s.bmsps_extension_count, 0));
  }
  if (s.bmsps_extension_count) {
    TRY(v.ue("bmsps_extensions_length_minus1", s.bmsps_extensions_length_minus1));
    TRY(v.resize(s.extensions, s.bmsps_extension_count, 24, "bmsps_extension_count"));
    for (unsigned i = 0; i < s.bmsps_extension_count; ++i) {
      auto& e = s.extensions[i];
      TRY(v.u(8, Name("bmsps_extension_type", i), e.bmsps_extension_type));
      TRY(v.u(16, Name("bmsps_extension_length", i), e.bmsps_extension_length));
      // No extension type is specified yet: each payload is kept as bytes.
      TRY(v.bytes(Name("bmsps_extension_data_byte", i), e.bmsps_extension_data_byte,
                  e.bmsps_extension_length));
    }
  }
  return v.rbsp_trailing_bits();
}

template Status base_mesh_sequence_parameter_set_rbsp(Reader&, BaseMeshSequenceParameterSet&);
template Status base_mesh_sequence_parameter_set_rbsp(Writer&, BaseMeshSequenceParameterSet&);
template Status base_mesh_sequence_parameter_set_rbsp(Writer&, const BaseMeshSequenceParameterSet&);

}  // namespace v3c
