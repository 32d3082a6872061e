// The inverse lifting transform of V-DMC reconstruction (ISO/IEC 23090-29, 11.2.6), as the V-DMC
// test model v14 computes it: level by level, coarse to fine, over the vertices each subdivision
// iteration added, the lifting offset (component 0), then the update of each vertex's two
// parents, then its prediction from them, each with the directional correction where enabled.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "v3c/decoder/atlas/mesh_patch.hpp"
#include "v3c/decoder/reconstruction/subdivision.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

struct LiftingFlags {
  bool offsets = false;      // asve_lifting_offset_present_flag (the ASPS's, as the model takes it)
  bool directional = false;  // asve_directional_lifting_present_flag
};

// `displacements`: a row per subdivided vertex of `mesh` (at least its vertex count).
[[nodiscard]] Status inverse_lifting(std::vector<std::array<double, 3>>& displacements,
                                     const SubdividedMesh& mesh, const LiftingParameters& lifting,
                                     LiftingFlags flags);

}  // namespace v3c::decoder
