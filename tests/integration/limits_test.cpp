// Resource limits end to end: every real stream passes the defaults with room to spare; a real
// stream with a lowered limit, and a crafted SPS announcing a huge picture, fail with the limit,
// its value and its option; the CLI takes the options, exits 3 and keeps its partial output; and
// its peak memory on a crafted hostile stream stays bounded.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli.hpp"
#include "support/streams.hpp"
#include "v3c/decoder/video/annexb_split.hpp"
#include "v3c/decoder/video/picture_limits.hpp"
#include "v3c/decoder/video/video_decoder.hpp"
#include "v3c/decoder/video/video_pictures.hpp"
#include "v3c/parser/annexb.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/video/hevc_parameter_sets.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;

const fs::path kExample = fs::path(V3C_SOURCE_DIR) / "streams" / "example" / "example.v3c";

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

fs::path bunny() { return test::streams_dir() / "vpcc" / "bunny_vox9_AI_2f.vpcc"; }

// The video sub-bitstream of the first video unit of type `type` in `data`.
VideoSubBitstream video_sub_bitstream(std::span<const uint8_t> data, uint8_t type) {
  StreamParser parser(data, ParseOptions{.depth = Depth::nal, .limits = {}});
  EXPECT_TRUE(parser.read_header().ok());
  SampleStreamV3cUnit unit;
  Status st;
  while (parser.next(unit, st) && st.ok())
    if (unit.unit.header.vuh_unit_type == type) return unit.unit.video;
  ADD_FAILURE() << "no unit of type " << int{type};
  return {};
}

// The same as an Annex-B stream.
std::vector<uint8_t> video_unit(std::span<const uint8_t> data, uint8_t type) {
  return to_annex_b(video_sub_bitstream(data, type));
}

// `stream` with each SPS's picture size replaced.
std::vector<uint8_t> with_picture_size(std::span<const uint8_t> stream, uint32_t width,
                                       uint32_t height) {
  std::vector<uint8_t> out;
  HevcParameterSets sets;
  for (std::span<const uint8_t> nal : video::split_annex_b(stream)) {
    std::vector<uint8_t> bytes(nal.begin(), nal.end());
    HevcNalUnitInfo info;
    if (((nal[0] >> 1) & 0x3f) == HEVC_NAL_SPS && read_hevc_nal_unit(nal, 0, sets, info).ok()) {
      HevcSps sps = *info.sps;
      sps.pic_width_in_luma_samples = width;
      sps.pic_height_in_luma_samples = height;
      sps.conformance_window_flag = false;
      sps.conf_win_left_offset = sps.conf_win_right_offset = 0;
      sps.conf_win_top_offset = sps.conf_win_bottom_offset = 0;
      EXPECT_TRUE(write_hevc_sps_nal_unit(info.header, sps, bytes).ok());
    }
    out.insert(out.end(), {0, 0, 0, 1});
    out.insert(out.end(), bytes.begin(), bytes.end());
  }
  return out;
}

Status decode(std::span<const uint8_t> annex_b, const Limits& limits, uint64_t& pictures) {
  pictures = 0;
  return video::decode_annex_b(
      annex_b, VideoCodec::hevc, "test stream",
      [&](const video::Picture&) { return ++pictures > 0; },
      video::DecodeOptions{.max_pictures = 0, .limits = limits});
}

// A V3C sample stream of one occupancy video unit of `count` 6-byte NAL units.
std::vector<uint8_t> many_nal_units(uint64_t count) {
  std::vector<uint8_t> s{0x60};
  auto put32 = [&](uint64_t x) {
    for (int shift = 24; shift >= 0; shift -= 8) s.push_back(static_cast<uint8_t>(x >> shift));
  };
  put32(4 + 6 * count);
  put32(uint64_t{V3C_OVD} << 27);
  for (uint64_t i = 0; i < count; ++i) {
    put32(2);
    s.insert(s.end(), {0x02, 0x01});
  }
  return s;
}

// ---- the defaults on real streams ----

