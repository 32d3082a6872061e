// Meshes read back from files: binary little-endian PLY as v3c, the reference decoder and other
// tools (draco_decoder) write it, and OBJ; for `v3c hash` and the tests that compare meshes.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "v3c/decoder/mesh/mesh.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

// What a PLY file holds of a mesh; other properties are skipped by their size.
struct PlyData {
  std::vector<std::array<double, 3>> positions;      // vertex x, y, z
  std::vector<std::array<double, 3>> normals;        // vertex nx, ny, nz, where present
  std::vector<std::vector<int64_t>> faces;           // face vertex_indices
  std::vector<std::vector<double>> face_texcoords;   // face texcoord (per corner u, v)
  std::vector<std::vector<int64_t>> texcoord_faces;  // face texcoord_indices (v3c's)
  std::vector<std::array<double, 2>> texcoords;      // element texcoord u, v (v3c's)
};
[[nodiscard]] Status read_ply(std::span<const uint8_t> bytes, PlyData& out);

// The mesh a PLY file gives: triangles; texture coordinates from its texcoord element and
// indices where it has them, else each corner's values numbered in order of first use (equal
// values one coordinate).
[[nodiscard]] Status ply_mesh(const PlyData& ply, Mesh& out);

// An OBJ file's v, vt, vn and f lines (f a, a/b, a/b/c or a//c; triangles only).
[[nodiscard]] Status read_obj(std::string_view text, Mesh& out);

// The mesh of a file by its name's extension (.ply or .obj, in any case); an error for others.
[[nodiscard]] Status read_mesh_file(std::string_view file_name, std::span<const uint8_t> bytes,
                                    Mesh& out);
// Whether read_mesh_file reads a file of this name.
bool is_mesh_file_name(std::string_view file_name);

}  // namespace v3c::decoder
