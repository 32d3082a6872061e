// The VUI and HRD parameters of the AC-displacement sequence parameter set (ISO/IEC 23090-29
// J.13.2.1 to J.13.2.3).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct DisplHrdSubLayerParameters {
  std::vector<uint32_t> dhrd_bit_rate_value_minus1;
  std::vector<uint32_t> dhrd_cdisplb_size_value_minus1;
  std::vector<uint8_t> dhrd_cbr_flag;
};

struct DisplHrdSubLayer {
  bool dhrd_fixed_rate_general_flag = false;
  bool dhrd_fixed_rate_within_cdisplbs_flag = false;
  uint32_t dhrd_elemental_duration_in_tc_minus1 = 0;
  bool dhrd_low_delay_flag = false;
  uint32_t dhrd_cdispld_cnt_minus1 = 0;
  DisplHrdSubLayerParameters nal;
  DisplHrdSubLayerParameters cl;
};

struct DisplHrdParameters {
  bool dhrd_nal_parameters_present_flag = false;
  bool dhrd_cl_parameters_present_flag = false;
  uint8_t dhrd_bit_rate_scale = 0;
  uint8_t dhrd_cdisplb_size_scale = 0;
  uint8_t dhrd_initial_cdisplb_removal_delay_length_minus1 = 0;
  uint8_t dhrd_au_cdisplb_removal_delay_length_minus1 = 0;
  uint8_t dhrd_ddisplb_output_delay_length_minus1 = 0;
  std::vector<DisplHrdSubLayer> sub_layers;  // dsps_max_sub_layers_minus1 + 1
};

struct DisplVuiParameters {
  bool dvui_timing_info_present_flag = false;
  uint32_t dvui_num_units_in_tick = 0;
  uint32_t dvui_time_scale = 0;
  bool dvui_dfoc_proportional_to_timing_flag = false;
  uint32_t dvui_num_ticks_dfoc_diff_one_minus1 = 0;
  bool dvui_hrd_parameters_present_flag = false;
  DisplHrdParameters hrd;
};

template <class V, class P>
Status displ_vui_parameters(V& v, P& p, unsigned max_sub_layers_minus1);

}  // namespace v3c
