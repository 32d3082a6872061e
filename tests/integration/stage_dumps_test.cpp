// Our decoding against the reference decoder's per-stage dumps (stages/ of s1, s2, s3, s14, s15
// and s16; stages/README.md): a stage that agrees here is bit-exact with the model up to that
// point of the reconstruction. Today: stage 1, the base mesh as the subdivision receives it
// (after base-mesh decoding, intra or inter, and every conversion), and stage 2, the subdivided
// mesh (mid-point, Loop, normal-based and Pythagorean iterations), of every frame and submesh;
// stages 3 and 4, the displacements after inverse quantisation (from the geometry video, or
// arithmetic-coded: s2) and after inverse lifting, and stages 5 and 6, the vertex frames and the
// displaced positions.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "support/archive.hpp"
#include "support/assemble.hpp"
#include "support/geometry_video.hpp"
#include "support/stage_dumps.hpp"
#include "support/streams.hpp"
#include "v3c/decoder/reconstruction/displacement_application.hpp"
#include "v3c/decoder/reconstruction/displacements.hpp"
#include "v3c/decoder/reconstruction/frame_reconstruction.hpp"
#include "v3c/decoder/reconstruction/lifting.hpp"
#include "v3c/decoder/reconstruction/subdivision.hpp"
#include "v3c/decoder/reconstruction/zippering.hpp"
#include "v3c/decoder/video/video_decoder.hpp"

