// Patch coherence (PatchTracker) against independent sources: on the V-DMC streams, every patch's
// reference frame, reference patch and placement as the V-DMC reference decoder logs them
// (decoder.log, with the tile offsets of its tile log); on the V-PCC streams, the decoded
// occupancy video, whose every occupied sample must lie in a patch.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "support/streams.hpp"
#include "v3c/analyzer/patch_tracker.hpp"
#include "v3c/analyzer/stats_output.hpp"
#include "v3c/decoder/video/video_decoder.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c::analyzer {
namespace {

namespace fs = std::filesystem;

// Every unit of a stream through a tracker that keeps links and rectangles; `video` gets each
// video unit.
void track(const fs::path& path, PatchTracker& tracker,
           const std::function<void(const V3cUnit&)>& video = {}) {
  InputFile input;
  ASSERT_TRUE(input.open(path.string()).ok());
  StreamParser parser(input.data(), ParseOptions{Depth::full});
  ASSERT_TRUE(parser.read_header().ok());
  SampleStreamV3cUnit unit;
  Status st;
  while (parser.next(unit, st)) {
    ASSERT_TRUE(st.ok()) << st.describe();
    ASSERT_TRUE(unit.payload_status.ok()) << unit.payload_status.describe();
    tracker.add_unit(unit);
    if (video && is_video_unit(unit.unit.header.vuh_unit_type)) video(unit.unit);
  }
  tracker.finish();
}

// A patch as decoder.log gives it.
struct LoggedPatch {
  std::string mode;  // PI_INTRA, P_INTER, P_MERGE, P_SKIP, TEXTURE
  int64_t ref_frame = -1;
  int64_t ref_patch = -1;
  std::optional<PatchRect> rect;  // relative to the tile
};
using TileKey = std::pair<uint64_t, uint32_t>;  // atlas frame index, tile id

std::map<TileKey, std::vector<LoggedPatch>> read_decoder_log(const fs::path& path) {
  std::map<TileKey, std::vector<LoggedPatch>> out;
  std::ifstream in(path);
  const std::regex tile_re(R"(Decompress atlas patch: Frame = (\d+) Tile = \d+ TileId = (\d+))");
  const std::regex intra_re(R"(^\s*PI_INTRA:: patchIndex\[(\d+)\])");
  const std::regex inter_re(
      R"(^\s*P_INTER:: patchIndex\[(\d+)\].*sigRefIndex: \d+\(refFrame:(\d+)\) referencePatchIndex: (\d+))");
  // The model prints the reference frame first for merge and skip patches.
  const std::regex pred_re(
      R"(^\s*(P_MERGE|P_SKIP):: patchIndex\[(\d+)\].*sigRefIndex: (\d+)\(refFrame:\d+\) referencePatchIndex: (\d+))");
  const std::regex area_re(
      R"(^\s*(displacement|texture)\s*: current \(\s*(\d+),\s*(\d+)\), \(\s*(\d+)x\s*(\d+)\))");
  std::vector<LoggedPatch>* tile = nullptr;
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, tile_re)) {
      tile = &out[{std::stoull(m[1]), static_cast<uint32_t>(std::stoul(m[2]))}];
    } else if (!tile) {
      continue;
    } else if (std::regex_search(line, m, intra_re)) {
      tile->push_back({"PI_INTRA", -1, -1, std::nullopt});
    } else if (std::regex_search(line, m, inter_re)) {
      tile->push_back({"P_INTER", std::stoll(m[2]), std::stoll(m[3]), std::nullopt});
    } else if (std::regex_search(line, m, pred_re)) {
      tile->push_back({m[1], std::stoll(m[3]), std::stoll(m[4]), std::nullopt});
    } else if (std::regex_search(line, m, area_re)) {
      const PatchRect r{std::stoull(m[2]), std::stoull(m[3]), std::stoull(m[4]), std::stoull(m[5])};
      if (m[1] == "texture") {
        tile->push_back({"TEXTURE", -1, -1, r});
      } else if (!tile->empty()) {
        tile->back().rect = r;
      }
    }
  }
  return out;
}

