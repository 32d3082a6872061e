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
Status displ_quantization_parameters(V& v, Q& q, unsigned lod_count, unsigned components) {
  auto scope = v.scope("displ_quantization_parameters", "ISO/IEC 23090-29 J.7.1.2");
  TRY(v.u(1, "dqp_lod_quantization_flag", q.dqp_lod_quantization_flag));
  TRY(v.se("dqp_bit_depth_offset", q.dqp_bit_depth_offset));
  if (!q.dqp_lod_quantization_flag) {
    TRY(v.resize(q.dqp_quantization_parameters, components, 9, "components"));
    TRY(v.resize(q.dqp_log2_lod_inverse_scale, components, 0, "components"));
    for (unsigned k = 0; k < components; ++k) {
      TRY(v.u(7, Name("dqp_quantization_parameters", k), q.dqp_quantization_parameters[k]));
      TRY(v.u(2, Name("dqp_log2_lod_inverse_scale", k), q.dqp_log2_lod_inverse_scale[k]));
    }
    return {};
  }
  TRY(v.resize(q.dqp_lod_delta_quantization_parameter_value, lod_count, components,
               "levels of detail"));
  TRY(v.resize(q.dqp_lod_delta_quantization_parameter_sign, lod_count, 0, "levels of detail"));
  for (unsigned i = 0; i < lod_count; ++i) {
    auto& value = q.dqp_lod_delta_quantization_parameter_value[i];
    auto& sign = q.dqp_lod_delta_quantization_parameter_sign[i];
    TRY(v.resize(value, components, 1, "components"));
    TRY(v.resize(sign, components, 0, "components"));
    for (unsigned k = 0; k < components; ++k) {
      TRY(v.ue(Name("dqp_lod_delta_quantization_parameter_value", i, k), value[k]));
      if (value[k]) {
        TRY(v.u(1, Name("dqp_lod_delta_quantization_parameter_sign", i, k), sign[k]));
      } else {
        TRY(v.infer(Name("dqp_lod_delta_quantization_parameter_sign", i, k), sign[k], 0));
      }
    }
  }
  return {};
}

}  // namespace v3c