namespace v3c::decoder {
namespace {

namespace fs = std::filesystem;

class StageDumps : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("v3c-stages-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }

  struct Dump {
    fs::path path;
    const AssembledFrame* frame = nullptr;
    const DecodedSubmesh* submesh = nullptr;
  };
  // Every dump file of a stage ("1_base", ...) of every stream, with the frame and submesh it is
  // of; `check` runs on each.
  size_t for_each_dump(const std::string& stage, const std::function<void(const Dump&)>& check) {
    size_t files = 0;
    const auto streams = test::streams_with_stage_dumps();
    EXPECT_EQ(streams.size(), 6u);  // MANIFEST: s1, s2, s3, s14, s15, s16
    for (const fs::path& stream : streams) {
      SCOPED_TRACE(stream.stem().string());
      const fs::path dumps = dir_ / stream.stem();
      if (!test::extract_archive(stream.parent_path() / "stages" / "stages.tar.xz", dumps))
        continue;
      FrameAssembler::Options options;
      options.decode_base_mesh = true;
      options.decode_displacements = true;
      const test::Assembled d = test::assemble(stream, options);
      for (const auto& entry : fs::recursive_directory_iterator(dumps)) {
        const std::string name = entry.path().filename().string();
        std::smatch m;
        if (!std::regex_match(name, m, std::regex("f(\\d{4})_sm(\\d+)_" + stage + "\\.txt")))
          continue;
        ++files;
        SCOPED_TRACE(name);
        const size_t frame = std::stoul(m[1]);
        const auto index = static_cast<uint32_t>(std::stoul(m[2]));
        if (frame >= d.frames.size()) {
          ADD_FAILURE() << "no frame " << frame;
          continue;
        }
        Dump dump{entry.path(), &d.frames[frame], nullptr};
        if (dump.frame->base_mesh && dump.frame->base_mesh->decoded)
          for (const DecodedSubmesh& s : dump.frame->base_mesh->decoded->submeshes)
            if (s.submesh_index == index && s.mesh) dump.submesh = &s;
        if (!dump.submesh) {
          ADD_FAILURE() << "no decoded submesh " << index;
          continue;
        }
        check(dump);
      }
    }
    return files;
  }

  fs::path dir_;
};

// The submesh's base patch (frame_reconstruction's lookup), none without a decoded atlas frame.
const MeshPatch* patch_of(const AssembledFrame& f, uint32_t submesh_id) {
  return f.atlas ? base_patch(*f.atlas, submesh_id).patch : nullptr;
}

void expect_mesh(const Mesh& ours, const test::StageMesh& theirs) {
  EXPECT_EQ(ours.positions.size(), theirs.positions.size());
  size_t differing = 0;
  for (size_t v = 0; v < std::min(ours.positions.size(), theirs.positions.size()); ++v)
    if (ours.positions[v] != theirs.positions[v] && ++differing <= 3)
      ADD_FAILURE() << "vertex " << v << ": " << ours.positions[v][0] << " " << ours.positions[v][1]
                    << " " << ours.positions[v][2] << " | " << theirs.positions[v][0] << " "
                    << theirs.positions[v][1] << " " << theirs.positions[v][2];
  EXPECT_EQ(differing, 0u) << "positions that differ";
  EXPECT_EQ(ours.triangles, theirs.triangles);
  differing = 0;
  for (size_t v = 0; v < std::min(ours.texcoords.size(), theirs.texcoords.size()); ++v)
    differing += ours.texcoords[v] != theirs.texcoords[v];
  EXPECT_EQ(ours.texcoords.size(), theirs.texcoords.size());
  EXPECT_EQ(differing, 0u) << "texture coordinates that differ";
  EXPECT_EQ(ours.texcoord_triangles, theirs.texcoord_triangles);
}

TEST_F(StageDumps, BaseMeshesAreWhatTheSubdivisionReceives) {
  V3C_REQUIRE_STREAMS();
  const size_t files = for_each_dump("1_base", [](const Dump& d) {
    test::StageMesh theirs;
    std::string error;
    ASSERT_TRUE(test::read_stage_mesh(d.path, theirs, error)) << error;
    expect_mesh(*d.submesh->mesh, theirs);
  });
  EXPECT_EQ(files, 19u);  // every frame of each stream, both submeshes of s14
}

TEST_F(StageDumps, SubdivisionGivesTheModelsSubdividedMeshes) {
  V3C_REQUIRE_STREAMS();
  std::set<uint32_t> methods_seen;
  const size_t files = for_each_dump("2_subdiv", [&](const Dump& d) {
    const MeshPatch* patch = patch_of(*d.frame, d.submesh->submesh_id);
    ASSERT_NE(patch, nullptr);
    const auto count = static_cast<size_t>(patch->subdivision_iteration_count);
    ASSERT_LE(count, patch->subdivision_method.size());
    const std::vector<uint32_t> methods = subdivision_methods(*patch);
    methods_seen.insert(methods.begin(), methods.end());
    SubdividedMesh ours;
    const Status st = subdivide(*d.submesh->mesh, methods, uint64_t{1} << 32, ours);
    ASSERT_TRUE(st.ok()) << st.describe();
    test::StageMesh theirs;
    std::string error;
    ASSERT_TRUE(test::read_stage_mesh(d.path, theirs, error)) << error;
    expect_mesh(ours.mesh, theirs);
    ASSERT_EQ(ours.levels.size(), count + 1);
    EXPECT_EQ(ours.levels.back().points, theirs.positions.size());
    EXPECT_EQ(ours.parents.size(), theirs.positions.size());
  });
  EXPECT_EQ(files, 19u);
  // MANIFEST, stages/README.md: every method but the edge-length adaptive variant is here.
  EXPECT_EQ(methods_seen, (std::set<uint32_t>{0, 1, 2, 3}));
}

// The geometry video's pictures of the stream (map 0), by output index.
std::vector<video::Picture> geometry_pictures(const fs::path& stream) {
  std::vector<video::Picture> out;
  test::assemble(stream, {}, [&](const SampleStreamV3cUnit& u) {
    test::add_geometry_pictures(u, out);
    return 1;
  });
  return out;
}

// Our reconstruction of a dump's submesh up to the stage a test needs.
struct Reconstructed {
  SubdividedMesh subdivided;
  std::vector<Displacement> displacements;  // after inverse quantisation
  const MeshPatch* patch = nullptr;
  const AtlasSequenceParameterSet* asps = nullptr;
};

class DisplacementStages : public StageDumps {
 protected:
  // The displacements from the geometry video or, without one, the arithmetic-coded ones;
  // `arithmetic` counts the latter.
  bool reconstruct(const Dump& d, Reconstructed& out) {
    const AssembledFrame& f = *d.frame;
    EXPECT_TRUE(f.vps && f.atlas && f.atlas->asps);
    if (!f.vps || !f.atlas || !f.atlas->asps) return false;
    const VpsAtlas* atlas = f.vps->find_atlas(f.atlas_id);
    if (!atlas) return false;
    const BasePatch base = base_patch(*f.atlas, d.submesh->submesh_id);
    out.patch = base.patch;
    EXPECT_NE(out.patch, nullptr);
    if (!out.patch) return false;
    out.asps = f.atlas->asps.get();
    EXPECT_TRUE(subdivide(*d.submesh->mesh, subdivision_methods(*out.patch), uint64_t{1} << 32,
                          out.subdivided)
                    .ok());
    std::vector<size_t> counts, ends;
    for (const SubdivisionLevel& l : out.subdivided.levels) {
      counts.push_back(l.points - (ends.empty() ? 0 : ends.back()));
      ends.push_back(l.points);
    }
    const DisplacementPacking packing = displacement_packing(f, base);
    if (!atlas->vps_geometry_video_present_flag) {
      const DecodedDisplacement* decoded =
          f.displacement && f.displacement->displacements
              ? f.displacement->displacements->find(out.patch->displacement_id)
              : nullptr;
      EXPECT_NE(decoded, nullptr);
      if (!decoded) return false;
      EXPECT_TRUE(decoded->status.ok()) << decoded->status.describe();
      ++arithmetic;
      out.displacements = decoded->values();
      return inverse_quantize(out.displacements, ends, *out.patch, packing.components).ok();
    }
    const fs::path stream = d.path.parent_path().parent_path();
    auto& pics = pictures_[stream];
    if (pics.empty()) {
      for (const fs::path& s : test::streams_with_stage_dumps())
        if (s.stem() == stream.filename()) pics = geometry_pictures(s);
    }
    EXPECT_LT(f.output_index, pics.size());
    if (f.output_index >= pics.size()) return false;
    if (packing.reverse) counts = packed_vertex_counts(*out.patch, packing.block_size);
    Status st = unpack_displacements(pics[f.output_index], packing, counts, out.displacements);
    EXPECT_TRUE(st.ok()) << st.describe();
    if (!st.ok()) return false;
    st = inverse_quantize(out.displacements, ends, *out.patch, packing.components);
    EXPECT_TRUE(st.ok()) << st.describe();
    return st.ok();
  }

