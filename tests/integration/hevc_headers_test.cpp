// v3c parse shows the HEVC VPS, SPS, PPS and slice segment headers of the video units. Their
// elements, name by name and value by value, are those that FFmpeg's trace_headers bitstream
// filter prints for the same sub-bitstream (written by v3c extract): intra, P and B slices, 4:4:4,
// screen content coding, packed video, occupancy, geometry and attribute video.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "support/cli.hpp"
#include "support/streams.hpp"
#include "v3c/syntax/v3c/v3c_unit_header.hpp"
#include "v3c/syntax/video/hevc_nal_unit_types.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;

struct Element {
  std::string name;
  int64_t value = 0;
  bool operator==(const Element&) const = default;
};
using NalUnit = std::vector<Element>;

std::ostream& operator<<(std::ostream& os, const Element& e) {
  return os << e.name << " = " << e.value;
}

// FFmpeg names a few elements otherwise than H.265 does: reserved_zero_2bits[i] without its
// subscript, pps_palette_predictor_initializers_present_flag without the s, matrix_coeffs in
// full, intra_boundary_filtering_disabled_flag with "disable".
std::string as_ffmpeg_names_it(const std::string& name) {
  if (name.rfind("reserved_zero_2bits[", 0) == 0) return "reserved_zero_2bits";
  static const std::map<std::string, std::string> renamed = {
      {"pps_palette_predictor_initializers_present_flag",
       "pps_palette_predictor_initializer_present_flag"},
      {"matrix_coeffs", "matrix_coefficients"},
      {"intra_boundary_filtering_disabled_flag", "intra_boundary_filtering_disable_flag"}};
  const auto it = renamed.find(name);
  return it == renamed.end() ? name : it->second;
}

// Consecutive elements of one name count once: FFmpeg prints a field of more than 32 bits in
// parts and alignment bits one by one.
void append(NalUnit& nal, Element e) {
  if (!nal.empty() && nal.back().name == e.name) return;
  nal.push_back(std::move(e));
}

bool shown(unsigned nal_unit_type) {
  return nal_unit_type == HEVC_NAL_VPS || nal_unit_type == HEVC_NAL_SPS ||
         nal_unit_type == HEVC_NAL_PPS || is_hevc_slice_segment(nal_unit_type);
}

// The NAL units that trace_headers prints (parameter sets and slice segment headers), in
// stream order; those of the extradata it prints first (copies of the first ones) left out.
std::vector<NalUnit> ffmpeg_trace(const fs::path& log) {
  std::ifstream in(log);
  const std::regex line(R"(\[trace_headers @ 0x[0-9a-f]+\] (.*)$)");
  const std::regex element(R"(^\d+\s+(\S+)\s+[01]+ = (-?\d+)$)");
  std::vector<NalUnit> nals;
  bool open = false, extradata = false;
  for (std::string text; std::getline(in, text);) {
    std::smatch m, e;
    if (!std::regex_search(text, m, line)) continue;
    const std::string body = m[1];
    if (body == "Extradata" || body.rfind("Packet:", 0) == 0) {
      extradata = body == "Extradata";
      open = false;
    } else if (body == "Video Parameter Set" || body == "Sequence Parameter Set" ||
               body == "Picture Parameter Set" || body == "Slice Segment Header") {
      open = !extradata;
      if (open) nals.emplace_back();
    } else if (std::regex_match(body, e, element)) {
      if (open) append(nals.back(), {e[1], std::stoll(e[2])});
    } else {
      open = false;  // another NAL unit (an SEI message)
    }
  }
  return nals;
}

// One element of a video unit's NAL unit in parse --format ndjson.
struct VideoElement {
  unsigned unit_type = 0;
  std::string nal;   // "U.N": unit U, its NAL unit N
  std::string name;  // the element's own name, its structures left out
  const nlohmann::json* json = nullptr;
};

// `on(element)` for each element of the video units' NAL units, in stream order.
template <class On>
void for_each_video_element(const fs::path& ndjson, On on) {
  std::ifstream in(ndjson);
  const std::regex in_nal(R"(^(units\[(\d+)\])\.nal_units\[(\d+)\]\.(?:.*\.)?([^.]+)$)");
  std::map<std::string, unsigned> type_of_unit;
  for (std::string text; std::getline(in, text);) {
    const auto j = nlohmann::json::parse(text);
    const std::string path = j.value("path", "");
    if (path.ends_with(".v3c_unit_header.vuh_unit_type"))
      type_of_unit[path.substr(0, path.find('.'))] = j["value"].get<unsigned>();
    std::smatch m;
    if (!std::regex_match(path, m, in_nal) || !is_video_unit(type_of_unit[m[1]])) continue;
    on(VideoElement{type_of_unit[m[1]], m[2].str() + "." + m[3].str(), m[4], &j});
  }
}