TEST(DefaultLimits, EveryRealStreamParsesWithinAQuarterOfThem) {
  V3C_REQUIRE_STREAMS();
  // A quarter of each limit still passes: the defaults leave a margin of 4 at least.
  const Limits quarter{.max_memory = Limits{}.max_memory / 4,
                       .max_frame_memory = Limits{}.max_frame_memory / 4,
                       .max_count = Limits{}.max_count / 4,
                       .max_frame_time = Limits{}.max_frame_time / 4};
  for (const fs::path& p : test::all_v3c_streams()) {
    const auto data = test::read_file(p);
    StreamParser parser(data, ParseOptions{.depth = Depth::full, .limits = quarter});
    ASSERT_TRUE(parser.read_header().ok()) << p;
    SampleStreamV3cUnit unit;
    Status st;
    while (parser.next(unit, st)) {
      ASSERT_TRUE(st.ok()) << p << ": " << st.describe();
      const std::string error = unit.payload_status.ok() ? "" : unit.payload_status.describe();
      EXPECT_FALSE(contains(error, "raise it with")) << p << ": " << error;
      if (!unit.payload_status.ok() || !is_video_unit(unit.unit.header.vuh_unit_type)) continue;
      const std::vector<uint8_t> annex_b = to_annex_b(unit.unit.video);
      const Status pictures =
          video::check_picture_limits(video::split_annex_b(annex_b), quarter, p.string());
      EXPECT_TRUE(pictures.ok()) << pictures.describe();
    }
  }
}

// ---- the decoder ----

TEST(DecoderLimits, AnSpsAnnouncingAHugePictureFailsBeforeDecoding) {
  V3C_REQUIRE_STREAMS();
  const auto annex_b =
      with_picture_size(video_unit(test::read_file(bunny()), V3C_OVD), 32768, 32768);
  uint64_t pictures = 0;
  const Status frame = decode(annex_b, Limits{}, pictures);
  ASSERT_FALSE(frame.ok());
  EXPECT_EQ(frame.error().message,
            "test stream: NAL unit 1 (SPS 0) announces 32768x32768 pictures in 4:2:0 at 8 bits: "
            "1610612736 bytes (1536M) a picture, over the limit of 268435456 bytes (256M) (raise "
            "it with --max-frame-memory)");
  EXPECT_EQ(pictures, 0u);
  // With room for one picture, the pictures the decoder holds (its DPB and one more) do not fit.
  const Status memory = decode(annex_b, Limits{.max_frame_memory = uint64_t{2} << 30}, pictures);
  ASSERT_FALSE(memory.ok());
  EXPECT_PRED2(contains, memory.error().message,
               "over the limit of 2147483648 bytes (2G) (raise it with --max-memory)");
  EXPECT_EQ(pictures, 0u);
}

TEST(DecoderLimits, ALoweredFrameMemoryRefusesTheLargerUnitsOfARealStream) {
  V3C_REQUIRE_STREAMS();
  const auto data = test::read_file(bunny());
  uint64_t pictures = 0;
  const Limits limits{.max_frame_memory = 1u << 20};
  EXPECT_TRUE(decode(video_unit(data, V3C_OVD), limits, pictures).ok());  // 152x296
  EXPECT_EQ(pictures, 2u);
  const Status st = decode(video_unit(data, V3C_GVD), limits, pictures);  // 608x1184
  ASSERT_FALSE(st.ok());
  EXPECT_PRED2(contains, st.error().message,
               "608x1184 pictures in 4:2:0 at 8 bits: 1079808 bytes a picture, over the limit "
               "of 1048576 bytes (1M) (raise it with --max-frame-memory)");
}

TEST(DecoderLimits, APictureOverTheTimeLimitIsNamed) {
  V3C_REQUIRE_STREAMS();
  uint64_t pictures = 0;
  const Status st = decode(video_unit(test::read_file(bunny()), V3C_GVD),
                           Limits{.max_frame_time = 1e-7}, pictures);
  ASSERT_FALSE(st.ok());
  EXPECT_PRED2(contains, st.error().message, "test stream: picture 0 (access unit ");
  EXPECT_PRED2(contains, st.error().message,
               "s to decode, over the limit of 1e-07 s (raise it with --max-frame-time)");
  EXPECT_EQ(pictures, 0u);
}

// ---- the video parameter sets ----

