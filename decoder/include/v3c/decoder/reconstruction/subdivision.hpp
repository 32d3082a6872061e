// The subdivision process of V-DMC reconstruction (ISO/IEC 23090-29, 11.2.3): a base mesh split
// iteration by iteration, each triangle into four, each iteration by its own method, positions
// and texture coordinates alike, in the arithmetic and numbering of the V-DMC test model v14
// (the order of its double operations, and its vertex and triangle order, which the
// displacements and the conformance hashes depend on). In the edge-length adaptive variant the
// last iteration splits only the edges whose length reaches twice the threshold (on the 16-bit
// grid, measured on the mid-point geometry), and a triangle with one or two split sides is cut
// into two or three.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "v3c/decoder/mesh/mesh.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

// asve_subdivision_method (and its AFPS and patch overrides); the model takes 4 to 7 as mid-point.
enum SubdivisionMethod : uint32_t {
  SUBDIVISION_MID_POINT = 0,
  SUBDIVISION_LOOP = 1,
  SUBDIVISION_NORMAL = 2,
  SUBDIVISION_PYTHAGOREAN = 3,
};

// Cumulative counts after an iteration (level 0: the base mesh).
struct SubdivisionLevel {
  size_t points = 0, triangles = 0, texcoords = 0, texcoord_triangles = 0;
};

struct SubdividedMesh {
  Mesh mesh;
  std::vector<SubdivisionLevel> levels;  // one more than the iterations
  // Of each vertex a level adds, the edge it splits (smaller end first); {-1, -1} for the base.
  std::vector<std::array<int32_t, 2>> parents, texcoord_parents;
  std::vector<uint32_t> base_valences;  // of each base vertex: its distinct neighbours
  // The vertex normals of the last normal-based iteration, where one ran (for the positions up
  // to that level): what the model interpolates afterwards in place of the base mesh's.
  std::vector<std::array<double, 3>> normals;
};

// The edge-length adaptive variant (asve_subdivision_min_edge_length and its overrides): the
// threshold (0: every edge is split) and the shift to the 16-bit grid (16 minus the geometry bit
// depth).
struct EdgeLengthLimit {
  uint32_t min_edge_length = 0;
  int32_t shift = 0;
};

// Each iteration by methods[i]. `max_bytes` bounds the memory of the result (an error beyond it).
[[nodiscard]] Status subdivide(const Mesh& base, std::span<const uint32_t> methods,
                               uint64_t max_bytes, SubdividedMesh& out,
                               const EdgeLengthLimit& edge_length = {});

}  // namespace v3c::decoder
