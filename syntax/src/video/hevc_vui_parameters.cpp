// The descriptors of hevc_vui_parameters.hpp and their instantiations.
#include "v3c/syntax/video/hevc_vui_parameters.hpp"

namespace v3c {

template <class V, class U>
Status hevc_vui_parameters(V& v, U& u, unsigned sps_max_sub_layers_minus1) {
  auto scope = v.scope("vui_parameters", "ITU-T H.265 E.2.1");
  TRY(v.u(1, "aspect_ratio_info_present_flag", u.aspect_ratio_info_present_flag));
  if (u.aspect_ratio_info_present_flag) {
    TRY(v.u(8, "aspect_ratio_idc", u.aspect_ratio_idc));
    if (u.aspect_ratio_idc == kHevcExtendedSar) {
      TRY(v.u(16, "sar_width", u.sar_width));
      TRY(v.u(16, "sar_height", u.sar_height));
    }
  }
  TRY(v.u(1, "overscan_info_present_flag", u.overscan_info_present_flag));
  if (u.overscan_info_present_flag)
    TRY(v.u(1, "overscan_appropriate_flag", u.overscan_appropriate_flag));
  TRY(v.u(1, "video_signal_type_present_flag", u.video_signal_type_present_flag));
  if (u.video_signal_type_present_flag) {
    TRY(v.u(3, "video_format", u.video_format));
    TRY(v.u(1, "video_full_range_flag", u.video_full_range_flag));
    TRY(v.u(1, "colour_description_present_flag", u.colour_description_present_flag));
    if (u.colour_description_present_flag) {
      TRY(v.u(8, "colour_primaries", u.colour_primaries));
      TRY(v.u(8, "transfer_characteristics", u.transfer_characteristics));
      TRY(v.u(8, "matrix_coeffs", u.matrix_coeffs));
    }
  }
  TRY(v.u(1, "chroma_loc_info_present_flag", u.chroma_loc_info_present_flag));
  if (u.chroma_loc_info_present_flag) {
    TRY(v.ue("chroma_sample_loc_type_top_field", u.chroma_sample_loc_type_top_field));
    TRY(v.ue("chroma_sample_loc_type_bottom_field", u.chroma_sample_loc_type_bottom_field));
  }
  TRY(v.u(1, "neutral_chroma_indication_flag", u.neutral_chroma_indication_flag));
  TRY(v.u(1, "field_seq_flag", u.field_seq_flag));
  TRY(v.u(1, "frame_field_info_present_flag", u.frame_field_info_present_flag));
  TRY(v.u(1, "default_display_window_flag", u.default_display_window_flag));
  if (u.default_display_window_flag) {
    TRY(v.ue("def_disp_win_left_offset", u.def_disp_win_left_offset));
    TRY(v.ue("def_disp_win_right_offset", u.def_disp_win_right_offset));
    TRY(v.ue("def_disp_win_top_offset", u.def_disp_win_top_offset));
    TRY(v.ue("def_disp_win_bottom_offset", u.def_disp_win_bottom_offset));
  }
  TRY(v.u(1, "vui_timing_info_present_flag", u.vui_timing_info_present_flag));
  if (u.vui_timing_info_present_flag) {
    TRY(v.u(32, "vui_num_units_in_tick", u.vui_num_units_in_tick));
    TRY(v.u(32, "vui_time_scale", u.vui_time_scale));
    TRY(v.u(1, "vui_poc_proportional_to_timing_flag", u.vui_poc_proportional_to_timing_flag));
    if (u.vui_poc_proportional_to_timing_flag)
      TRY(v.ue("vui_num_ticks_poc_diff_one_minus1", u.vui_num_ticks_poc_diff_one_minus1));
    TRY(v.u(1, "vui_hrd_parameters_present_flag", u.vui_hrd_parameters_present_flag));
    if (u.vui_hrd_parameters_present_flag) {
      if (sps_max_sub_layers_minus1 > 6)
        return v.fail(
            "hrd_parameters of an SPS whose sub-layer count is in the VPS are not supported");
      TRY(hevc_hrd_parameters(v, u.hrd, true, sps_max_sub_layers_minus1));
    }
  }
  TRY(v.u(1, "bitstream_restriction_flag", u.bitstream_restriction_flag));
  if (u.bitstream_restriction_flag) {
    TRY(v.u(1, "tiles_fixed_structure_flag", u.tiles_fixed_structure_flag));
    TRY(v.u(1, "motion_vectors_over_pic_boundaries_flag",
            u.motion_vectors_over_pic_boundaries_flag));
    TRY(v.u(1, "restricted_ref_pic_lists_flag", u.restricted_ref_pic_lists_flag));
    TRY(v.ue("min_spatial_segmentation_idc", u.min_spatial_segmentation_idc));
    TRY(v.ue("max_bytes_per_pic_denom", u.max_bytes_per_pic_denom));
    TRY(v.ue("max_bits_per_min_cu_denom", u.max_bits_per_min_cu_denom));
    TRY(v.ue("log2_max_mv_length_horizontal", u.log2_max_mv_length_horizontal));
    TRY(v.ue("log2_max_mv_length_vertical", u.log2_max_mv_length_vertical));
  }
  return {};
}

template Status hevc_vui_parameters(Measurer&, HevcVuiParameters&, unsigned int);
template Status hevc_vui_parameters(Reader&, HevcVuiParameters&, unsigned int);
template Status hevc_vui_parameters(Writer&, HevcVuiParameters&, unsigned int);
template Status hevc_vui_parameters(Writer&, const HevcVuiParameters&, unsigned int);

}  // namespace v3c
