// A reader of binary little-endian PLY files as other tools write them (draco_decoder, the
// reference decoder's exact PLY files), for the tests that compare our meshes with theirs:
// vertex positions and normals, face vertex indices and per-corner texture coordinates; other
// properties are skipped by their size.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace v3c::test {

struct PlyMesh {
  std::vector<std::array<double, 3>> positions;     // x, y, z of each vertex, as written
  std::vector<std::array<double, 3>> normals;       // nx, ny, nz of each vertex, where it has them
  std::vector<std::vector<int64_t>> faces;          // vertex_indices of each face
  std::vector<std::vector<double>> face_texcoords;  // texcoord of each face, where it has them
};

// A .xz file decompressed to `out` (with xz -dc); false, with a test failure, when it cannot be.
bool decompress_xz(const std::filesystem::path& xz, const std::filesystem::path& out);

// False, with `error` set, when the file is not PLY of that kind.
bool read_ply(const std::filesystem::path& path, PlyMesh& out, std::string& error);

}  // namespace v3c::test
