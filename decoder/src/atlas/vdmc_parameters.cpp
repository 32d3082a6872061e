#include "vdmc_parameters.hpp"

#include <algorithm>
#include <cmath>

namespace v3c::decoder {

DisplacementQuantization derive_quantization(const VdmcQuantizationParameters& q, int qp_index,
                                             unsigned lod_count, bool coded,
                                             const AtlasSequenceParameterSet& asps,
                                             const DisplacementQuantization* reference,
                                             unsigned reference_lods) {
  const AspsVdmcExtension& asve = asps.vdmc;
  const unsigned components = std::min(asve.displacement_components(), 3u);
  DisplacementQuantization d;
  d.lod_quantization = q.vqp_lod_quantization_flag;
  d.direct_quantization = q.vqp_direct_quantization_enabled_flag;
  d.bit_depth_offset = q.vqp_bit_depth_offset;
  if (!q.vqp_lod_quantization_flag)
    for (unsigned k = 0; k < components && k < q.vqp_log2_lod_inverse_scale.size(); ++k)
      d.log2_lod_inverse_scale[k] = q.vqp_log2_lod_inverse_scale[k];
  d.lod_qp.assign(lod_count, {0, 0, 0});
  d.inverse_scale.assign(lod_count, {0, 0, 0});
  for (unsigned l = 0; l < lod_count; ++l) {
    for (unsigned k = 0; k < components; ++k) {
      if (!q.vqp_lod_quantization_flag) {
        d.lod_qp[l][k] =
            k < q.vqp_quantization_parameters.size() ? q.vqp_quantization_parameters[k] : 0;
        continue;
      }
      int delta = 0;
      if (coded && l < q.vqp_lod_delta_quantization_parameter_value.size() &&
          k < q.vqp_lod_delta_quantization_parameter_value[l].size()) {
        const int64_t value = q.vqp_lod_delta_quantization_parameter_value[l][k];
        const bool negative = q.vqp_lod_delta_quantization_parameter_sign[l][k] != 0;
        // The model keeps the delta in 8 bits.
        delta = static_cast<int8_t>(negative ? -value : value);
      }
      double base = 49;
      if (qp_index == 0) {
        base = static_cast<double>(int64_t{asve.asve_displacement_reference_qp_minus49} + 49);
      } else if (reference && !reference->lod_qp.empty()) {
        // Beyond the levels of the set above, its level 0.
        const unsigned from = lod_count <= reference_lods ? l : 0;
        base = from < reference->lod_qp.size() ? reference->lod_qp[from][k] : 0;
      }
      d.lod_qp[l][k] = base + delta;
    }
  }
  const int64_t bit_depth = asps.asps_geometry_3d_bit_depth_minus1 + 1;
  for (unsigned l = 0; l < lod_count; ++l) {
    for (unsigned k = 0; k < components; ++k) {
      const double qp = d.lod_qp[l][k];
      // The model's operations, in its order.
      d.inverse_scale[l][k] =
          d.direct_quantization
              ? 1.0 / std::max(1.0, std::min(qp, 100.0))
              : std::pow(0.5,
                         static_cast<double>(16 + int64_t{q.vqp_bit_depth_offset} - bit_depth) +
                             (4 - qp) / 6.0);
    }
  }
  if (!d.lod_quantization) {
    // Level 0's scale, each further level scaled by 2^vqp_log2_lod_inverse_scale.
    for (unsigned l = 1; l < lod_count; ++l)
      for (unsigned k = 0; k < components; ++k)
        d.inverse_scale[l][k] =
            d.inverse_scale[l - 1][k] * std::pow(2, d.log2_lod_inverse_scale[k]);
  }
  return d;
}

void derive_lifting_weights(const VdmcLiftingTransformParameters& l, unsigned iterations,
                            LiftingParameters& out) {
  out.skip_update = l.vltp_skip_update_flag;
  out.update_weight.assign(iterations, 0);
  out.prediction_weight.assign(iterations, 0);
  auto at = [](const std::vector<uint32_t>& v, unsigned i) { return i < v.size() ? v[i] : 0u; };
  if (!out.skip_update) {
    out.valence_update_weight = l.vltp_valence_update_weight_flag;
    for (unsigned i = 0; i < iterations; ++i) {
      out.update_weight[i] =
          l.vltp_adaptive_update_weight_flag || i == 0
              ? static_cast<double>(at(l.vltp_lifting_update_weight_numerator, i)) /
                    static_cast<double>(at(l.vltp_lifting_update_weight_denominator_minus1, i) + 1)
              : out.update_weight[0];
    }
  }
  for (unsigned i = 0; i < iterations; ++i) {
    // Without adaptive prediction weights, 1 / 2.
    const uint32_t num = l.vltp_adaptive_prediction_weight_flag
                             ? at(l.vltp_lifting_prediction_weight_numerator, i)
                             : 1;
    const uint32_t den_minus1 = l.vltp_adaptive_prediction_weight_flag
                                    ? at(l.vltp_lifting_prediction_weight_denominator_minus1, i)
                                    : 1;
    out.prediction_weight[i] = static_cast<double>(num) / static_cast<double>(den_minus1 + 1);
  }
}

uint8_t afps_subdivision_method(const AtlasFrameParameterSet& afps,
                                const AtlasSequenceParameterSet& asps, unsigned it) {
  const AfpsVdmcExtension& afve = afps.vdmc;
  if (afve.afve_subdivision_method_present_flag)
    return it < afve.afve_subdivision_method.size() ? afve.afve_subdivision_method[it] : 0;
  const auto& m = asps.vdmc.asve_subdivision_method;
  return it < m.size() ? m[it] : 0;
}

uint16_t afps_subdivision_min_edge_length(const AtlasFrameParameterSet& afps,
                                          const AtlasSequenceParameterSet& asps) {
  const AfpsVdmcExtension& afve = afps.vdmc;
  if (!asps.vdmc.asve_edge_based_subdivision_flag || afve.afve_subdivision_iteration_count == 0)
    return 0;
  if (afve.afve_edge_based_subdivision_flag) return afve.afve_subdivision_min_edge_length;
  return asps.vdmc.asve_subdivision_iteration_count ? asps.vdmc.asve_subdivision_min_edge_length
                                                    : 0;
}

const VdmcQuantizationParameters& afps_quantization(const AtlasFrameParameterSet& afps,
                                                    const AtlasSequenceParameterSet& asps) {
  return afps.vdmc.afve_quantization_parameters_present_flag ? afps.vdmc.quantization
                                                             : asps.vdmc.quantization;
}

const VdmcLiftingTransformParameters& afps_lifting(const AtlasFrameParameterSet& afps,
                                                   const AtlasSequenceParameterSet& asps) {
  const AfpsVdmcExtension& afve = afps.vdmc;
  return afve.afve_transform_method == VDMC_TRANSFORM_LINEAR_LIFTING &&
                 afve.afve_transform_parameters_present_flag
             ? afve.lifting
             : asps.vdmc.lifting;
}

}  // namespace v3c::decoder
