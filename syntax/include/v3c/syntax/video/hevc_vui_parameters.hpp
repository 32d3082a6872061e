// vui_parameters of the HEVC sequence parameter set (ITU-T H.265 E.2.1).
#pragma once

#include <cstdint>

#include "v3c/syntax/video/hevc_hrd_parameters.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct HevcVuiParameters {
  bool aspect_ratio_info_present_flag = false;
  uint8_t aspect_ratio_idc = 0;
  uint16_t sar_width = 0;
  uint16_t sar_height = 0;
  bool overscan_info_present_flag = false;
  bool overscan_appropriate_flag = false;
  bool video_signal_type_present_flag = false;
  uint8_t video_format = 5;
  bool video_full_range_flag = false;
  bool colour_description_present_flag = false;
  uint8_t colour_primaries = 2;
  uint8_t transfer_characteristics = 2;
  uint8_t matrix_coeffs = 2;
  bool chroma_loc_info_present_flag = false;
  uint32_t chroma_sample_loc_type_top_field = 0;
  uint32_t chroma_sample_loc_type_bottom_field = 0;
  bool neutral_chroma_indication_flag = false;
  bool field_seq_flag = false;
  bool frame_field_info_present_flag = false;
  bool default_display_window_flag = false;
  uint32_t def_disp_win_left_offset = 0;
  uint32_t def_disp_win_right_offset = 0;
  uint32_t def_disp_win_top_offset = 0;
  uint32_t def_disp_win_bottom_offset = 0;
  bool vui_timing_info_present_flag = false;
  uint32_t vui_num_units_in_tick = 0;
  uint32_t vui_time_scale = 0;
  bool vui_poc_proportional_to_timing_flag = false;
  uint32_t vui_num_ticks_poc_diff_one_minus1 = 0;
  bool vui_hrd_parameters_present_flag = false;
  HevcHrdParameters hrd;
  bool bitstream_restriction_flag = false;
  bool tiles_fixed_structure_flag = false;
  bool motion_vectors_over_pic_boundaries_flag = true;
  bool restricted_ref_pic_lists_flag = false;
  uint32_t min_spatial_segmentation_idc = 0;
  uint32_t max_bytes_per_pic_denom = 2;
  uint32_t max_bits_per_min_cu_denom = 1;
  uint32_t log2_max_mv_length_horizontal = 15;
  uint32_t log2_max_mv_length_vertical = 15;
};

constexpr uint8_t kHevcExtendedSar = 255;

// `sps_max_sub_layers_minus1` sizes the HRD loop; 7 means it is unknown (a multilayer SPS).
template <class V, class U>
Status hevc_vui_parameters(V& v, U& u, unsigned sps_max_sub_layers_minus1);

}  // namespace v3c
