// The VUI of the base-mesh sequence parameter set: base_mesh_vui_parameters (ISO/IEC 23090-29
// H.15.2.1), base_mesh_hrd_parameters (H.15.2.2) and base_mesh_hrd_sub_layer_parameters
// (H.15.2.3).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct BaseMeshHrdSubLayerParameters {
  std::vector<uint32_t> bm_bit_rate_value_minus1;  // [j], cbmb_cnt_minus1 + 1 of them
  std::vector<uint32_t> cbmb_size_value_minus1;
  std::vector<uint32_t> cbmb_size_du_value_minus1;
  std::vector<uint32_t> bm_bit_rate_du_value_minus1;
  std::vector<uint8_t> bm_cbr_flag;
};

struct BaseMeshHrdSubLayer {
  bool bm_fixed_rate_general_flag = false;
  bool bm_fixed_rate_within_cbms_flag = false;
  uint32_t bm_elemental_duration_in_tc_minus1 = 0;
  bool bm_low_delay_flag = false;
  uint32_t cbmb_cnt_minus1 = 0;
  BaseMeshHrdSubLayerParameters nal;  // base_mesh_hrd_sub_layer_parameters( 0, i )
  BaseMeshHrdSubLayerParameters cl;   // base_mesh_hrd_sub_layer_parameters( 1, i )
};

struct BaseMeshHrdParameters {
  bool bm_nal_parameters_present_flag = false;
  bool bm_cl_parameters_present_flag = false;
  bool submesh_hrd_parameters_present_flag = false;
  uint8_t bm_tick_divisor_minus2 = 0;
  uint8_t du_cbmb_removal_delay_increment_length_minus1 = 0;
  bool submesh_cbmb_params_in_bm_timing_sei_flag = false;
  uint8_t dbmb_output_du_delay_length_minus1 = 0;
  uint8_t bm_bit_rate_scale = 0;
  uint8_t cbmb_size_scale = 0;
  uint8_t cbmb_size_du_scale = 0;
  uint8_t initial_cbmb_removal_delay_length_minus1 = 0;
  uint8_t au_cbmb_removal_delay_length_minus1 = 0;
  uint8_t dbmb_output_delay_length_minus1 = 0;
  std::vector<BaseMeshHrdSubLayer> sub_layers;  // [i], max_sub_layers_minus1 + 1 of them
};

struct BaseMeshVuiParameters {
  bool bmvui_timing_info_present_flag = false;
  uint32_t bmvui_num_units_in_tick = 0;
  uint32_t bmvui_time_scale = 0;
  bool bmvui_mfoc_proportional_to_timing_flag = false;
  uint32_t bmvui_num_ticks_mfoc_diff_one_minus1 = 0;
  bool bmvui_hrd_parameters_present_flag = false;
  BaseMeshHrdParameters hrd;
};

template <class V, class P>
Status base_mesh_vui_parameters(V& v, P& p, unsigned max_sub_layers_minus1);

}  // namespace v3c
