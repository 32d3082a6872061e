// V-DMC displacement parameters shared by the ASPS, the AFPS and the mesh patches
// (ISO/IEC 23090-29; 8.3.6.1.4 and 8.3.6.1.5 of the V-DMC test model v14): quantization
// parameters and lifting transform parameters.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct VdmcQuantizationParameters {
  bool vqp_lod_quantization_flag = false;
  std::vector<uint8_t> vqp_quantization_parameters;  // [component]
  std::vector<uint8_t> vqp_log2_lod_inverse_scale;   // [component]
  // [lod][component]
  std::vector<std::vector<uint32_t>> vqp_lod_delta_quantization_parameter_value;
  std::vector<std::vector<uint8_t>> vqp_lod_delta_quantization_parameter_sign;
  bool vqp_direct_quantization_enabled_flag = false;
  int32_t vqp_bit_depth_offset = 0;
};

// `index`: 0 in the ASPS, 1 in the AFPS, 2 in a patch (the spec's qpIndex / ltpIndex).
template <class V, class Q>
Status vdmc_quantization_parameters(V& v, Q& q, unsigned index, unsigned subdivision_count,
                                    unsigned components);

struct VdmcLiftingTransformParameters {
  bool vltp_skip_update_flag = false;
  bool vltp_adaptive_update_weight_flag = false;
  bool vltp_valence_update_weight_flag = false;
  std::vector<uint32_t> vltp_lifting_update_weight_numerator;           // [lod]
  std::vector<uint32_t> vltp_lifting_update_weight_denominator_minus1;  // [lod]
  bool vltp_adaptive_prediction_weight_flag = false;
  std::vector<uint32_t> vltp_lifting_prediction_weight_numerator;
  std::vector<uint32_t> vltp_lifting_prediction_weight_denominator_minus1;
  uint32_t vltp_directional_lifting_scale1 = 0;
  uint32_t vltp_directional_lifting_delta_scale2 = 0;
  uint32_t vltp_directional_lifting_delta_scale3 = 0;
  uint32_t vltp_directional_lifting_scale_denominator_minus1 = 0;
};

template <class V, class L>
Status vdmc_lifting_transform_parameters(V& v, L& l, unsigned index, unsigned subdivision_count,
                                         bool directional_lifting);

}  // namespace v3c
