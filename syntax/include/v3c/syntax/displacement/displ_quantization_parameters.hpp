// displ_quantization_parameters (ISO/IEC 23090-29 J.7.1.2): of the DSPS, the DFPS or a
// displacement header.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct DisplQuantizationParameters {
  bool dqp_lod_quantization_flag = false;
  int32_t dqp_bit_depth_offset = 0;
  // dqp_lod_quantization_flag 0: by component.
  std::vector<uint8_t> dqp_quantization_parameters;
  std::vector<uint8_t> dqp_log2_lod_inverse_scale;
  // dqp_lod_quantization_flag 1: by level of detail, then component.
  std::vector<std::vector<uint32_t>> dqp_lod_delta_quantization_parameter_value;
  std::vector<std::vector<uint8_t>> dqp_lod_delta_quantization_parameter_sign;
};

// `lod_count` is the subdivision iteration count in force plus 1; `components` is 1 with
// dsps_single_dimension_flag, else 3.
template <class V, class Q>
Status displ_quantization_parameters(V& v, Q& q, unsigned lod_count, unsigned components);

}  // namespace v3c
