// ac_displacement: the arithmetic-coded data of a displacement data unit entropy decoded and
// inverse quantised, under a header made from the input's first bytes. Byte 0: bits 0-1 the
// levels of detail minus 1, bit 2 three components (else one), bit 3 inverse-quantisation
// offsets, bits 4-7 the QP step (QP 10 + 6 * step, at most 100); then 4 bytes a level of detail:
// its vertex count (16 bits, little-endian), its sub-blocks minus 1, its offset precisions (low
// and high nibble); the rest is the coded data. At most kMaxVertices vertices are decoded (a
// larger count must be refused). A decoded frame must have a value per vertex, leave the
// components it does not code at 0 and, before inverse quantisation, hold whole levels.
#include <algorithm>
#include <span>

#include "fuzz_main.hpp"
#include "fuzz_support.hpp"
#include "v3c/decoder/displacement/displacement_decoder.hpp"

namespace {

constexpr uint64_t kMaxVertices = 16384;

[[noreturn]] void fault(const char* what) { v3c::fuzz::invariant_broken("ac_displacement", what); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const unsigned lods = 1 + (data[0] & 3u);
  if (size < 1 + 4 * size_t{lods}) return 0;
  const unsigned components = (data[0] & 4u) ? 3 : 1;
  v3c::DisplSequenceParameterSet dsps;
  dsps.dsps_single_dimension_flag = components == 1;
  dsps.dsps_geometry_3d_bit_depth_minus1 = 9;
  dsps.dsps_inverse_quantization_offset_present_flag = (data[0] & 8u) != 0;
  dsps.quantization.dqp_quantization_parameters.assign(
      components, static_cast<uint8_t>(std::min(10u + 6u * (data[0] >> 4), 100u)));
  dsps.quantization.dqp_log2_lod_inverse_scale.assign(components, 1);
  v3c::DisplFrameParameterSet dfps;
  v3c::DisplacementHeader h;
  h.dh_type = v3c::kIDispl;
  h.dh_subdivision_iteration_count = static_cast<uint8_t>(lods - 1);
  h.dh_iq_offset_flag = dsps.dsps_inverse_quantization_offset_present_flag;
  h.iq_offsets.resize(lods);
  for (unsigned l = 0; l < lods; ++l) {
    const uint8_t* p = data + 1 + 4 * l;
    h.dh_vertex_count_lod.push_back(uint32_t{p[0]} | uint32_t{p[1]} << 8);
    h.dh_lod_split_flag.push_back(p[2] != 0);
    h.dh_num_subblock_lod_minus1.push_back(p[2]);
    h.iq_offsets[l].resize(components);
    for (auto& zones : h.iq_offsets[l])
      for (size_t z = 0; z < 3; ++z) zones[z] = {z == 2, int32_t{p[3] & 15}, int32_t{p[3] >> 4}};
  }
  const std::span<const uint8_t> payload(data + 1 + 4 * lods, size - 1 - 4 * size_t{lods});
  v3c::decoder::DisplacementLevels levels;
  if (!v3c::decoder::decode_displacement_levels(payload, h, components, kMaxVertices, levels).ok())
    return 0;
  uint64_t total = 0;
  for (uint32_t c : h.dh_vertex_count_lod) total += c;
  if (total > kMaxVertices) fault("more vertices decoded than allowed");
  if (levels.size() != total) fault("not a value per vertex");
  for (const auto& v : levels)
    for (size_t k = 0; k < 3; ++k) {
      if (k >= components && v[k] != 0) fault("a component that is not coded has a value");
      if (v[k] % 64 != 0) fault("a level that is not whole");
    }
  if (!v3c::decoder::dequantize_displacement_levels(levels, h, dsps, dfps).ok()) return 0;
  if (levels.size() != total) fault("inverse quantisation changed the vertex count");
  for (const auto& v : levels)
    for (size_t k = components; k < 3; ++k)
      if (v[k] != 0) fault("inverse quantisation gave a component that is not coded a value");
  return 0;
}
