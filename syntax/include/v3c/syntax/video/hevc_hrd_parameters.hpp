// hrd_parameters (ITU-T H.265 E.2.2) and sub_layer_hrd_parameters (E.2.3) of HEVC.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct HevcSubLayerHrdParameters {
  std::vector<uint32_t> bit_rate_value_minus1;  // [i], cpb_cnt_minus1 + 1 of them
  std::vector<uint32_t> cpb_size_value_minus1;
  std::vector<uint32_t> cpb_size_du_value_minus1;
  std::vector<uint32_t> bit_rate_du_value_minus1;
  std::vector<uint8_t> cbr_flag;
};

// The elements of hrd_parameters for one sub-layer i.
struct HevcHrdSubLayer {
  bool fixed_pic_rate_general_flag = false;
  bool fixed_pic_rate_within_cvs_flag = false;
  uint32_t elemental_duration_in_tc_minus1 = 0;
  bool low_delay_hrd_flag = false;
  uint32_t cpb_cnt_minus1 = 0;
  HevcSubLayerHrdParameters nal;
  HevcSubLayerHrdParameters vcl;
};

struct HevcHrdParameters {
  bool nal_hrd_parameters_present_flag = false;
  bool vcl_hrd_parameters_present_flag = false;
  bool sub_pic_hrd_params_present_flag = false;
  uint8_t tick_divisor_minus2 = 0;
  uint8_t du_cpb_removal_delay_increment_length_minus1 = 0;
  bool sub_pic_cpb_params_in_pic_timing_sei_flag = false;
  uint8_t dpb_output_delay_du_length_minus1 = 0;
  uint8_t bit_rate_scale = 0;
  uint8_t cpb_size_scale = 0;
  uint8_t cpb_size_du_scale = 0;
  uint8_t initial_cpb_removal_delay_length_minus1 = 23;
  uint8_t au_cpb_removal_delay_length_minus1 = 23;
  uint8_t dpb_output_delay_length_minus1 = 23;
  std::vector<HevcHrdSubLayer> sub_layers;  // [i], maxNumSubLayersMinus1 + 1 of them
};

template <class V, class H>
Status hevc_hrd_parameters(V& v, H& h, bool common_inf_present_flag,
                           unsigned max_num_sub_layers_minus1);

}  // namespace v3c
