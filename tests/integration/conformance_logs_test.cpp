// The conformance logs we write in process, against the reference decoder's files: on every
// V-DMC stream the atlas, tile and base-mesh logs are byte for byte the model's (header lines,
// spacing and all), what `cmp` compares.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "support/assemble.hpp"
#include "support/streams.hpp"
#include "v3c/decoder/logs/conformance_logs.hpp"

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
    const test::Assembled assembled = test::assemble(path, options);
    EXPECT_TRUE(assembled.diagnostics.empty()) << assembled.diagnostics.front();
    ConformanceLogCollector collector;
    for (const AssembledFrame& f : assembled.frames) collector.add(f);
    std::map<std::string, std::string> ours;
    for (const ConformanceLog& log : collector.logs()) {
      EXPECT_EQ(log.atlas_id, 0u);  // MANIFEST: one atlas in every V-DMC stream
      ours[log.kind] = log.text;
    }
    ASSERT_EQ(ours.size(), 3u);
    for (const char* kind : {"atlas_log", "tile_log", "basemesh_log"}) {
      const std::vector<uint8_t> theirs = test::read_file(test::conformance_log(path, kind));
      EXPECT_EQ(ours[kind], std::string(theirs.begin(), theirs.end())) << kind;
    }
  }
  EXPECT_EQ(streams, 20u);  // MANIFEST: s1..s20
}

}  // namespace
}  // namespace v3c::decoder
