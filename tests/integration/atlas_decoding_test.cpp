// The V-DMC atlas decoding process against the reference decoder: on every V-DMC stream, the
// tile log we write from our decoded atlas frames (tile types, areas, patch counts and the MD5 of
// every tile's decoded patches in the model's byte layout) equals the model's
// *_conformance_dec_tile_log.txt line for line, spaces aside (as the model's checker compares).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/streams.hpp"
#include "v3c/decoder/atlas/atlas_decoder.hpp"
#include "v3c/decoder/logs/atlas_logs.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c::decoder {
namespace {

namespace fs = std::filesystem;

std::string without_spaces(std::string s) {
  s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); }),
          s.end());
  return s;
}

// The log's lines after its header line, spaces removed.
std::vector<std::string> read_log(const fs::path& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (!line.starts_with("*") && !without_spaces(line).empty())
      lines.push_back(without_spaces(line));
  return lines;
}

// Every atlas frame of the stream's atlas 0, by frame index.
std::vector<DecodedAtlasFrame> decode_atlas(const fs::path& path, AtlasDecoder& decoder) {
  InputFile input;
  EXPECT_TRUE(input.open(path.string()).ok());
  StreamParser parser(input.data(), ParseOptions{Depth::full});
  EXPECT_TRUE(parser.read_header().ok());
  SampleStreamV3cUnit unit;
  Status st;
  std::vector<DecodedAtlasFrame> frames;
  while (parser.next(unit, st)) {
    EXPECT_TRUE(unit.payload_status.ok()) << unit.payload_status.describe();
    if (unit.unit.header.vuh_unit_type != V3C_AD || unit.unit.header.vuh_atlas_id != 0) continue;
    for (const NalUnit& n : unit.unit.nal_stream.nal_units) {
      const Status s = decoder.decode(n);
      EXPECT_TRUE(s.ok()) << path.filename() << ": " << s.describe();
      while (auto f = decoder.pop_frame()) frames.push_back(*f);
    }
  }
  decoder.flush();
  while (auto f = decoder.pop_frame()) frames.push_back(*f);
  std::stable_sort(frames.begin(), frames.end(),
                   [](const auto& a, const auto& b) { return a.frame_index < b.frame_index; });
  return frames;
}

TEST(AtlasDecoding, TileLogsMatchTheReferenceDecoder) {
  V3C_REQUIRE_STREAMS();
  size_t streams = 0, tiles = 0;
  for (const fs::path& path : test::all_v3c_streams()) {
    if (path.extension() != ".vdmc") continue;
    const fs::path log = test::conformance_log(path, "tile_log");
    if (log.empty()) continue;
    SCOPED_TRACE(path.filename().string());
    AtlasDecoder decoder;
    std::vector<std::string> ours;
    for (const DecodedAtlasFrame& f : decode_atlas(path, decoder))
      for (const std::string& line : tile_log_lines(f)) ours.push_back(without_spaces(line));
    const std::vector<std::string> expected = read_log(log);
    ASSERT_FALSE(expected.empty());
    for (size_t i = 0; i < std::max(ours.size(), expected.size()); ++i) {
      ASSERT_LT(i, ours.size()) << "missing line " << expected[i];
      ASSERT_LT(i, expected.size()) << "extra line " << ours[i];
      EXPECT_EQ(ours[i], expected[i]) << "line " << i + 2 << " of " << log.filename();
      if (ours[i] != expected[i]) break;
    }
    tiles += static_cast<size_t>(std::count_if(
        expected.begin(), expected.end(), [](const auto& l) { return l.starts_with("TileID"); }));
    ++streams;
  }
  EXPECT_EQ(streams, 20u) << "V-DMC streams with a tile log";
  EXPECT_GT(tiles, 60u);
}

}  // namespace
}  // namespace v3c::decoder
