// The reference decoder's per-stage dumps (stages/ of some V-DMC streams, stages/README.md of
// each): their mesh files read back exactly (the doubles are printed with %.17g).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace v3c::test {

struct StageMesh {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<int32_t, 3>> triangles;
  std::vector<std::array<double, 2>> texcoords;
  std::vector<std::array<int32_t, 3>> texcoord_triangles;
};

// A mesh file (1_base, 2_subdiv, 7_final); false, with `error` set, when it is not one.
bool read_stage_mesh(const std::filesystem::path& path, StageMesh& out, std::string& error);

// A file of rows of `columns` doubles a line (3_disp_dequant, 4_disp_lifted, 5_normals,
// 6_displaced); false, with `error` set, when a line is not that.
bool read_stage_rows(const std::filesystem::path& path, size_t columns,
                     std::vector<std::vector<double>>& out, std::string& error);

// The streams that have stage dumps: <streams>/vdmc/<name>/stages/stages.tar.xz.
std::vector<std::filesystem::path> streams_with_stage_dumps();

}  // namespace v3c::test
