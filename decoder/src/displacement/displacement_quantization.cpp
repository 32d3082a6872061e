// The inverse quantisation of arithmetic-coded displacements (ISO/IEC 23090-29 Annex J), in the
// fixed point of the V-DMC test model v14.
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>

#include "v3c/decoder/displacement/displacement_decoder.hpp"

#include "../failure.hpp"

namespace v3c::decoder {
namespace {

// The signed per-LoD QP delta of a parameter set's quantisation parameters (0 where it has none).
int64_t lod_delta(const DisplQuantizationParameters& q, size_t lod, size_t dim) {
  if (lod >= q.dqp_lod_delta_quantization_parameter_value.size()) return 0;
  const auto& value = q.dqp_lod_delta_quantization_parameter_value[lod];
  const auto& sign = q.dqp_lod_delta_quantization_parameter_sign[lod];
  if (dim >= value.size()) return 0;
  const auto v = static_cast<int64_t>(value[dim]);
  return dim < sign.size() && sign[dim] ? -v : v;
}

// QuantizationParameter[l][d]: with per-LoD quantisation, the DSPS reference QP moved by the DSPS
// delta, then by the DFPS's (where it signals its own), then by the header's (where it
// overrides); a level with more levels of detail than the one above takes that level's LoD 0.
int64_t quantization_parameter(const DisplacementHeader& h, const DisplSequenceParameterSet& dsps,
                               const DisplFrameParameterSet& dfps,
                               const DisplQuantizationParameters& q, size_t lods, size_t l,
                               size_t d) {
  if (!q.dqp_lod_quantization_flag)
    return d < q.dqp_quantization_parameters.size() ? q.dqp_quantization_parameters[d] : 0;
  const size_t sps_lods = dsps.dsps_subdivision_iteration_count + 1u;
  const size_t fps_lods = dfps.dfps_subdivision_iteration_count + 1u;
  auto sps_qp = [&](size_t lod) {
    return int64_t{dsps.dsps_displacement_reference_qp_minus49} + 49 +
           lod_delta(dsps.quantization, lod, d);
  };
  auto fps_qp = [&](size_t lod) {
    const int64_t delta =
        dfps.dfps_quantization_parameters_enable_flag ? lod_delta(dfps.quantization, lod, d) : 0;
    return sps_qp(fps_lods <= sps_lods ? lod : 0) + delta;
  };
  if (h.dh_quantization_override_flag)
    return fps_qp(lods <= fps_lods ? l : 0) + lod_delta(h.quantization, l, d);
  if (dfps.dfps_quantization_parameters_enable_flag) return fps_qp(lods <= fps_lods ? l : 0);
  return sps_qp(lods <= sps_lods ? l : 0);
}

}  // namespace

Status dequantize_displacement_levels(DisplacementLevels& levels, const DisplacementHeader& h,
                                      const DisplSequenceParameterSet& dsps,
                                      const DisplFrameParameterSet& dfps) {
  const unsigned components = dsps.components();
  const size_t lods = h.dh_vertex_count_lod.size();
  // The parameters in force: the header's where it overrides them, else the DFPS's where it
  // signals them, else the DSPS's.
  const DisplQuantizationParameters& q = h.dh_quantization_override_flag ? h.quantization
                                         : dfps.dfps_quantization_parameters_enable_flag
                                             ? dfps.quantization
                                             : dsps.quantization;
  const int64_t bit_depth = dsps.dsps_geometry_3d_bit_depth_minus1 + 1;
  static constexpr int64_t kScale[6] = {2048, 2299, 2580, 2896, 3251, 3649};
  auto inverse_scale = [&](size_t l, size_t d, int64_t& out) -> Status {
    const int64_t qp = quantization_parameter(h, dsps, dfps, q, lods, l, d);
    if (qp < 4 || qp > 100)
      return failure(
          fmt::format("the quantisation parameter of LoD {}, component {} is {}, "
                      "outside 4..100",
                      l, d, qp));
    const int64_t shift = bit_depth - q.dqp_bit_depth_offset + (qp - 4) / 6 - 4;
    if (shift < 0 || shift > 40)
      return failure(fmt::format("the inverse scale of LoD {}, component {} needs a shift of {}", l,
                                 d, shift));
    out = kScale[(qp - 4) % 6] << shift;
    return {};
  };
  std::vector<std::array<int64_t, 3>> iscale(lods, {0, 0, 0});
  for (size_t l = 0; l < lods; ++l)
    for (size_t d = 0; d < components; ++d) {
      if (q.dqp_lod_quantization_flag || l == 0) {
        TRY(inverse_scale(l, d, iscale[l][d]));
        continue;
      }
      const unsigned step =
          d < q.dqp_log2_lod_inverse_scale.size() ? q.dqp_log2_lod_inverse_scale[d] : 0;
      if (iscale[l - 1][d] >= (int64_t{1} << (56 - step)))
        return failure(fmt::format("the inverse scale of LoD {} overflows", l));
      iscale[l][d] = iscale[l - 1][d] << step;
    }

  // The offsets' precisions are predicted level to level (the sign is not), in 8 bits as the
  // model keeps them.
  const bool offsets = dsps.dsps_inverse_quantization_offset_present_flag && h.dh_iq_offset_flag;
  std::vector<std::array<std::array<std::array<int8_t, 3>, 3>, 3>> offset(lods);
  if (offsets) {
    if (h.iq_offsets.size() < lods) return failure("fewer inverse-quantisation offsets than LoDs");
    for (size_t l = 0; l < lods; ++l)
      for (size_t k = 0; k < components && k < h.iq_offsets[l].size(); ++k)
        for (size_t z = 0; z < 3; ++z) {
          const DisplIqOffset& o = h.iq_offsets[l][k][z];
          auto& to = offset[l][k][z];
          to[0] = o.dh_iq_offset_sign ? 1 : 0;
          to[1] = static_cast<int8_t>(o.dh_iq_offset_first_precision);
          to[2] = static_cast<int8_t>(o.dh_iq_offset_second_precision);
          if (l > 0)
            for (size_t m = 1; m < 3; ++m)
              to[m] = static_cast<int8_t>(to[m] + offset[l - 1][k][z][m]);
        }
  }
  // 2^(23 + 6) >> p: an offset precision in the scaled domain (23 fraction bits beyond 1/64).
  auto offset_part = [](int8_t p) -> int64_t { return p >= 30 ? 0 : (int64_t{1} << 29) >> p; };

  // With room for the offset and the rounding.
  constexpr int64_t kLargest = INT64_MAX / 2;
  uint64_t start = 0;
  for (size_t l = 0; l < lods; ++l) {
    const uint64_t end = std::min<uint64_t>(start + h.dh_vertex_count_lod[l], levels.size());
    for (uint64_t v = start; v < end; ++v)
      for (size_t k = 0; k < components; ++k) {
        int64_t& x = levels[size_t(v)][k];
        const int64_t s = iscale[l][k];
        if (x > kLargest / s || x < -(kLargest / s))
          return failure(fmt::format("the level of vertex {} is too large to dequantise", v));
        int64_t value = x * s;
        if (offsets) {
          const auto& o = offset[l][k][x == 0 ? 0 : x > 0 ? 1 : 2];
          if (o[1] < 0 || o[2] < 0)
            return failure(fmt::format(
                "the inverse-quantisation offset of LoD {}, component {} has a negative precision",
                l, k));
          const int64_t add = offset_part(o[1]) + offset_part(o[2]);
          value += o[0] ? -add : add;
        }
        const int64_t half = int64_t{1} << 22;
        x = value < 0 ? -((-value + half) >> 23) : (value + half) >> 23;
      }
    start = end;
  }
  return {};
}

}  // namespace v3c::decoder
