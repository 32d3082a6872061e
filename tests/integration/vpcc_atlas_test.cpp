// The atlas data of the V-PCC streams (../shared/streams/vpcc) against MANIFEST.md: `v3c parse
// --strict` finds nothing but the one documented encoder deviation and `v3c rewrite` gives the
// file back byte for byte (through the CLI and the library); the atlas frame count
// (one tile layer a frame) is the documented frame count; the ASPS frame size is the VPS frame
// size (the documented geometry video size); and every frame has patches, each inside the atlas
// frame in units of the patch packing block size, placed as the decoding process derives it:
// TilePatch2dPosX/Y, TilePatch2dSizeX/Y with the patch size quantizers, transposed by the
// orientations that exchange width and height.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "support/streams.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/parser/stream_writer.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;

struct VpccStream {
  const char* name;
  size_t frames;   // MANIFEST: "2 frames", "4 frames"
  uint32_t width;  // MANIFEST: the geometry video size, which is the atlas frame size
  uint32_t height;
};
constexpr VpccStream kStreams[] = {{"bunny_vox9_AI_2f.vpcc", 2, 608, 1184},
                                   {"bunny_vox9_RA_4f.vpcc", 4, 608, 1440}};

void PrintTo(const VpccStream& s, std::ostream* os) { *os << s.name; }

fs::path stream_path(const VpccStream& s) { return test::streams_dir() / "vpcc" / s.name; }