// Our elements of the same NAL units: those of every unit of `unit_type`, in stream order,
// without what trace_headers does not print (the unit's length fields, inferred values,
// emulation prevention bytes, the slice data).
std::vector<NalUnit> our_elements(const fs::path& ndjson, unsigned unit_type) {
  std::vector<NalUnit> nals;
  std::string current;
  for_each_video_element(ndjson, [&](const VideoElement& e) {
    const nlohmann::json& j = *e.json;
    if (e.unit_type != unit_type || !j.contains("value") || j.contains("inferred") ||
        e.name == "nal_unit_length" || e.name == "slice_segment_data" ||
        e.name == "nal_unit_payload" || e.name.rfind("emulation_prevention_three_byte", 0) == 0)
      return;
    if (e.nal != current) {
      current = e.nal;
      nals.emplace_back();
    }
    append(nals.back(), {as_ffmpeg_names_it(e.name), j["value"].get<int64_t>()});
  });
  std::erase_if(nals, [](const NalUnit& n) {
    return n.size() < 2 || n[1].name != "nal_unit_type" ||
           !shown(static_cast<unsigned>(n[1].value));
  });
  return nals;
}

// The video NAL units whose elements do not cover their bits exactly once (the header, the
// elements, the emulation prevention bytes and the slice data add up to nal_unit_length
// bytes), with the number of video NAL units.
std::pair<size_t, size_t> video_nal_units_not_covered(const fs::path& ndjson) {
  std::map<std::string, std::pair<uint64_t, uint64_t>> bits;  // NAL unit -> (size, elements)
  for_each_video_element(ndjson, [&](const VideoElement& e) {
    const nlohmann::json& j = *e.json;
    if (!j.contains("len") || j.contains("inferred")) return;
    auto& [size, covered] = bits[e.nal];
    if (e.name == "nal_unit_length") {
      size = 8 * j["value"].get<uint64_t>();
    } else {
      covered += j["len"].get<uint64_t>();
    }
  });
  size_t wrong = 0;
  for (const auto& [nal, b] : bits) wrong += b.first != b.second;
  return {wrong, bits.size()};
}

class HevcHeaders : public test::CliTest {};

