// The descriptors of displ_quantization_parameters.hpp and their instantiations.
#include "v3c/syntax/displacement/displ_quantization_parameters.hpp"

namespace v3c {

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

template Status displ_quantization_parameters(Measurer&, const DisplQuantizationParameters&,
                                              unsigned int, unsigned int);
template Status displ_quantization_parameters(Reader&, DisplQuantizationParameters&, unsigned int,
                                              unsigned int);
template Status displ_quantization_parameters(Writer&, DisplQuantizationParameters&, unsigned int,
                                              unsigned int);
template Status displ_quantization_parameters(Writer&, const DisplQuantizationParameters&,
                                              unsigned int, unsigned int);

}  // namespace v3c
