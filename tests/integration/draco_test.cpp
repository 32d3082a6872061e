// Draco through libdraco, against Debian's draco_decoder (package draco, installed by
// scripts/install-deps.sh): every test file of ../shared/streams/draco, meshes and point clouds,
// decodes through our Draco path to draco_decoder's points and faces, value for value; and the
// three Draco base meshes of s7, as our base-mesh decoder gives them, have draco_decoder's
// vertices and, corner for corner, its faces.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "support/assemble.hpp"
#include "support/ply.hpp"
#include "support/streams.hpp"
#include "v3c/decoder/basemesh/draco.hpp"

namespace v3c::decoder {
namespace {

namespace fs = std::filesystem;

class Draco : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("v3c-draco-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // draco_decoder's PLY of a Draco file.
  test::PlyMesh draco_decoder(const fs::path& drc) const {
    const fs::path ply = dir_ / (drc.stem().string() + ".ply");
    const std::string command =
        "draco_decoder -i '" + drc.string() + "' -o '" + ply.string() + "' > /dev/null 2>&1";
    test::PlyMesh mesh;
    if (std::system(command.c_str()) != 0) {
      ADD_FAILURE() << "draco_decoder (Debian package draco) failed or is missing: " << command;
      return mesh;
    }
    std::string error;
    EXPECT_TRUE(test::read_ply(ply, mesh, error)) << ply << ": " << error;
    return mesh;
  }

  fs::path dir_;
};

TEST_F(Draco, EveryTestFileDecodesToDracoDecodersPointsAndFaces) {
  V3C_REQUIRE_STREAMS();
  size_t files = 0, meshes = 0;
  for (const auto& entry : fs::directory_iterator(test::streams_dir() / "draco")) {
    if (entry.path().extension() != ".drc") continue;
    ++files;
    SCOPED_TRACE(entry.path().filename().string());
    const std::vector<uint8_t> bytes = test::read_file(entry.path());
    DracoGeometry g;
    const Status st = decode_draco(bytes, g);
    ASSERT_TRUE(st.ok()) << st.describe();
    const test::PlyMesh theirs = draco_decoder(entry.path());
    ASSERT_EQ(g.points, theirs.positions.size());
    ASSERT_EQ(g.point_positions.size(), g.points);
    size_t differing = 0;
    for (size_t p = 0; p < g.points; ++p)
      differing += g.positions.at(g.point_positions[p]) != theirs.positions[p];
    EXPECT_EQ(differing, 0u) << "points whose position differs";
    meshes += g.mesh;
    ASSERT_EQ(g.faces.size(), theirs.faces.size());
    for (size_t f = 0; f < g.faces.size(); ++f) {
      const std::vector<int64_t> face(g.faces[f].begin(), g.faces[f].end());
      ASSERT_EQ(face, theirs.faces[f]) << "face " << f;
    }
  }
  EXPECT_EQ(files, 25u);  // MANIFEST: 25 files
  EXPECT_GT(meshes, 0u);
  EXPECT_LT(meshes, files);  // point clouds among them
}

// MANIFEST: s7's Draco payloads start with the DRACO magic inside the submesh data unit and
// decode with draco_decoder to 215 vertices and 430 triangles (its PLY has a point a distinct
// position and texture coordinate, 215 distinct positions among them).
TEST_F(Draco, S7BaseMeshesAreDracoDecodersMeshes) {
  V3C_REQUIRE_STREAMS();
  const fs::path s7 =
      test::streams_dir() / "vdmc" / "s7_ai_draco_basemesh" / "s7_ai_draco_basemesh.vdmc";
  FrameAssembler::Options options;
  options.decode_base_mesh = true;
  const test::Assembled d = test::assemble(s7, options);
  ASSERT_EQ(d.frames.size(), 3u);
  for (const AssembledFrame& f : d.frames) {
    SCOPED_TRACE("frame " + std::to_string(f.output_index));
    ASSERT_TRUE(f.base_mesh && f.base_mesh->decoded);
    ASSERT_EQ(f.base_mesh->layers.size(), 1u);
    const std::vector<uint8_t>& rbsp = f.base_mesh->layers[0].nal().rbsp;
    const std::string magic = "DRACO";
    const auto start = std::search(rbsp.begin(), rbsp.end(), magic.begin(), magic.end());
    ASSERT_NE(start, rbsp.end());
    const fs::path drc = dir_ / ("s7_" + std::to_string(f.output_index) + ".drc");
    std::ofstream(drc, std::ios::binary)
        .write(reinterpret_cast<const char*>(&*start), std::distance(start, rbsp.end()));
    const test::PlyMesh theirs = draco_decoder(drc);
    const Mesh& ours = *f.base_mesh->decoded->submeshes.at(0).mesh;
    const std::set<std::array<double, 3>> distinct(theirs.positions.begin(),
                                                   theirs.positions.end());
    EXPECT_EQ(distinct.size(), 215u);
    EXPECT_EQ(ours.positions.size(), 215u);
    ASSERT_EQ(ours.triangles.size(), theirs.faces.size());
    EXPECT_EQ(ours.triangles.size(), 430u);
    size_t differing = 0;
    for (size_t t = 0; t < ours.triangles.size(); ++t)
      for (size_t c = 0; c < 3; ++c)
        differing += ours.positions.at(static_cast<size_t>(ours.triangles[t][c])) !=
                     theirs.positions.at(static_cast<size_t>(theirs.faces[t].at(c)));
    EXPECT_EQ(differing, 0u) << "corners whose position differs";
  }
}

}  // namespace
}  // namespace v3c::decoder
