// The motion-coded (P) submeshes of the base mesh (the V-DMC test model's motion codec,
// bmsps_inter_mesh_codec_id): a motion vector a vertex added to the reference submesh's
// positions, clipped to the BMSPS bit depth; connectivity and texture coordinates are the
// reference's. Vectors are coded in groups, each component skipped or predicted (zero, or the
// mean of the vertex's lower neighbours, truncated or rounded) with an arithmetic-coded residual;
// duplicate vertices may take their representative's vector.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "v3c/decoder/mesh/mesh.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

// What an intra submesh leaves for the motion of the frames that reference it, directly or
// through other P frames.
struct MotionTables {
  std::vector<int32_t> representative;           // the first vertex at the same position
  std::vector<std::vector<int32_t>> neighbours;  // lower-numbered neighbours, at most the maximum
};

// `max_neighbours` bmsps_inter_mesh_max_num_neighbours_minus1 + 1; without representatives
// (bmptc_motion_vector_derivation_disable_flag) every vertex is its own.
MotionTables motion_tables(const Mesh& intra, unsigned max_neighbours, bool representatives);

// `payload` the motion buffer (the BMSPS's motion prefix data, if any, then the data unit's).
[[nodiscard]] Status decode_motion(std::span<const uint8_t> payload, const Mesh& reference,
                                   const MotionTables& tables, unsigned bit_depth, Mesh& out);

}  // namespace v3c::decoder