// Tile rectangles by atlas frame index and tile id, from the tile log.
std::map<TileKey, PatchRect> read_tiles(const fs::path& path) {
  std::map<TileKey, PatchRect> out;
  std::ifstream in(path);
  const std::regex frame_re(R"(^AtlasFrameIndex = (\d+))");
  const std::regex tile_re(
      R"(TileID =\s*(\d+),.*TileOffsetX = (\d+), TileOffsetY = (\d+), TileWidth = (\d+), TileHeight = (\d+))");
  uint64_t frame = 0;
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, frame_re))
      frame = std::stoull(m[1]);
    else if (std::regex_search(line, m, tile_re))
      out[{frame, static_cast<uint32_t>(std::stoul(m[1]))}] = {
          std::stoull(m[2]), std::stoull(m[3]), std::stoull(m[4]), std::stoull(m[5])};
  }
  return out;
}

std::optional<fs::path> find_file(const fs::path& dir, const std::string& suffix) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return e.path();
  }
  return std::nullopt;
}

bool same_mode(const std::string& logged, const PatchLink& link) {
  if (logged == "TEXTURE") return link.attribute && link.ref_patch < 0;
  if (link.attribute) return false;
  if (logged == "PI_INTRA") return link.mode == "I_INTRA" || link.mode == "P_INTRA";
  return logged == link.mode;
}

TEST(PatchCoherence, VdmcPatchesAsTheReferenceDecoderDerivesThem) {
  V3C_REQUIRE_STREAMS();
  size_t streams = 0, predicted = 0, placed = 0;
  for (const auto& dir : fs::directory_iterator(test::streams_dir() / "vdmc")) {
    if (!dir.is_directory()) continue;
    const auto stream = find_file(dir.path(), ".vdmc");
    const auto tile_log = find_file(dir.path(), "_conformance_dec_tile_log.txt");
    if (!stream || !tile_log || !fs::exists(dir.path() / "decoder.log")) continue;
    SCOPED_TRACE(stream->string());
    ++streams;
    PatchTracker tracker(PatchTracker::Options{true, true, {}});
    track(*stream, tracker);
    const auto logged = read_decoder_log(dir.path() / "decoder.log");
    const auto tiles = read_tiles(*tile_log);
    ASSERT_FALSE(logged.empty());

    std::map<TileKey, std::vector<const PatchLink*>> ours;
    for (const PatchLink& l : tracker.links()) ours[{l.decode_index, l.tile_id}].push_back(&l);
    ASSERT_EQ(ours.size(), logged.size());
    for (const auto& [key, patches] : logged) {
      SCOPED_TRACE("atlas frame " + std::to_string(key.first) + " tile " +
                   std::to_string(key.second));
      const auto it = ours.find(key);
      ASSERT_NE(it, ours.end());
      ASSERT_EQ(it->second.size(), patches.size());
      const PatchRect tile = tiles.at(key);
      for (size_t p = 0; p < patches.size(); ++p) {
        const LoggedPatch& want = patches[p];
        const PatchLink& got = *it->second[p];
        EXPECT_TRUE(same_mode(want.mode, got))
            << "patch " << p << ": " << want.mode << " vs " << got.mode;
        EXPECT_EQ(got.ref_order, want.ref_frame) << "patch " << p;
        EXPECT_EQ(got.ref_patch, want.ref_patch) << "patch " << p;
        if (want.ref_patch >= 0) ++predicted;
        if (want.rect && (tile.width == 0 || tile.height == 0)) {
          // No geometry video (s2, s4, s5: an atlas frame of 0x0): no placement, whatever the
          // model prints.
          EXPECT_FALSE(got.rect) << "patch " << p;
        } else if (want.rect) {
          ++placed;
          ASSERT_TRUE(got.rect) << "patch " << p;
          EXPECT_EQ(got.rect->x, tile.x + want.rect->x) << "patch " << p;
          EXPECT_EQ(got.rect->y, tile.y + want.rect->y) << "patch " << p;
          EXPECT_EQ(got.rect->width, want.rect->width) << "patch " << p;
          EXPECT_EQ(got.rect->height, want.rect->height) << "patch " << p;
        }
      }
    }
    // A frame's cover is the union of its patches' rectangles (none without coded placement:
    // displacement ids).
    ASSERT_EQ(tracker.rectangles().size(), tracker.frames().size());
    for (size_t row = 0; row < tracker.frames().size(); ++row) {
      const PatchFrame f = tracker.frames()[row];
      if (!f.covered_area) continue;
      EXPECT_EQ(*f.covered_area,
                union_area(tracker.rectangles()[row].rects, f.frame_width, f.frame_height));
      EXPECT_LE(*f.covered_area, f.frame_width * f.frame_height);
    }
  }
  EXPECT_EQ(streams, 20u);    // s1-s20
  EXPECT_GT(predicted, 10u);  // s3, s5 and s11 carry patches forward
  EXPECT_GT(placed, 50u);
}