int run(const std::string& args) {
  const std::string cmd = std::string(V3C_CLI_PATH) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// uvgVPCCenc 1.1.0 ends its ASPS without rbsp_trailing_bits (it byte-aligns, and the ASPS ends on
// a byte boundary): docs/deviations.md, the one error these streams are known to have. Anything
// else, of any severity, is a failure.
bool is_known_deviation(const std::string& code, const std::string& path) {
  return code == "rbsp-trailing-bits-missing" &&
         path == "units[1].nal_units[0].atlas_sequence_parameter_set_rbsp";
}

class VpccAtlas : public ::testing::TestWithParam<VpccStream> {};

TEST_P(VpccAtlas, StrictParseAndByteExactRewriteThroughTheCli) {
  V3C_REQUIRE_STREAMS();
  const fs::path in = stream_path(GetParam());
  const fs::path dir =
      fs::temp_directory_path() / ("v3c_vpcc_atlas_" + std::to_string(::getpid()) + "_" +
                                   fs::path(GetParam().name).stem().string());
  fs::create_directories(dir);
  const fs::path json = dir / "parse.json", out = dir / "rewrite.vpcc";
  // --strict exits 3 on an error diagnostic: here only the known one.
  const int code = run("parse --strict " + in.string() + " -o " + json.string());
  const auto doc = nlohmann::json::parse(std::ifstream(json), nullptr, false);
  ASSERT_FALSE(doc.is_discarded());
  size_t known = 0;
  for (const auto& d : doc.at("diagnostics")) {
    if (is_known_deviation(d.at("code").get<std::string>(), d.at("path").get<std::string>())) {
      ++known;
      continue;
    }
    ADD_FAILURE() << d.dump();
  }
  EXPECT_EQ(known, 1u);
  EXPECT_EQ(doc.at("summary").at("unit_errors"), 0);
  EXPECT_EQ(doc.at("summary").at("complete"), true);
  EXPECT_EQ(code, known ? 3 : 0);
  ASSERT_EQ(run("rewrite " + in.string() + " -o " + out.string()), 0);
  const auto original = test::read_file(in);
  const auto rewritten = test::read_file(out);
  fs::remove_all(dir);
  ASSERT_FALSE(original.empty());
  EXPECT_TRUE(rewritten == original) << "v3c rewrite differs from " << in;
}

// AtlasFrmOrderCntVal of each tile layer, as far as these streams need it: IDR tiles restart at
// their LSB; others take the MSB from the previous frame.
class FrameOrder {
 public:
  int64_t next(const AtlasTileHeader& h, unsigned nal_unit_type, unsigned lsb_bits) {
    const int64_t max_lsb = int64_t{1} << lsb_bits;
    const int64_t lsb = h.ath_atlas_frm_order_cnt_lsb;
    int64_t msb = prev_msb_;
    if (nal_unit_type >= 22 && nal_unit_type <= 25) {
      msb = 0;  // IDR_W_RADL, IDR_N_LP, GIDR_W_RADL, GIDR_N_LP
    } else if (lsb < prev_lsb_ && prev_lsb_ - lsb >= max_lsb / 2) {
      msb += max_lsb;
    } else if (lsb > prev_lsb_ && lsb - prev_lsb_ > max_lsb / 2) {
      msb -= max_lsb;
    }
    prev_msb_ = msb;
    prev_lsb_ = lsb;
    return msb + lsb;
  }

 private:
  int64_t prev_msb_ = 0;
  int64_t prev_lsb_ = 0;
};

TEST_P(VpccAtlas, FramesSizesAndPatchesAgreeWithTheManifest) {
  V3C_REQUIRE_STREAMS();
  const VpccStream& want = GetParam();
  const auto data = test::read_file(stream_path(want));
  ASSERT_FALSE(data.empty());
  DiagnosticCollector diags;
  StreamParser parser(data, ParseOptions{Depth::full}, &diags);
  ASSERT_TRUE(parser.read_header().ok());
  std::vector<SampleStreamV3cUnit> units;
  SampleStreamV3cUnit u;
  Status st;
  while (parser.next(u, st)) {
    ASSERT_TRUE(st.ok()) << st.describe();
    ASSERT_TRUE(u.payload_status.ok()) << u.payload_status.describe();
    units.push_back(u);
  }
  size_t known = 0;
  for (const auto& d : diags.kept()) {
    if (is_known_deviation(d.code, d.path)) {
      ++known;
      continue;
    }
    ADD_FAILURE() << to_string(d.severity) << " " << d.code << " at " << d.path << ": "
                  << d.message;
  }
  EXPECT_EQ(known, 1u);

  // The library's writer gives the same bytes back.
  {
    std::FILE* out = std::tmpfile();
    ASSERT_NE(out, nullptr);
    StreamWriter writer(out);
    ASSERT_TRUE(writer.write_header(parser.header()).ok());
    for (size_t i = 0; i < units.size(); ++i) {
      const Status w = writer.write_unit(units[i]);
      ASSERT_TRUE(w.ok()) << "unit " << i << ": " << w.describe();
    }
    std::vector<uint8_t> written(static_cast<size_t>(writer.bytes_written()));
    std::rewind(out);
    ASSERT_EQ(std::fread(written.data(), 1, written.size(), out), written.size());
    std::fclose(out);
    EXPECT_TRUE(written == data) << "the rewrite differs from the input";
  }

  ASSERT_EQ(units.size(), 5u);
  ASSERT_EQ(units[0].unit.header.vuh_unit_type, V3C_VPS);
  ASSERT_EQ(units[1].unit.header.vuh_unit_type, V3C_AD);
  ASSERT_EQ(units[0].unit.vps.atlases.size(), 1u);
  const auto& vps_atlas = units[0].unit.vps.atlases[0];
  EXPECT_EQ(vps_atlas.vps_frame_width, want.width);
  EXPECT_EQ(vps_atlas.vps_frame_height, want.height);

  std::map<uint32_t, AtlasSequenceParameterSet> asps_by_id;
  std::map<uint32_t, AtlasFrameParameterSet> afps_by_id;
  // Placements of the patches of decoded frames, by (ath_id, AtlasFrmOrderCntVal).
  std::map<std::pair<uint32_t, int64_t>, std::vector<VpccPatch2d>> decoded;
  FrameOrder order;
  size_t frames = 0;
  for (const NalUnit& n : units[1].unit.nal_stream.nal_units) {
    if (!n.rbsp_parsed) continue;
    if (const auto* a = std::get_if<AtlasSequenceParameterSet>(&n.structure)) {
      asps_by_id[a->asps_atlas_sequence_parameter_set_id] = *a;
      continue;
    }
    if (const auto* f = std::get_if<AtlasFrameParameterSet>(&n.structure)) {
      afps_by_id[f->afps_atlas_frame_parameter_set_id] = *f;
      continue;
    }
    const auto* layer = std::get_if<AtlasTileLayer>(&n.structure);
    if (!layer) continue;
    SCOPED_TRACE("atlas frame " + std::to_string(frames));
    ++frames;
    const AtlasTileHeader& h = layer->header;
    ASSERT_TRUE(afps_by_id.count(h.ath_atlas_frame_parameter_set_id));
    const AtlasFrameParameterSet& afps = afps_by_id.at(h.ath_atlas_frame_parameter_set_id);
    ASSERT_TRUE(asps_by_id.count(afps.afps_atlas_sequence_parameter_set_id));
    const AtlasSequenceParameterSet& asps =
        asps_by_id.at(afps.afps_atlas_sequence_parameter_set_id);
    EXPECT_FALSE(asps.asps_vdmc_extension_present_flag);
    EXPECT_EQ(asps.asps_frame_width, vps_atlas.vps_frame_width);
    EXPECT_EQ(asps.asps_frame_height, vps_atlas.vps_frame_height);

    const unsigned nal_type = n.header.nal_unit_type;
    const int64_t afoc = order.next(h, nal_type, asps.afoc_lsb_bits());
    if (nal_type >= 22 && nal_type <= 25) decoded.clear();
    const AtlasTileContext ctx{asps, afps, h, nal_type};
    VpccTileState state;
    if (h.ath_type == P_TILE) {
      // RefAtlasFrmOrderCnt of the short-term entries of the tile's reference list.
      const RefListStruct& refs = h.active_ref_list(asps);
      int64_t ref_afoc = afoc;
      for (uint32_t i = 0; i < refs.num_ref_entries; ++i) {
        const std::vector<VpccPatch2d>* ref = nullptr;
        if (refs.st_ref_atlas_frame_flag.at(i)) {
          const int64_t delta =
              int64_t{refs.abs_delta_afoc_st.at(i)} * (refs.straf_entry_sign_flag.at(i) ? 1 : -1);
          ref_afoc -= delta;
          const auto it = decoded.find({h.ath_id, ref_afoc});
          if (it != decoded.end()) ref = &it->second;
        }
        state.references.push_back(ref);
      }
    }

    const size_t patches = layer->data.patch_count();
    EXPECT_GT(patches, 0u);
    ASSERT_EQ(layer->data.vpcc.size(), patches);
    const int64_t block = vpcc_patch_packing_block_size(ctx);
    const int64_t width_blocks = (int64_t{asps.asps_frame_width} + block - 1) / block;
    const int64_t height_blocks = (int64_t{asps.asps_frame_height} + block - 1) / block;
    for (size_t p = 0; p < patches; ++p) {
      const VpccPatch2d& r =
          vpcc_derive_patch_2d(state, layer->data.vpcc[p], static_cast<unsigned>(p), ctx);
      ASSERT_TRUE(r.known) << "patch " << p << ": its reference patch is not known";
      if (r.in_auxiliary_video) continue;  // placed in the auxiliary video, not the atlas
      EXPECT_EQ(r.pos_x % block, 0) << "patch " << p;
      EXPECT_EQ(r.pos_y % block, 0) << "patch " << p;
      const int64_t x0 = r.pos_x / block, y0 = r.pos_y / block;
      // The extent in the atlas: the patch's width and height, exchanged by the orientations
      // that transpose it.
      const int64_t w = (r.atlas_size_x() + block - 1) / block;
      const int64_t hgt = (r.atlas_size_y() + block - 1) / block;
      EXPECT_GE(x0, 0) << "patch " << p;
      EXPECT_GE(y0, 0) << "patch " << p;
      EXPECT_GT(w, 0) << "patch " << p;
      EXPECT_GT(hgt, 0) << "patch " << p;
      EXPECT_LE(x0 + w, width_blocks)
          << "patch " << p << ": blocks " << x0 << ".." << x0 + w << " of " << width_blocks;
      EXPECT_LE(y0 + hgt, height_blocks)
          << "patch " << p << ": blocks " << y0 << ".." << y0 + hgt << " of " << height_blocks;
    }
    decoded[{h.ath_id, afoc}] = state.patches;
  }
  EXPECT_EQ(frames, want.frames);
  EXPECT_FALSE(asps_by_id.empty());
}

std::string case_name(const ::testing::TestParamInfo<VpccStream>& info) {
  std::string s = fs::path(info.param.name).stem().string();
  for (char& c : s)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Streams, VpccAtlas, ::testing::ValuesIn(kStreams), case_name);

}  // namespace
}  // namespace v3c
