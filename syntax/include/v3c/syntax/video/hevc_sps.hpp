// seq_parameter_set_rbsp of HEVC (ITU-T H.265 7.3.2.2.1) with sps_range_extension (7.3.2.2.2),
// sps_scc_extension (7.3.2.2.3), sps_multilayer_extension (F.7.3.2.2.4) and sps_3d_extension
// (I.7.3.2.2.5); sps_extension_data_flag bits are kept.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/video/hevc_profile_tier_level.hpp"
#include "v3c/syntax/video/hevc_scaling_list_data.hpp"
#include "v3c/syntax/video/hevc_st_ref_pic_set.hpp"
#include "v3c/syntax/video/hevc_vui_parameters.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct HevcSpsRangeExtension {
  bool transform_skip_rotation_enabled_flag = false;
  bool transform_skip_context_enabled_flag = false;
  bool implicit_rdpcm_enabled_flag = false;
  bool explicit_rdpcm_enabled_flag = false;
  bool extended_precision_processing_flag = false;
  bool intra_smoothing_disabled_flag = false;
  bool high_precision_offsets_enabled_flag = false;
  bool persistent_rice_adaptation_enabled_flag = false;
  bool cabac_bypass_alignment_enabled_flag = false;
};

struct HevcSpsMultilayerExtension {
  bool inter_view_mv_vert_constraint_flag = false;
};

// sps_3d_extension: [d], d = 0 for texture, 1 for depth; each element is coded for one d only
// where the syntax says so.
struct HevcSps3dExtension {
  std::array<bool, 2> iv_di_mc_enabled_flag{};
  std::array<bool, 2> iv_mv_scal_enabled_flag{};
  uint32_t log2_ivmc_sub_pb_size_minus3 = 0;
  bool iv_res_pred_enabled_flag = false;
  bool depth_ref_enabled_flag = false;
  bool vsp_mc_enabled_flag = false;
  bool dbbp_enabled_flag = false;
  bool tex_mc_enabled_flag = false;
  uint32_t log2_texmc_sub_pb_size_minus3 = 0;
  bool intra_contour_enabled_flag = false;
  bool intra_dc_only_wedge_enabled_flag = false;
  bool cqt_cu_part_pred_enabled_flag = false;
  bool inter_dc_only_enabled_flag = false;
  bool skip_intra_enabled_flag = false;
};

struct HevcSpsSccExtension {
  bool sps_curr_pic_ref_enabled_flag = false;
  bool palette_mode_enabled_flag = false;
  uint32_t palette_max_size = 0;
  uint32_t delta_palette_max_predictor_size = 0;
  bool sps_palette_predictor_initializers_present_flag = false;
  uint32_t sps_num_palette_predictor_initializers_minus1 = 0;
  std::array<std::vector<uint16_t>, 3> sps_palette_predictor_initializer;  // [comp][i]
  uint8_t motion_vector_resolution_control_idc = 0;
  bool intra_boundary_filtering_disabled_flag = false;
};

struct HevcSubLayerOrdering {
  uint32_t sps_max_dec_pic_buffering_minus1 = 0;
  uint32_t sps_max_num_reorder_pics = 0;
  uint32_t sps_max_latency_increase_plus1 = 0;
};

