// The HEVC parameter sets of every video unit of the real streams (../shared/streams: V-DMC,
// V-PCC, and the Annex-B girlshy.h265): every SPS and PPS parses without a diagnostic, ends
// exactly with its rbsp_trailing_bits, and writes back byte for byte; the profile and the tools
// they enable agree with how the streams were made (MANIFEST.md, each V-DMC stream's
// encoder.cfg and the HM/SCM configuration it names).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "support/streams.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/video/hevc_parameter_sets.hpp"
#include "v3c/syntax/video/hevc_tools.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;

// The NAL units of one HEVC sub-bitstream, each from its header on, and where each starts.
struct HevcSubBitstream {
  std::string label;  // "s4_ai_lossless.vdmc unit 3 (V3C_AVD)"
  fs::path stream;
  uint8_t unit_type = 0;  // V3C unit type; 0 for a plain HEVC file
  std::vector<std::vector<uint8_t>> nal_units;
  std::vector<uint64_t> offsets;  // file byte of each NAL unit's header

  std::vector<std::span<const uint8_t>> spans() const {
    return {nal_units.begin(), nal_units.end()};
  }
};

std::vector<uint8_t> header_bytes(const VideoNalUnitHeader& h) {
  BitWriter out;
  Writer w(&out);
  EXPECT_TRUE(video_nal_unit_header(w, h, VideoCodec::hevc).ok());
  return out.take();
}

std::vector<HevcSubBitstream> video_units(const fs::path& path, const std::vector<uint8_t>& file) {
  std::vector<HevcSubBitstream> out;
  StreamParser parser(file, ParseOptions{Depth::full});
  EXPECT_TRUE(parser.read_header().ok()) << path;
  SampleStreamV3cUnit u;
  Status st;
  while (parser.next(u, st)) {
    EXPECT_TRUE(u.payload_status.ok()) << path << ": " << u.payload_status.describe();
    if (!is_video_unit(u.unit.header.vuh_unit_type)) continue;
    EXPECT_EQ(u.unit.video.codec, VideoCodec::hevc) << path;
    HevcSubBitstream s;
    s.stream = path;
    s.unit_type = u.unit.header.vuh_unit_type;
    s.label = path.filename().string() + " unit " + std::to_string(parser.unit_index()) + " (" +
              names::v3c_unit_type(s.unit_type) + ")";
    for (const auto& n : u.unit.video.nal_units) {
      std::vector<uint8_t> bytes = header_bytes(n.header);
      const auto payload = n.payload.view();
      bytes.insert(bytes.end(), payload.begin(), payload.end());
      // The payload is a view into the file: the header is the 2 bytes before it.
      const auto at = static_cast<uint64_t>(payload.data() - file.data());
      EXPECT_TRUE(std::equal(bytes.begin(), bytes.begin() + 2,
                             file.begin() + static_cast<std::ptrdiff_t>(at - 2)));
      s.offsets.push_back(at - 2);
      s.nal_units.push_back(std::move(bytes));
    }
    out.push_back(std::move(s));
  }
  EXPECT_TRUE(st.ok()) << path << ": " << st.describe();
  return out;
}

// H.265 Annex B: NAL units after 0x000001 start codes; the zero bytes before the next start
// code (trailing_zero_8bits, the leading zero of a 4-byte start code) are not part of a NAL unit,
// whose last byte is never 0x00.
HevcSubBitstream annex_b(const fs::path& path, const std::vector<uint8_t>& file) {
  HevcSubBitstream s;
  s.stream = path;
  s.label = path.filename().string();
  std::vector<size_t> starts;
  for (size_t i = 0; i + 2 < file.size(); ++i)
    if (file[i] == 0 && file[i + 1] == 0 && file[i + 2] == 1) starts.push_back(i + 3);
  for (size_t k = 0; k < starts.size(); ++k) {
    size_t end = k + 1 < starts.size() ? starts[k + 1] - 3 : file.size();
    while (end > starts[k] && file[end - 1] == 0) --end;
    s.nal_units.emplace_back(file.begin() + static_cast<std::ptrdiff_t>(starts[k]),
                             file.begin() + static_cast<std::ptrdiff_t>(end));
    s.offsets.push_back(starts[k]);
  }
  return s;
}

