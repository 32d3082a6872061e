// slice_segment_header of HEVC (ITU-T H.265 7.3.6.1) with ref_pic_lists_modification (7.3.6.2)
// and pred_weight_table (7.3.6.3), given the PPS and SPS it refers to.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "v3c/syntax/video/hevc_pps.hpp"
#include "v3c/syntax/video/hevc_sps.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct HevcLongTermPicture {
  uint32_t lt_idx_sps = 0;
  uint32_t poc_lsb_lt = 0;
  bool used_by_curr_pic_lt_flag = false;
  bool delta_poc_msb_present_flag = false;
  uint32_t delta_poc_msb_cycle_lt = 0;
};

// The weights of one reference picture of one list.
struct HevcPredWeight {
  bool luma_weight_flag = false;
  bool chroma_weight_flag = false;
  int16_t delta_luma_weight = 0;
  int32_t luma_offset = 0;
  std::array<int16_t, 2> delta_chroma_weight{};
  std::array<int32_t, 2> delta_chroma_offset{};
};

struct HevcPredWeightTable {
  uint32_t luma_log2_weight_denom = 0;
  int8_t delta_chroma_log2_weight_denom = 0;
  std::array<std::vector<HevcPredWeight>, 2> lists;  // [list][i]
};

enum HevcSliceType : unsigned { HEVC_SLICE_B = 0, HEVC_SLICE_P = 1, HEVC_SLICE_I = 2 };

struct HevcSliceSegmentHeader {
  bool first_slice_segment_in_pic_flag = false;
  bool no_output_of_prior_pics_flag = false;
  uint32_t slice_pic_parameter_set_id = 0;
  bool dependent_slice_segment_flag = false;
  uint32_t slice_segment_address = 0;
  std::vector<uint8_t> slice_reserved_flag;
  uint32_t slice_type = HEVC_SLICE_I;
  bool pic_output_flag = true;
  uint8_t colour_plane_id = 0;
  uint32_t slice_pic_order_cnt_lsb = 0;
  bool short_term_ref_pic_set_sps_flag = false;
  HevcStRefPicSet st_ref_pic_set;  // !short_term_ref_pic_set_sps_flag
  uint32_t short_term_ref_pic_set_idx = 0;
  uint32_t num_long_term_sps = 0;
  uint32_t num_long_term_pics = 0;
  std::vector<HevcLongTermPicture> long_term;  // [i], num_long_term_sps + num_long_term_pics
  bool slice_temporal_mvp_enabled_flag = false;
  bool slice_sao_luma_flag = false;
  bool slice_sao_chroma_flag = false;
  bool num_ref_idx_active_override_flag = false;
  std::array<uint32_t, 2> num_ref_idx_active_minus1{};  // l0, l1
  std::array<bool, 2> ref_pic_list_modification_flag{};
  std::array<std::vector<uint32_t>, 2> list_entry;
  bool mvd_l1_zero_flag = false;
  bool cabac_init_flag = false;
  bool collocated_from_l0_flag = true;
  uint32_t collocated_ref_idx = 0;
  HevcPredWeightTable pred_weight_table;
  uint32_t five_minus_max_num_merge_cand = 0;
  bool use_integer_mv_flag = false;
  int8_t slice_qp_delta = 0;
  int8_t slice_cb_qp_offset = 0;
  int8_t slice_cr_qp_offset = 0;
  int8_t slice_act_y_qp_offset = 0;
  int8_t slice_act_cb_qp_offset = 0;
  int8_t slice_act_cr_qp_offset = 0;
  bool cu_chroma_qp_offset_enabled_flag = false;
  bool deblocking_filter_override_flag = false;
  bool slice_deblocking_filter_disabled_flag = false;
  int8_t slice_beta_offset_div2 = 0;
  int8_t slice_tc_offset_div2 = 0;
  bool slice_loop_filter_across_slices_enabled_flag = false;
  uint32_t num_entry_point_offsets = 0;
  uint32_t offset_len_minus1 = 0;
  std::vector<uint32_t> entry_point_offset_minus1;
  uint32_t slice_segment_header_extension_length = 0;
  std::vector<uint8_t> slice_segment_header_extension_data_byte;
};

// The PPS a slice segment names (nullptr: not received) and the SPS that PPS names.
struct HevcSliceParameterSets {
  const HevcPps* pps = nullptr;
  const HevcSps* sps = nullptr;
};
using HevcPpsLookup = std::function<HevcSliceParameterSets(uint32_t pps_id)>;

// `full` false: stops after slice_pic_order_cnt_lsb (or after slice_segment_address of a
// dependent segment), as far as grouping slices into pictures needs. A PPS or SPS not received
// is a failure naming it.
template <class V, class S>
Status hevc_slice_segment_header(V& v, S& s, unsigned nal_unit_type, const HevcPpsLookup& sets,
                                 bool full = true);

// The name of a slice_type value (Table 7-7).
const char* hevc_slice_type_name(uint64_t slice_type);

}  // namespace v3c
