// video_parameter_set_rbsp of HEVC (ITU-T H.265 7.3.2.1). vps_extension (F.7.3.2.1.1) is not
// parsed: with vps_extension_flag its bits are kept as vps_extension_data_flag.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/video/hevc_hrd_parameters.hpp"
#include "v3c/syntax/video/hevc_profile_tier_level.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct HevcVpsSubLayerOrdering {
  uint32_t vps_max_dec_pic_buffering_minus1 = 0;
  uint32_t vps_max_num_reorder_pics = 0;
  uint32_t vps_max_latency_increase_plus1 = 0;
};

struct HevcVpsHrd {
  uint32_t hrd_layer_set_idx = 0;
  bool cprms_present_flag = true;  // inferred 1 for the first
  HevcHrdParameters hrd_parameters;
};

struct HevcVps {
  uint8_t vps_video_parameter_set_id = 0;
  bool vps_base_layer_internal_flag = true;
  bool vps_base_layer_available_flag = true;
  uint8_t vps_max_layers_minus1 = 0;
  uint8_t vps_max_sub_layers_minus1 = 0;
  bool vps_temporal_id_nesting_flag = false;
  uint16_t vps_reserved_0xffff_16bits = 0xffff;
  HevcProfileTierLevel profile_tier_level;
  bool vps_sub_layer_ordering_info_present_flag = false;
  // [i], vps_max_sub_layers_minus1 + 1; without vps_sub_layer_ordering_info_present_flag only
  // the last is coded.
  std::vector<HevcVpsSubLayerOrdering> sub_layer_ordering;
  uint8_t vps_max_layer_id = 0;
  uint32_t vps_num_layer_sets_minus1 = 0;
  // [i - 1][j], i = 1..vps_num_layer_sets_minus1, j = 0..vps_max_layer_id.
  std::vector<std::vector<uint8_t>> layer_id_included_flag;
  bool vps_timing_info_present_flag = false;
  uint32_t vps_num_units_in_tick = 0;
  uint32_t vps_time_scale = 0;
  bool vps_poc_proportional_to_timing_flag = false;
  uint32_t vps_num_ticks_poc_diff_one_minus1 = 0;
  uint32_t vps_num_hrd_parameters = 0;
  std::vector<HevcVpsHrd> hrd;  // [i], vps_num_hrd_parameters
  bool vps_extension_flag = false;
  std::vector<uint8_t> vps_extension_data_flag;
  TrailingBits trailing_bits = TrailingBits::normal;  // as found in the input
};

template <class V, class P>
Status hevc_video_parameter_set_rbsp(V& v, P& p);

}  // namespace v3c