TEST(PatchCoherence, LifespansCountTheFramesAPatchIsCarriedThrough) {
  V3C_REQUIRE_STREAMS();
  // s3: one patch coded intra in frame 0, then merged or predicted in each of the 7 frames
  // after (decoder.log: P_MERGE and P_INTER, each from the frame before or from frame 0).
  PatchTracker tracker;
  track(test::streams_dir() / "vdmc/s3_ld_inter_gvd/s3_ld_inter_gvd.vdmc", tracker);
  const Lifespans l = tracker.lifespans();
  EXPECT_EQ(l.lineages, 1u);
  EXPECT_EQ(l.longest, 8u);
  ASSERT_EQ(tracker.frames().size(), 8u);
  EXPECT_EQ(tracker.frames()[0].new_patches, 1u);
  for (size_t f = 1; f < 8; ++f) EXPECT_EQ(tracker.frames()[f].carried_patches, 1u);

  // s1: all intra, 4 frames of one new patch each: 4 lineages of one frame.
  PatchTracker intra;
  track(test::streams_dir() / "vdmc/s1_ai_gvd/s1_ai_gvd.vdmc", intra);
  EXPECT_EQ(intra.lifespans().lineages, 4u);
  EXPECT_EQ(intra.lifespans().longest, 1u);
}

TEST(PatchCoherence, VpccOccupancyLiesInsideThePatches) {
  V3C_REQUIRE_STREAMS();
  for (const char* name : {"bunny_vox9_AI_2f.vpcc", "bunny_vox9_RA_4f.vpcc"}) {
    SCOPED_TRACE(name);
    PatchTracker tracker(PatchTracker::Options{true, false, {}});
    // The occupancy pictures, each as the set of its occupied samples' rows.
    struct Occupancy {
      uint32_t width = 0, height = 0;
      std::vector<uint8_t> occupied;
    };
    std::vector<Occupancy> pictures;
    track(test::streams_dir() / "vpcc" / name, tracker, [&](const V3cUnit& unit) {
      if (unit.header.vuh_unit_type != V3C_OVD) return;
      const Status st = video::decode_unit(unit, [&](const video::Picture& p) {
        Occupancy o;
        o.width = p.width();
        o.height = p.height();
        o.occupied.resize(size_t{o.width} * o.height);
        for (uint32_t y = 0; y < o.height; ++y)
          for (uint32_t x = 0; x < o.width; ++x)
            o.occupied[size_t{y} * o.width + x] = p.planes[0].sample(x, y) != 0;
        pictures.push_back(std::move(o));
        return true;
      });
      ASSERT_TRUE(st.ok()) << st.describe();
    });
    // Atlas frames in output order (the occupancy pictures' order), with their rectangles.
    std::vector<std::pair<PatchFrame, const PatchFrameRects*>> frames;
    for (size_t row = 0; row < tracker.frames().size(); ++row)
      frames.emplace_back(tracker.frames()[row], &tracker.rectangles().at(row));
    std::stable_sort(frames.begin(), frames.end(), [](const auto& a, const auto& b) {
      return std::tie(a.first.cvs, a.first.order) < std::tie(b.first.cvs, b.first.order);
    });
    ASSERT_EQ(frames.size(), pictures.size());
    for (size_t i = 0; i < frames.size(); ++i) {
      SCOPED_TRACE("frame " + std::to_string(i));
      const PatchFrame& f = frames[i].first;
      const std::vector<PatchRect>& rects = frames[i].second->rects;
      const Occupancy& o = pictures[i];
      ASSERT_GT(o.width, 0u);
      const uint64_t precision = f.frame_width / o.width;  // occupancy samples per atlas sample
      ASSERT_EQ(precision * o.width, f.frame_width);
      ASSERT_EQ(precision * o.height, f.frame_height);
      uint64_t occupied = 0, outside = 0;
      for (uint32_t y = 0; y < o.height; ++y)
        for (uint32_t x = 0; x < o.width; ++x) {
          if (!o.occupied[size_t{y} * o.width + x]) continue;
          ++occupied;
          const uint64_t ax = x * precision, ay = y * precision;
          const bool inside = std::any_of(rects.begin(), rects.end(), [&](const PatchRect& r) {
            return ax >= r.x && ax < r.x + r.width && ay >= r.y && ay < r.y + r.height;
          });
          outside += inside ? 0 : 1;
        }
      EXPECT_GT(occupied, 1000u);
      EXPECT_EQ(outside, 0u) << "occupied samples outside every patch";
      ASSERT_TRUE(f.covered_area);
      // The patches' cover holds every occupied sample, and is no more than the frame.
      EXPECT_GE(*f.covered_area, occupied * precision * precision);
      EXPECT_LE(*f.covered_area, f.frame_width * f.frame_height);
      EXPECT_EQ(*f.covered_area, union_area(rects, f.frame_width, f.frame_height));
    }
  }
}

