// A reader of binary little-endian PLY files as other tools write them (draco_decoder), for the
// tests that compare our meshes with theirs: vertex positions and face vertex indices; other
// properties are skipped by their size.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace v3c::test {

struct PlyMesh {
  std::vector<std::array<double, 3>> positions;  // x, y, z of each vertex, as written
  std::vector<std::vector<int64_t>> faces;       // vertex_indices of each face
};

// False, with `error` set, when the file is not PLY of that kind.
bool read_ply(const std::filesystem::path& path, PlyMesh& out, std::string& error);

}  // namespace v3c::test
