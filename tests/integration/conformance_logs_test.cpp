// The conformance logs we write in process, against the reference decoder's files: on every
// V-DMC stream the atlas, tile, base-mesh, arithmetic-coded displacement (s2 and s5 have
// displacements in them; the others the header alone), high-level syntax (s14's with its
// zippering SEI lines), whole-stream and picture logs are byte for byte the model's (header
// lines, spacing and all), what `cmp` compares. MANIFEST: s4's texture video uses screen-content
// coding tools Debian's libavcodec lacks, so it has no picture log of ours. On the V-PCC streams,
// the logs of TMC2 v24.0 (vpcc/<stream>_tmc2/: high-level syntax, atlas, tile, picture and
// whole-stream logs) byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "support/assemble.hpp"
#include "support/streams.hpp"
#include "v3c/decoder/logs/conformance_logs.hpp"
#include "v3c/decoder/md5.hpp"
#include "v3c/decoder/video/video_decoder.hpp"

namespace v3c::decoder {
namespace {

namespace fs = std::filesystem;

TEST(ConformanceLogs, EveryStreamsLogsAreTheReferenceDecodersByteForByte) {
  V3C_REQUIRE_STREAMS();
  size_t streams = 0;
  for (const fs::path& path : test::all_v3c_streams()) {
    if (path.extension() != ".vdmc") continue;
    ++streams;
    SCOPED_TRACE(path.stem().string());
    FrameAssembler::Options options;
    options.decode_base_mesh = true;
    options.decode_displacements = true;
    ConformanceLogCollector collector;
    V3cParameterSet vps;
    size_t failed_videos = 0;
    const test::Assembled assembled =
        test::assemble(path, options, [&](const SampleStreamV3cUnit& u) {
          if (u.unit.header.vuh_unit_type == V3C_VPS) vps = u.unit.vps;
          if (is_video_unit(u.unit.header.vuh_unit_type)) {
            const Status st = video::decode_unit(u.unit, [&](const video::Picture& p) {
              collector.add_picture(u.unit.header, vps, p);
              return true;
            });
            failed_videos += !st.ok();
          }
          return 1;
        });
    EXPECT_TRUE(assembled.diagnostics.empty()) << assembled.diagnostics.front();
    for (const AssembledFrame& f : assembled.frames) collector.add(f);
    const std::vector<uint8_t> stream = test::read_file(path);
    collector.add_stream_md5(md5_hex(stream));
    std::map<std::string, std::string> ours;
    for (const ConformanceLog& log : collector.logs()) {
      EXPECT_EQ(log.atlas_id, 0u);  // MANIFEST: one atlas in every V-DMC stream
      ours[log.kind] = log.text;
    }
    const bool scc = path.stem() == "s4_ai_lossless";
    EXPECT_EQ(failed_videos, scc ? 1u : 0u);
    ASSERT_EQ(ours.size(), scc ? 7u : 8u);
    const std::vector<uint8_t> md5_log = test::read_file(
        path.parent_path() / (path.stem().string() + "_conformance_dec_bitstream_md5.txt"));
    EXPECT_EQ(ours["bitstream_md5"], std::string(md5_log.begin(), md5_log.end()));
    for (const char* kind : {"atlas_log", "tile_log", "basemesh_log", "ac_displacement_log",
                             "hls_md5", "dscr_bitstr", "picture_log"}) {
      if (scc && std::string(kind) == "picture_log") continue;
      const std::vector<uint8_t> theirs = test::read_file(test::conformance_log(path, kind));
      EXPECT_EQ(ours[kind], std::string(theirs.begin(), theirs.end())) << kind;
    }
  }
  EXPECT_EQ(streams, 20u);  // MANIFEST: s1..s20
}

TEST(ConformanceLogs, VpccStreamsLogsAreTmc2sByteForByte) {
  V3C_REQUIRE_STREAMS();
  size_t streams = 0;
  for (const fs::path& path : test::all_v3c_streams()) {
    if (path.extension() != ".vpcc") continue;
    ++streams;
    SCOPED_TRACE(path.stem().string());
    ConformanceLogCollector collector;
    V3cParameterSet vps;
    const test::Assembled assembled = test::assemble(path, {}, [&](const SampleStreamV3cUnit& u) {
      if (u.unit.header.vuh_unit_type == V3C_VPS) vps = u.unit.vps;
      if (is_video_unit(u.unit.header.vuh_unit_type)) {
        const Status st = video::decode_unit(u.unit, [&](const video::Picture& p) {
          collector.add_picture(u.unit.header, vps, p);
          return true;
        });
        EXPECT_TRUE(st.ok()) << st.describe();
      }
      return 1;
    });
    for (const AssembledFrame& f : assembled.frames) collector.add(f);
    collector.add_stream_md5(md5_hex(test::read_file(path)));
    EXPECT_TRUE(collector.unsupported().empty());
    std::map<std::string, std::string> ours;
    for (const ConformanceLog& log : collector.logs()) {
      EXPECT_TRUE(log.tmc2) << log.kind;
      ours[log.kind] = log.text;
    }
    EXPECT_EQ(ours.size(), 5u);
    const fs::path dir = path.parent_path() / (path.stem().string() + "_tmc2");
    for (const char* kind : {"atlas_log", "tile_log", "hls_md5", "picture_log", "bitstream_md5"}) {
      const std::vector<uint8_t> theirs =
          test::read_file(dir / (path.stem().string() + "_dec_" + kind + ".txt"));
      ASSERT_FALSE(theirs.empty()) << kind;
      EXPECT_EQ(ours[kind], std::string(theirs.begin(), theirs.end())) << kind;
    }
  }
  EXPECT_EQ(streams, 2u);  // MANIFEST: the two bunny streams
}

}  // namespace
}  // namespace v3c::decoder