TEST(PatchCoherence, StatsFramesGroupsAndLevelsOfDetailAddUp) {
  V3C_REQUIRE_STREAMS();
  using Json = nlohmann::ordered_json;
  for (const fs::path& path : test::all_v3c_streams()) {
    SCOPED_TRACE(path.string());
    BitAllocation a;
    InputFile input;
    ASSERT_TRUE(input.open(path.string()).ok());
    ASSERT_TRUE(analyze_stream(input, a).fatal.ok());
    const Json j = stats_json(a, path.filename().string());
    uint64_t frame_bits = 0, atlas_bits = 0;
    for (const Json& f : j["frames"]) {
      frame_bits += f["bits"].get<uint64_t>();
      atlas_bits += f["components"]["atlas"].get<uint64_t>();
      // Every patch the syntax counts is new or carried.
      EXPECT_EQ(f["patches"].get<uint64_t>(),
                f["new_patches"].get<uint64_t>() + f["carried_patches"].get<uint64_t>());
      if (!f["occupancy"].is_null()) {
        EXPECT_GT(f["occupancy"].get<double>(), 0.0);
        EXPECT_LE(f["occupancy"].get<double>(), 1.0);
      }
    }
    // Groups of frames partition the frames, starting at frame 0.
    uint64_t group_frames = 0, group_bits = 0;
    for (const Json& g : j["groups"]) {
      EXPECT_EQ(g["first_frame"].get<uint64_t>(), group_frames);
      group_frames += g["frames"].get<uint64_t>();
      group_bits += g["bits"].get<uint64_t>();
    }
    EXPECT_EQ(group_frames, j["frames"].size());
    EXPECT_EQ(group_bits, frame_bits);
    uint64_t lod_bits = 0;
    for (const Json& l : j["lods"]) lod_bits += l["bits"].get<uint64_t>();
    EXPECT_LE(lod_bits, atlas_bits);
    // The lifespan histogram covers every lineage.
    uint64_t lineages = 0;
    for (const Json& h : j["patch_coherence"]["lifespans"])
      lineages += h["lineages"].get<uint64_t>();
    EXPECT_EQ(lineages, j["patch_coherence"]["lineages"].get<uint64_t>());
  }
  // s9 (MANIFEST: one atlas patch per level of detail): 3 frames of 4 levels.
  BitAllocation a;
  InputFile input;
  ASSERT_TRUE(
      input.open((test::streams_dir() / "vdmc/s9_ai_lod_patches/s9_ai_lod_patches.vdmc").string())
          .ok());
  ASSERT_TRUE(analyze_stream(input, a).fatal.ok());
  const auto lods = a.lods();
  ASSERT_EQ(lods.size(), 4u);
  for (size_t i = 0; i < lods.size(); ++i) {
    EXPECT_EQ(lods[i].lod, static_cast<int64_t>(i));
    EXPECT_EQ(lods[i].patches, 3u);
  }
}

// A parsed atlas NAL unit; `payload` stands for its bytes, by which the tracker tells a
// parameter set re-sent unchanged.
NalUnit parsed_nal(unsigned nal_unit_type, NalUnitRbsp structure, std::vector<uint8_t> payload) {
  NalUnit n;
  n.header.nal_unit_type = static_cast<uint8_t>(nal_unit_type);
  n.rbsp_parsed = true;
  n.payload = Bytes(std::move(payload));
  n.structure = std::move(structure);
  return n;
}

