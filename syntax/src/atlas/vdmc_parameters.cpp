// The descriptors of vdmc_parameters.hpp and their instantiations.
#include "v3c/syntax/atlas/vdmc_parameters.hpp"

namespace v3c {

template <class V, class Q>
Status vdmc_quantization_parameters(V& v, Q& q, unsigned index, unsigned subdivision_count,
                                    unsigned components) {
  auto scope = v.scope(Name("vdmc_quantization_parameters", index), "ISO/IEC 23090-29 8.3.6.1.4");
  TRY(v.u(1, "vqp_lod_quantization_flag", q.vqp_lod_quantization_flag));
  if (!q.vqp_lod_quantization_flag) {
    TRY(v.resize(q.vqp_quantization_parameters, components, 9, "components"));
    TRY(v.resize(q.vqp_log2_lod_inverse_scale, components, 0, "components"));
    for (unsigned k = 0; k < components; ++k) {
      TRY(v.u(7, Name("vqp_quantization_parameters", k), q.vqp_quantization_parameters[k]));
      TRY(v.u(2, Name("vqp_log2_lod_inverse_scale", k), q.vqp_log2_lod_inverse_scale[k]));
    }
  } else {
    const unsigned lods = subdivision_count + 1;
    TRY(v.resize(q.vqp_lod_delta_quantization_parameter_value, lods, components, "lods"));
    TRY(v.resize(q.vqp_lod_delta_quantization_parameter_sign, lods, 0, "lods"));
    for (unsigned i = 0; i < lods; ++i) {
      auto& value = q.vqp_lod_delta_quantization_parameter_value[i];
      auto& sign = q.vqp_lod_delta_quantization_parameter_sign[i];
      TRY(v.resize(value, components, 1, "components"));
      TRY(v.resize(sign, components, 0, "components"));
      for (unsigned k = 0; k < components; ++k) {
        TRY(v.ue(Name("vqp_lod_delta_quantization_parameter_value", i, k), value[k]));
        if (value[k]) {
          TRY(v.u(1, Name("vqp_lod_delta_quantization_parameter_sign", i, k), sign[k]));
        } else {
          TRY(v.infer(Name("vqp_lod_delta_quantization_parameter_sign", i, k), sign[k], 0));
        }
      }
    }
  }
  TRY(v.u(1, "vqp_direct_quantization_enabled_flag", q.vqp_direct_quantization_enabled_flag));
  if (!q.vqp_direct_quantization_enabled_flag) {
    TRY(v.se("vqp_bit_depth_offset", q.vqp_bit_depth_offset));
  } else {
    TRY(v.infer("vqp_bit_depth_offset", q.vqp_bit_depth_offset, 0));
  }
  return {};
}

template <class V, class L>
Status vdmc_lifting_transform_parameters(V& v, L& l, unsigned index, unsigned subdivision_count,
                                         bool directional_lifting) {
  auto scope =
      v.scope(Name("vdmc_lifting_transform_parameters", index), "ISO/IEC 23090-29 8.3.6.1.5");
  TRY(v.u(1, "vltp_skip_update_flag", l.vltp_skip_update_flag));
  TRY(v.resize(l.vltp_lifting_update_weight_numerator, subdivision_count, 0, "lods"));
  TRY(v.resize(l.vltp_lifting_update_weight_denominator_minus1, subdivision_count, 0, "lods"));
  for (unsigned i = 0; i < subdivision_count; ++i) {
    if (l.vltp_skip_update_flag) continue;
    if (i == 0) {
      TRY(v.u(1, "vltp_adaptive_update_weight_flag", l.vltp_adaptive_update_weight_flag));
      TRY(v.u(1, "vltp_valence_update_weight_flag", l.vltp_valence_update_weight_flag));
    }
    if (l.vltp_adaptive_update_weight_flag || i == 0) {
      TRY(v.ue(Name("vltp_lifting_update_weight_numerator", i),
               l.vltp_lifting_update_weight_numerator[i]));
      TRY(v.ue(Name("vltp_lifting_update_weight_denominator_minus1", i),
               l.vltp_lifting_update_weight_denominator_minus1[i]));
    }
  }
  TRY(v.u(1, "vltp_adaptive_prediction_weight_flag", l.vltp_adaptive_prediction_weight_flag));
  const unsigned coded = l.vltp_adaptive_prediction_weight_flag ? subdivision_count : 0;
  TRY(v.resize(l.vltp_lifting_prediction_weight_numerator, coded, 2, "lods"));
  TRY(v.resize(l.vltp_lifting_prediction_weight_denominator_minus1, coded, 0, "lods"));
  for (unsigned i = 0; i < coded; ++i) {
    TRY(v.ue(Name("vltp_lifting_prediction_weight_numerator", i),
             l.vltp_lifting_prediction_weight_numerator[i]));
    TRY(v.ue(Name("vltp_lifting_prediction_weight_denominator_minus1", i),
             l.vltp_lifting_prediction_weight_denominator_minus1[i]));
  }
  if (directional_lifting) {
    TRY(v.ue("vltp_directional_lifting_scale1", l.vltp_directional_lifting_scale1));
    TRY(v.ue("vltp_directional_lifting_delta_scale2", l.vltp_directional_lifting_delta_scale2));
    TRY(v.ue("vltp_directional_lifting_delta_scale3", l.vltp_directional_lifting_delta_scale3));
    TRY(v.ue("vltp_directional_lifting_scale_denominator_minus1",
             l.vltp_directional_lifting_scale_denominator_minus1));
  }
  return {};
}

template Status vdmc_lifting_transform_parameters(Measurer&, const VdmcLiftingTransformParameters&,
                                                  unsigned int, unsigned int, bool);
template Status vdmc_lifting_transform_parameters(Reader&, VdmcLiftingTransformParameters&,
                                                  unsigned int, unsigned int, bool);
template Status vdmc_lifting_transform_parameters(Writer&, VdmcLiftingTransformParameters&,
                                                  unsigned int, unsigned int, bool);
template Status vdmc_lifting_transform_parameters(Writer&, const VdmcLiftingTransformParameters&,
                                                  unsigned int, unsigned int, bool);
template Status vdmc_quantization_parameters(Measurer&, const VdmcQuantizationParameters&,
                                             unsigned int, unsigned int, unsigned int);
template Status vdmc_quantization_parameters(Reader&, VdmcQuantizationParameters&, unsigned int,
                                             unsigned int, unsigned int);
template Status vdmc_quantization_parameters(Writer&, VdmcQuantizationParameters&, unsigned int,
                                             unsigned int, unsigned int);
template Status vdmc_quantization_parameters(Writer&, const VdmcQuantizationParameters&,
                                             unsigned int, unsigned int, unsigned int);

}  // namespace v3c
