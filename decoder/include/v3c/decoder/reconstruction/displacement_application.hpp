// Applying the displacements of V-DMC reconstruction (ISO/IEC 23090-29, 11.2.7 and 11.2.8) as the
// V-DMC test model v14 does: each subdivided vertex's normal (area-weighted over the subdivided
// mesh, or computed on the base mesh and interpolated level by level), its local frame (the
// tangent from the axis along which the normal is smallest, the bitangent n x t), the position
// moved by d0 n + d1 t + d2 b (or by d itself in the canonical system) and clipped.
#pragma once

#include <array>
#include <vector>

#include "v3c/decoder/reconstruction/subdivision.hpp"

namespace v3c::decoder {

struct VertexFrame {
  std::array<double, 3> normal{}, tangent{}, bitangent{};
};

// The frames of every vertex of `mesh`: with `interpolate` (asve_interpolate_subdivided_normals_
// flag) from `base`'s normals (or those of the last normal-based iteration) interpolated along
// the subdivision's edges; otherwise from the subdivided mesh.
std::vector<VertexFrame> vertex_frames(const SubdividedMesh& mesh, const Mesh& base,
                                       bool interpolate);

// Moves each position by its displacement: `local` the local coordinate system
// (mdu_displacement_coordinate_system 1), then clips it: below 0 to 0, at or above 2^bit_depth to
// 2^bit_depth - 1 (values between 2^bit_depth - 1 and 2^bit_depth stay, as in the model).
void apply_displacements(Mesh& mesh, const std::vector<std::array<double, 3>>& displacements,
                         const std::vector<VertexFrame>& frames, bool local, unsigned bit_depth);

}  // namespace v3c::decoder