  // Our rows against the dump's, as doubles.
  static void expect_rows(const std::vector<Displacement>& ours, const fs::path& dump) {
    std::vector<std::vector<double>> theirs;
    std::string error;
    ASSERT_TRUE(test::read_stage_rows(dump, 3, theirs, error)) << error;
    ASSERT_GE(ours.size(), theirs.size());
    size_t differing = 0;
    for (size_t v = 0; v < theirs.size(); ++v)
      if ((ours[v][0] != theirs[v][0] || ours[v][1] != theirs[v][1] ||
           ours[v][2] != theirs[v][2]) &&
          ++differing <= 3)
        ADD_FAILURE() << "vertex " << v << ": " << ours[v][0] << " " << ours[v][1] << " "
                      << ours[v][2] << " | " << theirs[v][0] << " " << theirs[v][1] << " "
                      << theirs[v][2];
    EXPECT_EQ(differing, 0u) << "vertices whose displacement differs";
  }

  std::map<fs::path, std::vector<video::Picture>> pictures_;
  size_t arithmetic = 0;
};

TEST_F(DisplacementStages, DisplacementsAreTheModelsAfterInverseQuantisation) {
  V3C_REQUIRE_STREAMS();
  size_t checked = 0;
  const size_t files = for_each_dump("3_disp_dequant", [&](const Dump& d) {
    Reconstructed r;
    if (!reconstruct(d, r)) return;
    ++checked;
    EXPECT_EQ(r.displacements.size(), r.subdivided.mesh.positions.size());
    expect_rows(r.displacements, d.path);
  });
  EXPECT_EQ(files, 19u);
  EXPECT_EQ(checked, 19u);
  EXPECT_EQ(arithmetic, 4u);  // s2's 4 frames
}

TEST_F(DisplacementStages, InverseLiftingGivesTheModelsDisplacements) {
  V3C_REQUIRE_STREAMS();
  size_t checked = 0;
  bool directional = false;
  const size_t files = for_each_dump("4_disp_lifted", [&](const Dump& d) {
    Reconstructed r;
    if (!reconstruct(d, r)) return;
    ++checked;
    ASSERT_EQ(r.patch->transform_method, 1u);  // MANIFEST: linear lifting in every stream
    const LiftingFlags flags{r.asps->vdmc.asve_lifting_offset_present_flag,
                             r.asps->vdmc.asve_directional_lifting_present_flag};
    directional = directional || flags.directional;
    const Status st = inverse_lifting(r.displacements, r.subdivided, r.patch->lifting, flags);
    ASSERT_TRUE(st.ok()) << st.describe();
    expect_rows(r.displacements, d.path);
  });
  EXPECT_EQ(files, 19u);
  EXPECT_EQ(checked, 19u);
  EXPECT_TRUE(directional);  // s16
}

// Stages 5 and 6 from our stage 4: the frames as 9 doubles a vertex, the displaced positions.
TEST_F(DisplacementStages, VertexFramesAndDisplacedPositionsAreTheModels) {
  V3C_REQUIRE_STREAMS();
  size_t frames_checked = 0, positions_checked = 0;
  bool interpolated = false;
  for (const std::string stage : {"5_normals", "6_displaced"}) {
    for_each_dump(stage, [&](const Dump& d) {
      Reconstructed r;
      if (!reconstruct(d, r)) return;
      const LiftingFlags flags{r.asps->vdmc.asve_lifting_offset_present_flag,
                               r.asps->vdmc.asve_directional_lifting_present_flag};
      ASSERT_TRUE(inverse_lifting(r.displacements, r.subdivided, r.patch->lifting, flags).ok());
      const bool interpolate = r.asps->vdmc.asve_interpolate_subdivided_normals_flag;
      interpolated = interpolated || interpolate;
      const std::vector<VertexFrame> frames =
          vertex_frames(r.subdivided, *d.submesh->mesh, interpolate);
      std::vector<std::vector<double>> theirs;
      std::string error;
      if (stage == "5_normals") {
        ++frames_checked;
        ASSERT_TRUE(test::read_stage_rows(d.path, 9, theirs, error)) << error;
        ASSERT_EQ(frames.size(), theirs.size());
        size_t differing = 0;
        for (size_t v = 0; v < frames.size(); ++v) {
          const std::vector<double> ours = {
              frames[v].normal[0],    frames[v].normal[1],    frames[v].normal[2],
              frames[v].tangent[0],   frames[v].tangent[1],   frames[v].tangent[2],
              frames[v].bitangent[0], frames[v].bitangent[1], frames[v].bitangent[2]};
          bool same = true;
          for (size_t k = 0; k < 9; ++k)  // the sign of a zero too
            same = same && ours[k] == theirs[v][k] &&
                   std::signbit(ours[k]) == std::signbit(theirs[v][k]);
          if (!same && ++differing <= 3) ADD_FAILURE() << "vertex " << v;
        }
        EXPECT_EQ(differing, 0u) << "vertex frames that differ";
        return;
      }
      ++positions_checked;
      Mesh displaced = r.subdivided.mesh;
      apply_displacements(displaced, r.displacements, frames,
                          r.patch->displacement_coordinate_system,
                          r.asps->asps_geometry_3d_bit_depth_minus1 + 1u);
      ASSERT_TRUE(test::read_stage_rows(d.path, 3, theirs, error)) << error;
      ASSERT_EQ(displaced.positions.size(), theirs.size());
      size_t differing = 0;
      for (size_t v = 0; v < theirs.size(); ++v)
        if ((displaced.positions[v][0] != theirs[v][0] ||
             displaced.positions[v][1] != theirs[v][1] ||
             displaced.positions[v][2] != theirs[v][2]) &&
            ++differing <= 3)
          ADD_FAILURE() << "vertex " << v;
      EXPECT_EQ(differing, 0u) << "displaced positions that differ";
    });
  }
  EXPECT_EQ(frames_checked, 19u);
  EXPECT_EQ(positions_checked, 19u);
  EXPECT_TRUE(interpolated);  // s15
}

// Stage 7 (s14): each submesh as it is appended, after the zippering SEI message and the
// texture-coordinate adaptation and scaling.
TEST_F(DisplacementStages, ZipperedSubmeshesAreTheModels) {
  V3C_REQUIRE_STREAMS();
  const size_t files = for_each_dump("7_final", [&](const Dump& d) {
    const AssembledFrame& f = *d.frame;
    ASSERT_TRUE(f.atlas && f.atlas->zippering);  // MANIFEST: s14 carries the SEI message
    Reconstructed unused;
    ASSERT_TRUE(reconstruct(d, unused));  // the geometry pictures of the stream
    const fs::path stream = d.path.parent_path().parent_path();
    const auto& pics = pictures_[stream];
    ReconstructedFrame r;
    const Status st = reconstruct_frame(f, &pics[f.output_index], {}, r);
    ASSERT_TRUE(st.ok()) << st.describe();
    std::vector<Mesh> zippered = r.submeshes;
    ASSERT_TRUE(zipper(*f.atlas->zippering, f.atlas->zippering_persisted, zippered).ok());
    test::StageMesh theirs;
    std::string error;
    ASSERT_TRUE(test::read_stage_mesh(d.path, theirs, error)) << error;
    expect_mesh(zippered[d.submesh->submesh_index], theirs);
  });
  EXPECT_EQ(files, 4u);  // s14's 2 frames of 2 submeshes
}

}  // namespace
}  // namespace v3c::decoder