TEST_F(HevcHeaders, AreWhatFfmpegsTraceHeadersPrints) {
  V3C_REQUIRE_STREAMS();
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "ffmpeg (Debian package ffmpeg, scripts/install-deps.sh) not found";
  const fs::path streams = test::streams_dir();
  const std::vector<std::pair<fs::path, std::vector<std::string>>> cases = {
      {streams / "vpcc" / "bunny_vox9_RA_4f.vpcc", {"ovd", "gvd", "avd"}},
      {streams / "vdmc" / "s3_ld_inter_gvd" / "s3_ld_inter_gvd.vdmc", {"gvd", "avd"}},
      {streams / "vdmc" / "s11_ra_inter_gvd" / "s11_ra_inter_gvd.vdmc", {"gvd", "avd"}},
      {streams / "vdmc" / "s10_ai_disp3d_444" / "s10_ai_disp3d_444.vdmc", {"gvd"}},
      {streams / "vdmc" / "s4_ai_lossless" / "s4_ai_lossless.vdmc", {"avd"}},
      {streams / "vdmc" / "s8_ai_packed_video" / "s8_ai_packed_video.vdmc", {"pvd"}},
  };
  const std::map<std::string, unsigned> unit_types = {
      {"ovd", V3C_OVD}, {"gvd", V3C_GVD}, {"avd", V3C_AVD}, {"pvd", V3C_PVD}};
  size_t slices = 0;
  for (const auto& [stream, units] : cases) {
    const fs::path ndjson = dir_ / (stream.stem().string() + ".ndjson");
    const test::RunResult parsed =
        run("parse " + stream.string() + " --format ndjson -o " + ndjson.string());
    ASSERT_EQ(parsed.code, 0) << stream << ": " << parsed.err;
    const auto [not_covered, video_nal_units] = video_nal_units_not_covered(ndjson);
    EXPECT_EQ(not_covered, 0u) << stream;
    EXPECT_GE(video_nal_units, 5u) << stream;  // a VPS, an SPS, a PPS and two slices at least
    for (const std::string& unit : units) {
      SCOPED_TRACE(stream.filename().string() + " " + unit);
      const fs::path hevc = dir_ / (stream.stem().string() + "." + unit + ".hevc");
      const fs::path log = dir_ / (stream.stem().string() + "." + unit + ".trace");
      ASSERT_EQ(run("extract " + stream.string() + " --unit " + unit + " -o " + hevc.string()).code,
                0);
      const std::string ffmpeg = "ffmpeg -hide_banner -nostdin -i " + hevc.string() +
                                 " -c copy -bsf:v trace_headers -f null - 2> " + log.string();
      ASSERT_EQ(std::system(ffmpeg.c_str()), 0) << ffmpeg;
      const std::vector<NalUnit> theirs = ffmpeg_trace(log);
      const std::vector<NalUnit> ours = our_elements(ndjson, unit_types.at(unit));
      ASSERT_GE(theirs.size(), 4u);  // a VPS, an SPS, a PPS and a slice at least
      ASSERT_EQ(ours.size(), theirs.size());
      for (size_t i = 0; i < ours.size(); ++i) {
        const NalUnit& a = ours[i];
        const NalUnit& b = theirs[i];
        size_t k = 0;
        while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
        ASSERT_TRUE(k == a.size() && k == b.size())
            << "NAL unit " << i << ", element " << k << ": ours "
            << (k < a.size() ? ::testing::PrintToString(a[k]) : "(none)") << ", FFmpeg's "
            << (k < b.size() ? ::testing::PrintToString(b[k]) : "(none)");
        slices += a[1].value < HEVC_NAL_VPS;
      }
    }
  }
  EXPECT_GE(slices, 40u);
}

// An SPS that cannot be read (zeros where its chroma_format_idc starts: an Exp-Golomb code of
// more than 32 leading zeros) is an error naming its byte and structure; its NAL unit is shown
// as bytes, and the slices that need it are errors too. Parsing goes on to the end (exit 0; 3
// with --strict).
TEST_F(HevcHeaders, ADamagedParameterSetIsAnErrorAtItsPlaceAndStaysBytes) {
  V3C_REQUIRE_STREAMS();
  const fs::path s11 = test::streams_dir() / "vdmc" / "s11_ra_inter_gvd" / "s11_ra_inter_gvd.vdmc";
  const fs::path ndjson = dir_ / "s11.ndjson";
  ASSERT_EQ(run("parse " + s11.string() + " --format ndjson -o " + ndjson.string()).code, 0);
  std::string sps_nal;  // "U.N"
  uint64_t bit = 0;
  for_each_video_element(ndjson, [&](const VideoElement& e) {
    if (sps_nal.empty() && e.name == "chroma_format_idc") {
      sps_nal = e.nal;
      bit = (*e.json)["bit"].get<uint64_t>();
    }
  });
  ASSERT_FALSE(sps_nal.empty());
  std::vector<uint8_t> data;
  {
    const std::string bytes = test::slurp(s11);
    data.assign(bytes.begin(), bytes.end());
  }
  for (uint64_t i = bit / 8; i < bit / 8 + 6; ++i) data[i] = 0;
  const fs::path damaged = write_copy("damaged.vdmc", data);
  const fs::path out = dir_ / "damaged.ndjson";
  const test::RunResult r =
      run("parse " + damaged.string() + " --format ndjson -o " + out.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("error: byte " + std::to_string(bit / 8)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("seq_parameter_set_rbsp: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("which has not been received [video-header-failed]"), std::string::npos)
      << r.err;
  size_t payloads = 0, headers = 0;
  for_each_video_element(out, [&](const VideoElement& e) {
    if (e.nal == sps_nal) {
      EXPECT_NE(e.name, "chroma_format_idc");
      payloads += e.name == "nal_unit_payload";
    }
    headers += e.name == "first_slice_segment_in_pic_flag";
  });
  EXPECT_EQ(payloads, 1u);
  EXPECT_GT(headers, 0u);  // the other sub-bitstream's slices are still shown
  EXPECT_EQ(run("parse " + damaged.string() + " --strict -o /dev/null").code, 3);
}

}  // namespace
}  // namespace v3c