std::vector<HevcSubBitstream> all_hevc_sub_bitstreams() {
  std::vector<HevcSubBitstream> out;
  for (const auto& p : test::all_v3c_streams()) {
    auto units = video_units(p, test::read_file(p));
    for (auto& u : units) out.push_back(std::move(u));
  }
  const fs::path girlshy = test::streams_dir() / "hevc" / "girlshy.h265";
  out.push_back(annex_b(girlshy, test::read_file(girlshy)));
  return out;
}

// A setting of the V-DMC encoder that made the stream in `dir`: from its command line
// (encoder_cmd.txt, "--key=value") if given there, else the last value of `key` in encoder.cfg
// (the file repeats keys; the last one holds).
std::string encoder_setting(const fs::path& dir, const std::string& key) {
  std::string value;
  std::ifstream cmd(dir / "encoder_cmd.txt");
  for (std::string word; cmd >> word;)
    if (word.rfind("--" + key + "=", 0) == 0) value = word.substr(key.size() + 3);
  if (!value.empty()) return value;
  std::ifstream cfg(dir / "encoder.cfg");
  for (std::string line; std::getline(cfg, line);)
    if (line.rfind(key + ":", 0) == 0) {
      value = line.substr(key.size() + 1);
      value.erase(0, value.find_first_not_of(' '));
    }
  return value;
}

// The Profile line of the V-DMC test model v14.0's HM configurations (cfg/hm/*.cfg): main10
// for the texture and displacement ones, main-SCC for the lossless texture ones.
unsigned profile_of_hm_cfg(const std::string& name) {
  if (name.find("-ll.cfg") != std::string::npos) return 9;  // main-SCC
  return 2;                                                 // main10
}

constexpr const char* kSccTools[] = {"scc_extension",
                                     "intra_block_copy",
                                     "palette_mode",
                                     "adaptive_colour_transform",
                                     "motion_vector_resolution_control",
                                     "intra_boundary_filtering_disabled"};

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(HevcTools, EveryParameterSetParsesExactlyAndRewritesByteForByte) {
  V3C_REQUIRE_STREAMS();
  const auto subs = all_hevc_sub_bitstreams();
  // MANIFEST: s1-s13 have 21 video units (GVD and AVD, but no GVD in s2, s4, s5, one PVD in s8,
  // no AVD in s13), s14-s20 GVD and AVD each (their v3c traces), the two V-PCC streams 3 each;
  // and girlshy.h265.
  EXPECT_EQ(subs.size(), 21u + 14u + 6u + 1u);
  for (const auto& s : subs) {
    HevcParameterSets sets;
    size_t n_sps = 0, n_pps = 0;
    for (size_t k = 0; k < s.nal_units.size(); ++k) {
      const std::string where = s.label + " NAL unit " + std::to_string(k);
      DiagnosticCollector diags;
      HevcNalUnitInfo info;
      const Status st = read_hevc_nal_unit(s.nal_units[k], s.offsets[k], sets, info, &diags);
      ASSERT_TRUE(st.ok()) << where << ": " << st.describe();
      if (!info.sps && !info.pps) continue;
      for (const auto& d : diags.kept())
        ADD_FAILURE() << where << ": " << d.code << " at " << d.path << ": " << d.message;
      std::vector<uint8_t> again;
      if (info.sps) {
        ++n_sps;
        EXPECT_EQ(info.sps->trailing_bits, TrailingBits::normal) << where;
        ASSERT_TRUE(write_hevc_sps_nal_unit(info.header, *info.sps, again).ok()) << where;
      } else {
        ++n_pps;
        EXPECT_EQ(info.pps->trailing_bits, TrailingBits::normal) << where;
        ASSERT_TRUE(write_hevc_pps_nal_unit(info.header, *info.pps,
                                            sets.find_sps(info.pps->pps_seq_parameter_set_id),
                                            again)
                        .ok())
            << where;
      }
      EXPECT_TRUE(again == s.nal_units[k]) << where << ": the rewrite differs";
    }
    EXPECT_GE(n_sps, 1u) << s.label;
    EXPECT_GE(n_pps, 1u) << s.label;
  }
}