struct HevcSps {
  uint8_t sps_video_parameter_set_id = 0;
  uint8_t sps_max_sub_layers_minus1 = 0;  // sps_ext_or_max_sub_layers_minus1 when nuh_layer_id > 0
  bool sps_temporal_id_nesting_flag = false;
  HevcProfileTierLevel profile_tier_level;
  uint32_t sps_seq_parameter_set_id = 0;
  bool update_rep_format_flag = false;
  uint8_t sps_rep_format_idx = 0;
  uint32_t chroma_format_idc = 1;
  bool separate_colour_plane_flag = false;
  uint32_t pic_width_in_luma_samples = 0;
  uint32_t pic_height_in_luma_samples = 0;
  bool conformance_window_flag = false;
  uint32_t conf_win_left_offset = 0;
  uint32_t conf_win_right_offset = 0;
  uint32_t conf_win_top_offset = 0;
  uint32_t conf_win_bottom_offset = 0;
  uint32_t bit_depth_luma_minus8 = 0;
  uint32_t bit_depth_chroma_minus8 = 0;
  uint32_t log2_max_pic_order_cnt_lsb_minus4 = 0;
  bool sps_sub_layer_ordering_info_present_flag = false;
  std::vector<HevcSubLayerOrdering> sub_layer_ordering;  // [i], sps_max_sub_layers_minus1 + 1
  uint32_t log2_min_luma_coding_block_size_minus3 = 0;
  uint32_t log2_diff_max_min_luma_coding_block_size = 0;
  uint32_t log2_min_luma_transform_block_size_minus2 = 0;
  uint32_t log2_diff_max_min_luma_transform_block_size = 0;
  uint32_t max_transform_hierarchy_depth_inter = 0;
  uint32_t max_transform_hierarchy_depth_intra = 0;
  bool scaling_list_enabled_flag = false;
  bool sps_infer_scaling_list_flag = false;
  uint8_t sps_scaling_list_ref_layer_id = 0;
  bool sps_scaling_list_data_present_flag = false;
  HevcScalingListData scaling_list_data;
  bool amp_enabled_flag = false;
  bool sample_adaptive_offset_enabled_flag = false;
  bool pcm_enabled_flag = false;
  uint8_t pcm_sample_bit_depth_luma_minus1 = 0;
  uint8_t pcm_sample_bit_depth_chroma_minus1 = 0;
  uint32_t log2_min_pcm_luma_coding_block_size_minus3 = 0;
  uint32_t log2_diff_max_min_pcm_luma_coding_block_size = 0;
  bool pcm_loop_filter_disabled_flag = false;
  uint32_t num_short_term_ref_pic_sets = 0;
  std::vector<HevcStRefPicSet> st_ref_pic_set;
  std::vector<HevcRpsDeltas> rps_deltas;  // derived from st_ref_pic_set (7.4.8); read only
  bool long_term_ref_pics_present_flag = false;
  uint32_t num_long_term_ref_pics_sps = 0;
  std::vector<uint32_t> lt_ref_pic_poc_lsb_sps;
  std::vector<uint8_t> used_by_curr_pic_lt_sps_flag;
  bool sps_temporal_mvp_enabled_flag = false;
  bool strong_intra_smoothing_enabled_flag = false;
  bool vui_parameters_present_flag = false;
  HevcVuiParameters vui;
  bool sps_extension_present_flag = false;
  bool sps_range_extension_flag = false;
  bool sps_multilayer_extension_flag = false;
  bool sps_3d_extension_flag = false;
  bool sps_scc_extension_flag = false;
  uint8_t sps_extension_4bits = 0;
  HevcSpsRangeExtension range;
  HevcSpsMultilayerExtension multilayer;
  HevcSps3dExtension ext_3d;
  HevcSpsSccExtension scc;
  std::vector<uint8_t> sps_extension_data_flag;
  TrailingBits trailing_bits = TrailingBits::normal;  // as found in the input

  // MultiLayerExtSpsFlag (7-1) of an SPS with this nuh_layer_id.
  bool multi_layer_ext(unsigned nuh_layer_id) const {
    return nuh_layer_id != 0 && sps_max_sub_layers_minus1 == 7;
  }
  unsigned bit_depth_luma() const { return 8 + bit_depth_luma_minus8; }
  unsigned bit_depth_chroma() const { return 8 + bit_depth_chroma_minus8; }
  // CtbLog2SizeY and PicSizeInCtbsY (7-10 to 7-19).
  unsigned ctb_log2_size() const {
    return log2_min_luma_coding_block_size_minus3 + 3 + log2_diff_max_min_luma_coding_block_size;
  }
  uint64_t pic_size_in_ctbs() const {
    const uint64_t ctb = uint64_t{1} << ctb_log2_size();
    return ((pic_width_in_luma_samples + ctb - 1) / ctb) *
           ((pic_height_in_luma_samples + ctb - 1) / ctb);
  }
  // ChromaArrayType (7.4.3.2.1).
  unsigned chroma_array_type() const { return separate_colour_plane_flag ? 0 : chroma_format_idc; }
};

template <class V, class S>
Status hevc_seq_parameter_set_rbsp(V& v, S& s, unsigned nuh_layer_id);

}  // namespace v3c
