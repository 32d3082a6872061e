// pic_parameter_set_rbsp of HEVC (ITU-T H.265 7.3.2.3.1) with pps_range_extension (7.3.2.3.2)
// and pps_scc_extension (7.3.2.3.3). pps_multilayer_extension (F.7.3.2.3.4) and
// pps_3d_extension (I.7.3.2.3.7) are recognised by their flags and kept as bits, with what
// follows them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/parameter_set_lookup.hpp"
#include "v3c/syntax/video/hevc_scaling_list_data.hpp"
#include "v3c/syntax/video/hevc_sps.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct HevcPpsRangeExtension {
  uint32_t log2_max_transform_skip_block_size_minus2 = 0;
  bool cross_component_prediction_enabled_flag = false;
  bool chroma_qp_offset_list_enabled_flag = false;
  uint32_t diff_cu_chroma_qp_offset_depth = 0;
  uint32_t chroma_qp_offset_list_len_minus1 = 0;
  std::vector<int8_t> cb_qp_offset_list;  // [i], chroma_qp_offset_list_len_minus1 + 1
  std::vector<int8_t> cr_qp_offset_list;
  uint32_t log2_sao_offset_scale_luma = 0;
  uint32_t log2_sao_offset_scale_chroma = 0;
};

struct HevcPpsSccExtension {
  bool pps_curr_pic_ref_enabled_flag = false;
  bool residual_adaptive_colour_transform_enabled_flag = false;
  bool pps_slice_act_qp_offsets_present_flag = false;
  int8_t pps_act_y_qp_offset_plus5 = 0;
  int8_t pps_act_cb_qp_offset_plus5 = 0;
  int8_t pps_act_cr_qp_offset_plus3 = 0;
  bool pps_palette_predictor_initializers_present_flag = false;
  uint32_t pps_num_palette_predictor_initializers = 0;
  bool monochrome_palette_flag = false;
  uint32_t luma_bit_depth_entry_minus8 = 0;
  uint32_t chroma_bit_depth_entry_minus8 = 0;
  std::array<std::vector<uint16_t>, 3> pps_palette_predictor_initializer;  // [comp][i]
};

struct HevcPps {
  uint32_t pps_pic_parameter_set_id = 0;
  uint32_t pps_seq_parameter_set_id = 0;
  bool dependent_slice_segments_enabled_flag = false;
  bool output_flag_present_flag = false;
  uint8_t num_extra_slice_header_bits = 0;
  bool sign_data_hiding_enabled_flag = false;
  bool cabac_init_present_flag = false;
  uint32_t num_ref_idx_l0_default_active_minus1 = 0;
  uint32_t num_ref_idx_l1_default_active_minus1 = 0;
  int8_t init_qp_minus26 = 0;
  bool constrained_intra_pred_flag = false;
  bool transform_skip_enabled_flag = false;
  bool cu_qp_delta_enabled_flag = false;
  uint32_t diff_cu_qp_delta_depth = 0;
  int8_t pps_cb_qp_offset = 0;
  int8_t pps_cr_qp_offset = 0;
  bool pps_slice_chroma_qp_offsets_present_flag = false;
  bool weighted_pred_flag = false;
  bool weighted_bipred_flag = false;
  bool transquant_bypass_enabled_flag = false;
  bool tiles_enabled_flag = false;
  bool entropy_coding_sync_enabled_flag = false;
  uint32_t num_tile_columns_minus1 = 0;
  uint32_t num_tile_rows_minus1 = 0;
  bool uniform_spacing_flag = true;
  std::vector<uint32_t> column_width_minus1;
  std::vector<uint32_t> row_height_minus1;
  bool loop_filter_across_tiles_enabled_flag = true;
  bool pps_loop_filter_across_slices_enabled_flag = false;
  bool deblocking_filter_control_present_flag = false;
  bool deblocking_filter_override_enabled_flag = false;
  bool pps_deblocking_filter_disabled_flag = false;
  int8_t pps_beta_offset_div2 = 0;
  int8_t pps_tc_offset_div2 = 0;
  bool pps_scaling_list_data_present_flag = false;
  HevcScalingListData scaling_list_data;
  bool lists_modification_present_flag = false;
  uint32_t log2_parallel_merge_level_minus2 = 0;
  bool slice_segment_header_extension_present_flag = false;
  bool pps_extension_present_flag = false;
  bool pps_range_extension_flag = false;
  bool pps_multilayer_extension_flag = false;
  bool pps_3d_extension_flag = false;
  bool pps_scc_extension_flag = false;
  uint8_t pps_extension_4bits = 0;
  HevcPpsRangeExtension range;
  std::vector<uint8_t> pps_multilayer_3d_extension_bits;  // not parsed: the bits up to the end
  HevcPpsSccExtension scc;
  std::vector<uint8_t> pps_extension_data_flag;
  TrailingBits trailing_bits = TrailingBits::normal;  // as found in the input
};

// `find_sps(id)` gives the SPS with that id, or nullptr when none was received: the syntax does
// not depend on the SPS, the constraints checked against it do.
template <class V, class P>
Status hevc_pic_parameter_set_rbsp(V& v, P& p, ParameterSetLookup<HevcSps> find_sps);

}  // namespace v3c
