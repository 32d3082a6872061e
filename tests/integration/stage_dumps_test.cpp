// Our decoding against the reference decoder's per-stage dumps (stages/ of s1, s2, s3, s14, s15
// and s16; stages/README.md): a stage that agrees here is bit-exact with the model up to that
// point of the reconstruction. Today: stage 1, the base mesh as the subdivision receives it
// (after base-mesh decoding, intra or inter, and every conversion), of every frame and submesh.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <string>

#include "support/archive.hpp"
#include "support/assemble.hpp"
#include "support/stage_dumps.hpp"
#include "support/streams.hpp"

namespace v3c::decoder {
namespace {

namespace fs = std::filesystem;

class StageDumps : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("v3c-stages-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(StageDumps, BaseMeshesAreWhatTheSubdivisionReceives) {
  V3C_REQUIRE_STREAMS();
  const auto streams = test::streams_with_stage_dumps();
  EXPECT_EQ(streams.size(), 6u);  // MANIFEST: s1, s2, s3, s14, s15, s16
  size_t files = 0;
  for (const fs::path& stream : streams) {
    SCOPED_TRACE(stream.stem().string());
    const fs::path dumps = dir_ / stream.stem();
    ASSERT_TRUE(test::extract_archive(stream.parent_path() / "stages" / "stages.tar.xz", dumps));
    FrameAssembler::Options options;
    options.decode_base_mesh = true;
    const test::Assembled d = test::assemble(stream, options);
    for (const auto& entry : fs::recursive_directory_iterator(dumps)) {
      const std::string name = entry.path().filename().string();
      std::smatch m;
      if (!std::regex_match(name, m, std::regex("f(\\d{4})_sm(\\d+)_1_base\\.txt"))) continue;
      ++files;
      SCOPED_TRACE(name);
      const size_t frame = std::stoul(m[1]);
      const auto index = static_cast<uint32_t>(std::stoul(m[2]));
      ASSERT_LT(frame, d.frames.size());
      const AssembledFrame& f = d.frames[frame];
      ASSERT_TRUE(f.base_mesh && f.base_mesh->decoded);
      const Mesh* ours = nullptr;
      for (const DecodedSubmesh& s : f.base_mesh->decoded->submeshes)
        if (s.submesh_index == index) ours = s.mesh.get();
      ASSERT_NE(ours, nullptr);
      test::StageMesh theirs;
      std::string error;
      ASSERT_TRUE(test::read_stage_mesh(entry.path(), theirs, error)) << error;
      EXPECT_EQ(ours->positions, theirs.positions);
      EXPECT_EQ(ours->triangles, theirs.triangles);
      EXPECT_EQ(ours->texcoords, theirs.texcoords);
      EXPECT_EQ(ours->texcoord_triangles, theirs.texcoord_triangles);
    }
  }
  EXPECT_EQ(files, 19u);  // every frame of each stream, both submeshes of s14
}

}  // namespace
}  // namespace v3c::decoder