// s11's attribute video: FFmpeg's trace_headers reads num_short_term_ref_pic_sets 5 in its SPS
// (after 3 sub-layers), so a count limit of 4 refuses the SPS, in the decoder and in the
// analyzer, and one of 5 passes.
TEST(VideoParameterSetLimits, TheCountLimitAppliesToTheListsOfAnSps) {
  V3C_REQUIRE_STREAMS();
  const auto data =
      test::read_file(test::streams_dir() / "vdmc" / "s11_ra_inter_gvd" / "s11_ra_inter_gvd.vdmc");
  const VideoSubBitstream video = video_sub_bitstream(data, V3C_AVD);
  const std::vector<uint8_t> annex_b = to_annex_b(video);
  const auto nal_units = video::split_annex_b(annex_b);
  const std::string refused =
      "num_short_term_ref_pic_sets count 5 exceeds the limit of 4 entries (raise it with "
      "--max-count)";
  const Limits four{.max_count = 4};
  const Limits five{.max_count = 5};

  uint64_t pictures = 0;
  const Status decoded = decode(annex_b, four, pictures);
  ASSERT_FALSE(decoded.ok());
  EXPECT_PRED2(contains, decoded.error().message, refused);
  EXPECT_EQ(pictures, 0u);
  EXPECT_FALSE(video::check_picture_limits(nal_units, four, "s11").ok());
  EXPECT_TRUE(video::check_picture_limits(nal_units, five, "s11").ok());

  std::vector<video::VideoPicture> grouped;
  const Status analyzed = video::video_pictures(video, grouped, four);
  ASSERT_FALSE(analyzed.ok());
  EXPECT_PRED2(contains, analyzed.error().message, refused);
  ASSERT_TRUE(video::video_pictures(video, grouped, five).ok());
  EXPECT_EQ(grouped.size(), 9u);  // the MANIFEST's 9 frames
}

// ---- the command line ----

class LimitsCli : public test::CliTest {};

TEST_F(LimitsCli, HelpListsTheLimitOptions) {
  for (const char* command : {"parse", "decode", "stats", "diff"}) {
    const auto r = run(std::string(command) + " --help");
    EXPECT_EQ(r.code, 0);
    for (const char* option :
         {"--max-memory SIZE", "--max-frame-memory SIZE", "--max-count N", "--max-frame-time"})
      EXPECT_PRED2(contains, r.out, option);
  }
}

TEST_F(LimitsCli, MalformedLimitsAreUsageErrors) {
  const std::string in = kExample.string();
  EXPECT_EQ(run("parse " + in + " --max-memory 2X").code, 1);
  EXPECT_EQ(run("parse " + in + " --max-memory 0").code, 1);
  EXPECT_EQ(run("parse " + in + " --max-count -3").code, 1);
  EXPECT_EQ(run("parse " + in + " --max-frame-time 0").code, 1);
  const auto r = run("parse " + in + " --max-frame-memory=lots");
  EXPECT_EQ(r.code, 1);
  EXPECT_PRED2(contains, r.err, "--max-frame-memory takes a size in bytes such as 512M or 2G");
  const std::string valid = " --max-memory 512M --max-count 100000 --max-frame-time 2.5 -o ";
  EXPECT_EQ(run("parse " + in + valid + (dir_ / "out.json").string()).code, 0);
}

TEST_F(LimitsCli, ParseOverALoweredLimitExitsThreeAndKeepsWhatItParsed) {
  const auto r = run("parse " + kExample.string() + " --max-memory 1K --format ndjson");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_PRED2(contains, r.err, "over the limit of 1024 bytes (1K) (raise it with --max-memory)");
  EXPECT_PRED2(contains, r.out, "\"units[0]");  // the units before are printed
  const auto c = run("parse " + kExample.string() + " --max-count 1");
  EXPECT_EQ(c.code, 3) << c.err;
  EXPECT_PRED2(contains, c.err, "exceeds the limit of 1 entries (raise it with --max-count)");
  EXPECT_PRED2(contains, c.out, "\"schema_version\"");
}

TEST_F(LimitsCli, StatsAndDiffTakeTheLimitsToo) {
  const std::string in = kExample.string();
  const auto s = run("stats " + in + " --format json --max-count 1");
  EXPECT_EQ(s.code, 3) << s.err;
  EXPECT_PRED2(contains, s.err, "exceeds the limit of 1 entries (raise it with --max-count)");
  EXPECT_PRED2(contains, s.out, "\"total_bits\"");  // the document is still written
  EXPECT_EQ(run("stats " + in + " --max-count 0").code, 1);
  const auto d = run("diff " + in + " " + in + " --max-memory 1K");
  EXPECT_EQ(d.code, 3) << d.err;
  EXPECT_PRED2(contains, d.err, "(raise it with --max-memory)");
  EXPECT_EQ(run("diff " + in + " " + in + " --max-count 100000").code, 0);
}