// An AFPS re-sent byte for byte is kept as it was only while its ASPS slot holds the set it was
// read under: the tile it lays out over the frame of a new ASPS is that frame's. The tracker
// keeps its tile layouts; a link's rectangle is clipped to its tile.
TEST(PatchCoherence, AnAfpsReSentUnderANewAspsLaysItsTilesOverTheNewFrame) {
  auto asps = [](uint32_t size) {
    AtlasSequenceParameterSet a;
    a.asps_frame_width = a.asps_frame_height = size;
    return a;
  };
  AtlasFrameParameterSet afps;
  afps.tiles.tile_id = {0};
  // A 32x32 patch at the origin of the frame's only tile.
  auto tile = [](uint32_t lsb) {
    AtlasTileLayer l;
    l.header.ath_type = I_TILE;
    l.header.ath_atlas_frm_order_cnt_lsb = lsb;
    PatchDataUnit pdu;
    pdu.pdu_2d_size_x_minus1 = pdu.pdu_2d_size_y_minus1 = 31;
    l.data.vpcc = {pdu};
    l.data.atdu_patch_mode = {VpccPatchMode::I_INTRA, VpccPatchMode::I_END};
    return l;
  };
  const std::vector<uint8_t> big_bytes{1, 64}, small_bytes{1, 16}, afps_bytes{2};
  // The ASPS of each unit: 64x64, 16x16, the 16x16 one re-sent, 64x64 again.
  const std::vector<std::pair<uint32_t, std::vector<uint8_t>>> units{
      {64, big_bytes}, {16, small_bytes}, {16, small_bytes}, {64, big_bytes}};
  PatchTracker tracker(PatchTracker::Options{false, true, {}});
  for (size_t i = 0; i < units.size(); ++i) {
    SampleStreamV3cUnit ssu;
    ssu.unit.header.vuh_unit_type = V3C_AD;
    auto& nal_units = ssu.unit.nal_stream.nal_units;
    nal_units.push_back(parsed_nal(36, asps(units[i].first), units[i].second));
    nal_units.push_back(parsed_nal(37, afps, afps_bytes));
    nal_units.push_back(parsed_nal(1, tile(static_cast<uint32_t>(i)), {3}));
    tracker.add_unit(ssu);
  }
  tracker.finish();
  const std::vector<PatchLink>& links = tracker.links();
  ASSERT_EQ(links.size(), units.size());
  for (size_t i = 0; i < units.size(); ++i) {
    SCOPED_TRACE("unit " + std::to_string(i));
    EXPECT_EQ(links[i].decode_index, i);
    ASSERT_TRUE(links[i].rect);
    const uint64_t side = std::min<uint64_t>(32, units[i].first);
    EXPECT_EQ(links[i].rect->width, side);
    EXPECT_EQ(links[i].rect->height, side);
    EXPECT_EQ(tracker.frames()[i].frame_width, units[i].first);
    EXPECT_EQ(tracker.frames()[i].covered_area, side * side);
  }
}

TEST(PatchCoherence, UnionAreaOfOverlappingAndClippedRectangles) {
  // Two 10x10 squares overlapping in a 5x5 corner, and one reaching past a 20x20 frame.
  EXPECT_EQ(union_area({{0, 0, 10, 10}, {5, 5, 10, 10}}, 100, 100), 175u);
  EXPECT_EQ(union_area({{15, 15, 10, 10}}, 20, 20), 25u);
  EXPECT_EQ(union_area({{0, 0, 10, 10}, {0, 0, 10, 10}, {2, 2, 3, 3}}, 100, 100), 100u);
  EXPECT_EQ(union_area({{0, 0, 4, 4}, {4, 0, 4, 4}}, 100, 100), 32u);  // touching
  EXPECT_EQ(union_area({}, 10, 10), 0u);
  EXPECT_EQ(union_area({{30, 30, 5, 5}}, 20, 20), 0u);  // outside
  EXPECT_EQ(union_area(std::vector<PatchRect>(5, PatchRect{0, 0, 1, 1}), 10, 10, 4), UINT64_MAX);
}

}  // namespace
}  // namespace v3c::analyzer
