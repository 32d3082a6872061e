// displ_sequence_parameter_set_rbsp (ISO/IEC 23090-29 J.7.1.2).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/displacement/displ_profile_tier_level.hpp"
#include "v3c/syntax/displacement/displ_quantization_parameters.hpp"
#include "v3c/syntax/displacement/displ_ref_list_struct.hpp"
#include "v3c/syntax/displacement/displ_vui_parameters.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct DisplSubLayerOrdering {
  uint32_t dsps_max_dec_displ_frame_buffering_minus1 = 0;
  uint32_t dsps_max_num_reorder_frames = 0;
  uint32_t dsps_max_latency_increase_plus1 = 0;
};

struct DspsExtension {
  uint8_t dsps_extension_type = 0;
  uint16_t dsps_extension_length = 0;  // bytes of the payload
  Bytes dsps_extension_data_byte;      // no extension type is specified yet
};

struct DisplSequenceParameterSet {
  uint8_t dsps_sequence_parameter_set_id = 0;
  uint8_t dsps_max_sub_layers_minus1 = 0;
  DisplProfileTierLevel profile_tier_level;
  bool dsps_single_dimension_flag = false;
  uint32_t dsps_log2_max_displ_frame_order_cnt_lsb_minus4 = 0;
  std::vector<DisplSubLayerOrdering> sub_layers;
  bool dsps_long_term_ref_displ_frames_flag = false;
  uint32_t dsps_num_ref_displ_frame_lists_in_dsps = 0;
  std::vector<DisplRefListStruct> ref_lists;
  uint8_t dsps_geometry_3d_bit_depth_minus1 = 0;
  bool dsps_subdivision_present_flag = false;
  uint8_t dsps_subdivision_iteration_count = 0;
  int32_t dsps_displacement_reference_qp_minus49 = 0;
  bool dsps_inverse_quantization_offset_present_flag = false;
  DisplQuantizationParameters quantization;
  bool dsps_vui_parameters_present_flag = false;
  DisplVuiParameters vui;
  bool dsps_extension_present_flag = false;
  uint8_t dsps_extension_count = 0;
  uint32_t dsps_extensions_length_minus1 = 0;
  std::vector<DspsExtension> extensions;

  // DispComponents: 1 with dsps_single_dimension_flag, else 3.
  unsigned components() const { return dsps_single_dimension_flag ? 1 : 3; }
  unsigned dfoc_bits() const {
    return static_cast<unsigned>(dsps_log2_max_displ_frame_order_cnt_lsb_minus4) + 4;
  }
};

template <class V, class S>
Status displ_sequence_parameter_set_rbsp(V& v, S& s);

}  // namespace v3c
