// The descriptors of asps.hpp and their instantiations.
#include "v3c/syntax/atlas/asps.hpp"

namespace v3c {

template <class V, class A>
Status atlas_sequence_parameter_set_rbsp(V& v, A& a) {
  auto scope = v.scope("atlas_sequence_parameter_set_rbsp", "ISO/IEC 23090-5 8.3.6.1.1");
  TRY(v.ue("asps_atlas_sequence_parameter_set_id", a.asps_atlas_sequence_parameter_set_id));
  if (a.asps_atlas_sequence_parameter_set_id > 15)
    v.diagnose(Severity::error, "parameter-set-id-range",
               "asps_atlas_sequence_parameter_set_id shall be in 0..15");
  TRY(v.ue("asps_frame_width", a.asps_frame_width));
  TRY(v.ue("asps_frame_height", a.asps_frame_height));
  TRY(v.u(5, "asps_geometry_3d_bit_depth_minus1", a.asps_geometry_3d_bit_depth_minus1));
  TRY(v.u(5, "asps_geometry_2d_bit_depth_minus1", a.asps_geometry_2d_bit_depth_minus1));
  TRY(v.ue("asps_log2_max_atlas_frame_order_cnt_lsb_minus4",
           a.asps_log2_max_atlas_frame_order_cnt_lsb_minus4));
  if (a.asps_log2_max_atlas_frame_order_cnt_lsb_minus4 > 12)
    return v.fail("asps_log2_max_atlas_frame_order_cnt_lsb_minus4 shall be in 0..12");
  TRY(v.ue("asps_max_dec_atlas_frame_buffering_minus1",
           a.asps_max_dec_atlas_frame_buffering_minus1));
  TRY(v.u(1, "asps_long_term_ref_atlas_frames_flag", a.asps_long_term_ref_atlas_frames_flag));
  TRY(v.ue("asps_num_ref_atlas_frame_lists_in_asps", a.asps_num_ref_atlas_frame_lists_in_asps));
  if (a.asps_num_ref_atlas_frame_lists_in_asps > 64)
    return v.fail("asps_num_ref_atlas_frame_lists_in_asps shall be in 0..64");
  TRY(v.resize(a.ref_lists, a.asps_num_ref_atlas_frame_lists_in_asps, 1,
               "asps_num_ref_atlas_frame_lists_in_asps"));
  for (unsigned i = 0; i < a.asps_num_ref_atlas_frame_lists_in_asps; ++i)
    TRY(ref_list_struct(v, a.ref_lists[i], i, a.asps_long_term_ref_atlas_frames_flag,
                        a.afoc_lsb_bits()));
  TRY(v.u(1, "asps_use_eight_orientations_flag", a.asps_use_eight_orientations_flag));
  TRY(v.u(1, "asps_extended_projection_enabled_flag", a.asps_extended_projection_enabled_flag));
  if (a.asps_extended_projection_enabled_flag) {
    TRY(v.ue("asps_max_number_projections_minus1", a.asps_max_number_projections_minus1));
  } else {
    TRY(v.infer("asps_max_number_projections_minus1", a.asps_max_number_projections_minus1, 5));
  }
  TRY(v.u(1, "asps_normal_axis_limits_quantization_enabled_flag",
          a.asps_normal_axis_limits_quantization_enabled_flag));
  TRY(v.u(1, "asps_normal_axis_max_delta_value_enabled_flag",
          a.asps_normal_axis_max_delta_value_enabled_flag));
  TRY(v.u(1, "asps_patch_precedence_order_flag", a.asps_patch_precedence_order_flag));
  TRY(v.u(3, "asps_log2_patch_packing_block_size", a.asps_log2_patch_packing_block_size));
  TRY(v.u(1, "asps_patch_size_quantizer_present_flag", a.asps_patch_size_quantizer_present_flag));
  TRY(v.u(4, "asps_map_count_minus1", a.asps_map_count_minus1));
  TRY(v.u(1, "asps_pixel_deinterleaving_enabled_flag", a.asps_pixel_deinterleaving_enabled_flag));
  if (a.asps_pixel_deinterleaving_enabled_flag) {
    TRY(v.resize(a.asps_map_pixel_deinterleaving_flag, a.asps_map_count_minus1 + 1u, 1,
                 "asps_map_count_minus1"));
    for (unsigned i = 0; i <= a.asps_map_count_minus1; ++i)
      TRY(v.u(1, Name("asps_map_pixel_deinterleaving_flag", i),
              a.asps_map_pixel_deinterleaving_flag[i]));
  }
  TRY(v.u(1, "asps_raw_patch_enabled_flag", a.asps_raw_patch_enabled_flag));
  TRY(v.u(1, "asps_eom_patch_enabled_flag", a.asps_eom_patch_enabled_flag));
  if (a.asps_eom_patch_enabled_flag && a.asps_map_count_minus1 == 0)
    TRY(v.u(4, "asps_eom_fix_bit_count_minus1", a.asps_eom_fix_bit_count_minus1));
  if (a.asps_raw_patch_enabled_flag || a.asps_eom_patch_enabled_flag)
    TRY(v.u(1, "asps_auxiliary_video_enabled_flag", a.asps_auxiliary_video_enabled_flag));
  TRY(v.u(1, "asps_plr_enabled_flag", a.asps_plr_enabled_flag));
  if (a.asps_plr_enabled_flag)
    TRY(point_local_reconstruction_information(v, a.plr, a.asps_map_count_minus1));
  TRY(v.u(1, "asps_vui_parameters_present_flag", a.asps_vui_parameters_present_flag));
  if (a.asps_vui_parameters_present_flag)
    TRY(vui_parameters(v, a.vui, a.asps_geometry_3d_bit_depth_minus1));
  TRY(v.u(1, "asps_extension_present_flag", a.asps_extension_present_flag));
  if (a.asps_extension_present_flag) {
    TRY(v.u(1, "asps_vpcc_extension_present_flag", a.asps_vpcc_extension_present_flag));
    TRY(v.u(1, "asps_miv_extension_present_flag", a.asps_miv_extension_present_flag));
    TRY(v.u(1, "asps_vdmc_extension_present_flag", a.asps_vdmc_extension_present_flag));
    TRY(v.u(5, "asps_extension_5bits", a.asps_extension_5bits));
  }
  if (a.asps_vpcc_extension_present_flag) TRY(asps_vpcc_extension(v, a.vpcc, a));
  if (a.asps_miv_extension_present_flag) {
    // ISO/IEC 23090-12 defines it; what follows cannot be parsed without it.
    v.diagnose(Severity::info, "miv-extension-not-parsed",
               "asps_miv_extension is kept as bits, not parsed; so is what follows it");
    TRY(extension_data_flags(v, "asps_miv_extension_bit", a.asps_miv_extension_bits));
  } else {
    if (a.asps_vdmc_extension_present_flag) TRY(asps_vdmc_extension(v, a.vdmc));
    if (a.asps_extension_5bits)
      TRY(extension_data_flags(v, "asps_extension_data_flag", a.asps_extension_data_flag));
  }
  return v.rbsp_trailing_bits();
}

template Status atlas_sequence_parameter_set_rbsp(Measurer&, const AtlasSequenceParameterSet&);
template Status atlas_sequence_parameter_set_rbsp(Reader&, AtlasSequenceParameterSet&);
template Status atlas_sequence_parameter_set_rbsp(Writer&, AtlasSequenceParameterSet&);
template Status atlas_sequence_parameter_set_rbsp(Writer&, const AtlasSequenceParameterSet&);

}  // namespace v3c
