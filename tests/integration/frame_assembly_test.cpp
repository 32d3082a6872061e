// Frame assembly on every stream against what the reference decoder logs: on the V-DMC streams,
// frame by frame, the frame count and output order (*_rec_mframe_log.txt), the submeshes of the
// base-mesh frame (*_basemesh_log.txt: NumSubmeshes and the submesh ids), the patches of every
// tile (*_tile_log.txt) and one picture of every video the picture log lists
// (*_picture_log.txt); on the V-PCC streams (MANIFEST: 2 and 4 frames, two maps in one stream),
// one occupancy picture and one geometry and attribute picture a map for every atlas frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "support/assemble.hpp"
#include "support/picture_log.hpp"
#include "support/streams.hpp"
#include "support/tile_log.hpp"
#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/parser/stream.hpp"

namespace v3c::decoder {
namespace {

namespace fs = std::filesystem;

using test::Assembled;

// The stream's units through the assembler, each fed `times(unit)` times (0 drops it).
Assembled assemble(const fs::path& path,
                   const std::function<int(const SampleStreamV3cUnit&)>& times = {}) {
  return test::assemble(path, {}, times);
}

// Every match of `re` in the log, line by line: its groups as numbers.
std::vector<std::vector<uint64_t>> matches(const fs::path& log, const std::regex& re) {
  std::vector<std::vector<uint64_t>> out;
  std::ifstream in(log);
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (!std::regex_search(line, m, re)) continue;
    std::vector<uint64_t> v;
    for (size_t i = 1; i < m.size(); ++i) v.push_back(std::stoull(m[i]));
    out.push_back(std::move(v));
  }
  return out;
}

size_t pictures_of(const AssembledFrame& f, uint8_t type, int attribute, int map) {
  size_t n = 0;
  for (const FramePicture& p : f.pictures) {
    // The map: of the video, or of the frame's pictures where one video carries the maps.
    const int m = p.component.map_index != 0 ? p.component.map_index : p.map_index;
    n += p.component.unit_type == type && p.component.attribute_index == attribute && m == map &&
         !p.component.auxiliary;
  }
  return n;
}

TEST(FrameAssembly, VdmcFramesMatchTheReferenceDecoderLogs) {
  V3C_REQUIRE_STREAMS();
  size_t streams = 0;
  for (const fs::path& path : test::all_v3c_streams()) {
    if (path.extension() != ".vdmc") continue;
    SCOPED_TRACE(path.filename().string());
    ++streams;
    const Assembled a = assemble(path);
    EXPECT_TRUE(a.diagnostics.empty()) << a.diagnostics.front();

    // Output order: the reconstructed frames the model writes, in its order.
    const auto rec =
        matches(test::conformance_log(path, "rec_mframe_log"),
                std::regex(R"(AtlasFrameIndex = (\d+), MeshFrameOrderCntVal = (\d+))"));
    ASSERT_EQ(a.frames.size(), rec.size());
    for (size_t k = 0; k < rec.size(); ++k) {
      const AssembledFrame& f = a.frames[k];
      EXPECT_EQ(f.output_index, k);
      ASSERT_TRUE(f.atlas);
      EXPECT_EQ(f.atlas->frame_index, rec[k][0]) << "frame " << k;
      EXPECT_EQ(static_cast<uint64_t>(f.atlas->order), rec[k][1]) << "frame " << k;
    }

    // The base-mesh frame of each: its submeshes.
    std::vector<std::vector<uint64_t>> submeshes;  // by output frame: the ids
    {
      std::ifstream in(test::conformance_log(path, "basemesh_log"));
      const std::regex frame_re(R"(IdxOutOrderCntVal = (\d+), NumSubmeshes = (\d+))");
      const std::regex submesh_re(R"(SubmeshID = (\d+),)");
      std::smatch m;
      std::vector<uint64_t> announced;
      for (std::string line; std::getline(in, line);) {
        if (std::regex_search(line, m, frame_re)) {
          EXPECT_EQ(std::stoull(m[1]), submeshes.size());
          submeshes.emplace_back();
          announced.push_back(std::stoull(m[2]));
        } else if (std::regex_search(line, m, submesh_re) && !submeshes.empty()) {
          submeshes.back().push_back(std::stoull(m[1]));
        }
      }
      for (size_t k = 0; k < submeshes.size(); ++k) EXPECT_EQ(submeshes[k].size(), announced[k]);
    }
    ASSERT_EQ(submeshes.size(), a.frames.size());
    for (size_t k = 0; k < a.frames.size(); ++k) {
      ASSERT_TRUE(a.frames[k].base_mesh) << "frame " << k;
      std::vector<uint64_t> ids;
      for (const FrameLayer& l : a.frames[k].base_mesh->layers) {
        ids.push_back(l.id);
        // Each layer keeps the BMFPS it names and the BMSPS that one names.
        ASSERT_TRUE(l.base_mesh.fps && l.base_mesh.sps) << "frame " << k;
        const auto& h = std::get<BaseMeshSubmeshLayer>(l.nal().structure).header;
        EXPECT_EQ(l.base_mesh.fps->bfps_mesh_frame_parameter_set_id,
                  h.smh_submesh_frame_parameter_set_id);
        EXPECT_EQ(l.base_mesh.sps->bmsps_sequence_parameter_set_id,
                  l.base_mesh.fps->bfps_mesh_sequence_parameter_set_id);
      }
      std::sort(ids.begin(), ids.end());
      std::vector<uint64_t> expected = submeshes[k];
      std::sort(expected.begin(), expected.end());
      EXPECT_EQ(ids, expected) << "frame " << k;
      // The streams with arithmetic-coded displacements (MANIFEST: s2, s5) have a displacement
      // frame with each frame, its layers with their DFPS and DSPS.
      const bool acd = path.string().find("_acd") != std::string::npos;
      EXPECT_EQ(a.frames[k].displacement.has_value(), acd) << "frame " << k;
      if (!a.frames[k].displacement) continue;
      EXPECT_FALSE(a.frames[k].displacement->layers.empty());
      for (const FrameLayer& l : a.frames[k].displacement->layers) {
        ASSERT_TRUE(l.displacement.fps && l.displacement.sps) << "frame " << k;
        EXPECT_EQ(l.displacement.sps->dsps_sequence_parameter_set_id,
                  l.displacement.fps->dfps_displ_sequence_parameter_set_id);
      }
    }

    // The patches of every tile the model logs.
    for (const test::TileLogLine& t : test::tile_log(path)) {
      const auto f = std::find_if(a.frames.begin(), a.frames.end(), [&](const AssembledFrame& x) {
        return x.atlas->frame_index == t.order_cnt;
      });
      ASSERT_NE(f, a.frames.end()) << "frame index " << t.order_cnt;
      const auto tile = std::find_if(f->atlas->tiles.begin(), f->atlas->tiles.end(),
                                     [&](const DecodedTile& x) { return x.tile_id == t.tile_id; });
      ASSERT_NE(tile, f->atlas->tiles.end()) << "tile " << t.tile_id << " of frame " << t.order_cnt;
      EXPECT_EQ(tile->patch_count(), t.patches)
          << "tile " << t.tile_id << " of frame " << t.order_cnt;
    }

    // One picture of every logged video a frame, and no other picture.
    const auto sections = test::picture_log(path.parent_path());
    ASSERT_FALSE(sections.empty());
    for (const test::PictureLogSection& s : sections) {
      EXPECT_EQ(s.pictures.size(), a.frames.size());
      for (size_t k = 0; k < a.frames.size(); ++k)
        EXPECT_EQ(pictures_of(a.frames[k], s.unit_type, s.attribute, s.map), 1u)
            << names::v3c_unit_type(s.unit_type) << " in frame " << k;
    }
    for (const AssembledFrame& f : a.frames) {
      EXPECT_EQ(f.pictures.size(), sections.size());
      // The atlas and the video give the frame the same place in output order.
      for (const FramePicture& p : f.pictures) EXPECT_EQ(p.picture.poc, f.atlas->order);
    }
  }
  EXPECT_EQ(streams, 20u);
}

TEST(FrameAssembly, VpccFramesGetOnePictureOfEveryVideoAndMap) {
  V3C_REQUIRE_STREAMS();
  const std::map<std::string, size_t> frames{{"bunny_vox9_AI_2f.vpcc", 2},
                                             {"bunny_vox9_RA_4f.vpcc", 4}};
  for (const auto& [name, count] : frames) {
    SCOPED_TRACE(name);
    const Assembled a = assemble(test::streams_dir() / "vpcc" / name);
    EXPECT_TRUE(a.diagnostics.empty()) << a.diagnostics.front();
    ASSERT_EQ(a.frames.size(), count);
    for (size_t k = 0; k < count; ++k) {
      const AssembledFrame& f = a.frames[k];
      ASSERT_TRUE(f.atlas);
      EXPECT_EQ(f.atlas->order, static_cast<int64_t>(k));
      EXPECT_FALSE(f.base_mesh);
      EXPECT_EQ(pictures_of(f, V3C_OVD, 0, 0), 1u);
      for (int map = 0; map < 2; ++map) {
        EXPECT_EQ(pictures_of(f, V3C_GVD, 0, map), 1u) << "map " << map;
        EXPECT_EQ(pictures_of(f, V3C_AVD, 0, map), 1u) << "map " << map;
      }
      EXPECT_EQ(f.pictures.size(), 5u);
      size_t patches = 0;
      for (const DecodedTile& t : f.atlas->tiles) patches += t.vpcc_patches.size();
      EXPECT_GT(patches, 0u);
    }
  }
}

TEST(FrameAssembly, AMissingOrExtraComponentIsNamed) {
  V3C_REQUIRE_STREAMS();
  const fs::path s1 = test::streams_dir() / "vdmc" / "s1_ai_gvd" / "s1_ai_gvd.vdmc";
  const size_t frames = assemble(s1).frames.size();
  ASSERT_GT(frames, 1u);
  // Without its geometry (displacement) video: every frame is still there, without that picture.
  const Assembled missing = assemble(s1, [](const SampleStreamV3cUnit& u) {
    return u.unit.header.vuh_unit_type == V3C_GVD ? 0 : 1;
  });
  ASSERT_EQ(missing.frames.size(), frames);
  for (const AssembledFrame& f : missing.frames) EXPECT_EQ(pictures_of(f, V3C_GVD, 0, 0), 0u);
  ASSERT_EQ(missing.diagnostics.size(), 1u);
  EXPECT_EQ(missing.diagnostics[0],
            "atlas 0: " + std::to_string(frames) +
                " frame(s) from frame 0 on have no picture of V3C_GVD map 0");
  // With its base mesh twice: the second copy is left over.
  const Assembled extra = assemble(s1, [](const SampleStreamV3cUnit& u) {
    return u.unit.header.vuh_unit_type == V3C_BMD ? 2 : 1;
  });
  ASSERT_EQ(extra.frames.size(), frames);
  ASSERT_EQ(extra.diagnostics.size(), 1u);
  EXPECT_EQ(extra.diagnostics[0], "atlas 0: " + std::to_string(frames) +
                                      " base-mesh frame(s) left over after the last of its " +
                                      std::to_string(frames) + " frame(s)");
}

// A long stream one of whose components never comes does not hold all its frames: s1 forty
// times over (its units in their order, round after round), without its geometry video.
TEST(FrameAssembly, FramesWaitingForAMissingComponentAreBounded) {
  V3C_REQUIRE_STREAMS();
  const fs::path s1 = test::streams_dir() / "vdmc" / "s1_ai_gvd" / "s1_ai_gvd.vdmc";
  std::unique_ptr<Stream> stream;
  ASSERT_TRUE(Stream::open(s1.string(), ParseOptions{Depth::full}, stream).ok());
  std::vector<UnitRef> units;
  Status st;
  for (UnitRef unit; stream->next(unit, st);)
    if (unit->unit.header.vuh_unit_type != V3C_GVD) units.push_back(unit);
  const V3cParameterSet* vps = stream->vps_store().get(0);
  ASSERT_TRUE(vps);
  FrameAssembler assembler;
  std::vector<AssembledFrame> frames;
  for (int round = 0; round < 40; ++round)
    for (const UnitRef& u : units) {
      if (round > 0 && u->unit.header.vuh_unit_type == V3C_VPS) continue;
      assembler.add(u, vps);
      while (auto f = assembler.pop()) frames.push_back(std::move(*f));
    }
  const size_t before_finish = frames.size();
  assembler.finish();
  while (auto f = assembler.pop()) frames.push_back(std::move(*f));
  const size_t per_round = assemble(s1).frames.size();
  ASSERT_EQ(frames.size(), 40 * per_round);
  // At most 64 frames wait, behind a reorder buffer of 16 and the frame being decoded.
  EXPECT_GE(before_finish, frames.size() - 64 - 16 - 1) << "frames held to the end";
  for (size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].output_index, k);
    EXPECT_TRUE(frames[k].base_mesh) << "frame " << k;
    EXPECT_EQ(pictures_of(frames[k], V3C_AVD, 0, 0), 1u) << "frame " << k;
  }
  ASSERT_EQ(assembler.diagnostics().size(), 1u) << assembler.diagnostics()[1].message;
  EXPECT_EQ(assembler.diagnostics()[0].kind, v3c::decoder::FrameDiagnostic::Kind::assembly);
  EXPECT_EQ(assembler.diagnostics()[0].message,
            "atlas 0: " + std::to_string(frames.size()) +
                " frame(s) from frame 0 on have no picture of V3C_GVD "
                "map 0");
}

}  // namespace
}  // namespace v3c::decoder