TEST_F(LimitsCli, DecodeOverALimitFailsThatUnitAndDecodesTheOthers) {
  V3C_REQUIRE_STREAMS();
  const fs::path out = dir_ / "frame";
  const auto r = run("decode " + bunny().string() + " --video --no-png --max-frame-memory 1M -o " +
                     out.string());
  EXPECT_EQ(r.code, 3);
  EXPECT_PRED2(contains, r.err,
               "GVD unit (atlas 0, map 0): NAL unit 1 (SPS 0) announces 608x1184 pictures");
  EXPECT_PRED2(contains, r.err, "(raise it with --max-frame-memory)");
  EXPECT_TRUE(fs::exists(out / "unit002_ovd_atlas0_152x296_yuv420p.yuv"));
  const auto t = run("decode " + bunny().string() + " --video --no-png --max-frame-time 1e-7 -o " +
                     (dir_ / "time").string());
  EXPECT_EQ(t.code, 3);
  EXPECT_PRED2(contains, t.err, "over the limit of 1e-07 s (raise it with --max-frame-time)");
}

const fs::path kTime = "/usr/bin/time";

// Runs `v3c ARGS` under GNU time and returns its peak resident memory in bytes. (The rusage of a
// child of this process would count this process's memory too: fork and vfork start from it.)
uint64_t peak_rss(const fs::path& dir, const std::string& args, int& code) {
  const fs::path report = dir / "rss";
  const std::string cmd = kTime.string() + " -f %M -o " + report.string() + " " + V3C_CLI_PATH +
                          " " + args + " > /dev/null 2> /dev/null";
  const int status = std::system(cmd.c_str());
  code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::istringstream in(test::slurp(report));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;  // after "Command exited with non-zero status N"
  return last.empty() ? UINT64_MAX : std::stoull(last) * 1024;
}

TEST_F(LimitsCli, TheJsonTreeOfAUnitIsCutAtTheMemoryLimit) {
  // 200 NAL units: the parser's buffers fit in 64 KiB, their JSON tree does not.
  const fs::path in = write_copy("tiny_nal_units.v3c", many_nal_units(200));
  const auto r = run("parse " + in.string() + " --max-memory 64K");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_PRED2(contains, r.err,
               "in units[0]: the JSON of this unit is cut here: it would take more than 65536 "
               "bytes (64K) (raise it with --max-memory, or use --format ndjson, which streams)");
  const auto doc = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(doc.is_discarded()) << "the output is not one JSON document";
  EXPECT_PRED2(contains, doc["units"][0]["error"]["message"].get<std::string>(), "is cut here");
  EXPECT_EQ(run("parse " + in.string() + " --max-memory 64K --format ndjson -o /dev/null").code, 0);
  EXPECT_EQ(run("parse " + in.string() + " -o /dev/null").code, 0);
}

TEST_F(LimitsCli, PeakMemoryOnAHostileStreamStaysBounded) {
  // 25 MB claiming 4 million NAL units: the default count limit stops it at the 1048577th.
  const fs::path in = write_copy("hostile.v3c", many_nal_units(4u << 20));
  const uint64_t input = fs::file_size(in);
  if (!fs::exists(kTime)) GTEST_SKIP() << "no " << kTime << " to measure peak memory with";
  int code = 0;
  const uint64_t baseline = peak_rss(dir_, "parse " + kExample.string() + " --depth units", code);
  ASSERT_EQ(code, 0);
  // --select streams its matches: what is held is the parser's.
  const uint64_t by_count =
      peak_rss(dir_, "parse " + in.string() + " --select '**.vuh_unit_type'", code);
  EXPECT_EQ(code, 3);
  const uint64_t by_memory = peak_rss(
      dir_, "parse " + in.string() + " --max-memory 16M --select '**.vuh_unit_type'", code);
  EXPECT_EQ(code, 3);
  // The JSON tree of the unit is cut at the limit too.
  const uint64_t json = peak_rss(dir_, "parse " + in.string() + " --max-memory 64M", code);
  EXPECT_EQ(code, 3);
  std::printf(
      "input %llu bytes; peak RSS: baseline %llu, default limits %llu, --max-memory 16M "
      "%llu, JSON with --max-memory 64M %llu\n",
      static_cast<unsigned long long>(input), static_cast<unsigned long long>(baseline),
      static_cast<unsigned long long>(by_count), static_cast<unsigned long long>(by_memory),
      static_cast<unsigned long long>(json));
  // The input is mapped (resident as it is read); the parser holds what it charged.
  const uint64_t slack = 16u << 20;
  EXPECT_LT(by_count, baseline + input + 2 * Limits{}.max_count * sizeof(VideoNalUnit) + slack);
  EXPECT_LT(by_memory, baseline + input + (16u << 20) + slack);
  EXPECT_LT(json, baseline + input + (16u << 20) + 2 * (64u << 20) + slack);
}

}  // namespace
}  // namespace v3c