TEST(HevcTools, ProfilesAndToolsAgreeWithHowTheStreamsWereMade) {
  V3C_REQUIRE_STREAMS();
  size_t scc_units = 0;
  for (const auto& s : all_hevc_sub_bitstreams()) {
    Status st;
    const auto tools = hevc_tools_enabled(s.spans(), st);
    ASSERT_TRUE(st.ok()) << s.label << ": " << st.describe();
    const HevcProfile p = hevc_profile(s.spans(), st);
    ASSERT_TRUE(st.ok()) << s.label << ": " << st.describe();
    ASSERT_TRUE(p.found) << s.label;
    std::string list;
    for (const auto& t : tools) list += " " + t;
    SCOPED_TRACE(s.label + ": profile " + std::to_string(p.general_profile_idc) +
                 ", tools:" + list);
    const bool vdmc = s.stream.extension() == ".vdmc";
    if (!vdmc) {
      // MANIFEST: the V-PCC videos and girlshy.h265 are HEVC Main, 8-bit 4:2:0.
      EXPECT_EQ(p.general_profile_idc, 1);
      EXPECT_STREQ(p.profile_name, "Main");
      EXPECT_EQ(p.chroma_format_idc, 1u);
      EXPECT_EQ(p.bit_depth_luma, 8u);
      EXPECT_TRUE(tools.empty());
      continue;
    }
    const fs::path dir = s.stream.parent_path();
    const bool gvd = s.unit_type == V3C_GVD;
    const std::string hm_cfg =
        encoder_setting(dir, gvd ? "geometryVideoEncoderConfig" : "textureVideoEncoderConfig");
    ASSERT_FALSE(hm_cfg.empty()) << dir;
    // The test model's encoder (source/lib/vmeshEncoder/encoder.cpp) codes a displacement video
    // that is not 4:2:0 (displacementVideoChromaFormat other than 1) with the main-RExt profile,
    // whatever its HM configuration says.
    const std::string disp_chroma = encoder_setting(dir, "displacementVideoChromaFormat");
    if (gvd && !disp_chroma.empty() && disp_chroma != "1") {
      EXPECT_EQ(p.general_profile_idc, 4) << "main-RExt";
      EXPECT_EQ(std::to_string(p.chroma_format_idc), disp_chroma);
    } else {
      EXPECT_EQ(p.general_profile_idc, profile_of_hm_cfg(hm_cfg)) << hm_cfg;
    }
    if (p.general_profile_idc != 9) {
      for (const char* t : kSccTools) EXPECT_FALSE(has(tools, t)) << t;
      continue;
    }
    ++scc_units;
    // cfg/hm/texture-ai-ll.cfg of the test model: ColourTransform 1, IntraBoundaryFilterDisabled
    // 1, IntraBlockCopyEnabled 0, PaletteMode 0; of the range extensions ResidualRotation 1,
    // SingleSignificanceMapContext 1, ImplicitResidualDPCM 1, ExplicitResidualDPCM 1,
    // HighPrecisionPredictionWeighting 1, GolombRiceParameterAdaptation 1,
    // CrossComponentPrediction 1, ExtendedPrecision 0, IntraReferenceSmoothing 1 (so not
    // disabled), TransformSkipLog2MaxSize 2 (4x4 only). The picture is 4:4:4 (decoder.log:
    // ChromaSub. = 1, m_ColourSpace = 3), 8-bit (InternalBitDepth 8).
    EXPECT_STREQ(p.profile_name, "Screen Content Coding Extensions");
    EXPECT_EQ(p.chroma_format_idc, 3u);
    EXPECT_EQ(p.bit_depth_luma, 8u);
    EXPECT_EQ(p.bit_depth_chroma, 8u);
    for (const char* t :
         {"range_extension", "transform_skip_rotation", "transform_skip_context", "implicit_rdpcm",
          "explicit_rdpcm", "high_precision_offsets", "persistent_rice_adaptation",
          "cross_component_prediction", "scc_extension", "adaptive_colour_transform",
          "intra_boundary_filtering_disabled"})
      EXPECT_TRUE(has(tools, t)) << t;
    for (const char* t : {"extended_precision_processing", "intra_smoothing_disabled",
                          "large_transform_skip", "intra_block_copy", "palette_mode",
                          "multilayer_extension", "3d_extension", "extension_data"})
      EXPECT_FALSE(has(tools, t)) << t;
  }
  // MANIFEST: only the texture of s4 uses the main-SCC profile.
  EXPECT_EQ(scc_units, 1u);
}

}  // namespace
}  // namespace v3c
