// The V-DMC atlas decoding process against the reference decoder: on every V-DMC stream, the
// tile and atlas logs we write from our decoded atlas frames (tile types, areas, sizes, counts
// and the MD5 of the decoded patches in the model's byte layout) equal the model's
// *_conformance_dec_tile_log.txt and *_atlas_log.txt line for line, spaces aside (as the model's
// checker compares).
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

// Every atlas frame of the stream's atlas 0, by frame index, and the stream's VPS.
struct Decoded {
  std::vector<DecodedAtlasFrame> frames;
  V3cParameterSet vps;
};

Decoded decode_atlas(const fs::path& path) {
  InputFile input;
  EXPECT_TRUE(input.open(path.string()).ok());
  StreamParser parser(input.data(), ParseOptions{Depth::full});
  EXPECT_TRUE(parser.read_header().ok());
  SampleStreamV3cUnit unit;
  Status st;
  AtlasDecoder decoder;
  Decoded out;
  while (parser.next(unit, st)) {
    EXPECT_TRUE(unit.payload_status.ok()) << unit.payload_status.describe();
    if (unit.unit.header.vuh_unit_type == V3C_VPS) out.vps = unit.unit.vps;
    if (unit.unit.header.vuh_unit_type != V3C_AD || unit.unit.header.vuh_atlas_id != 0) continue;
    for (const NalUnit& n : unit.unit.nal_stream.nal_units) {
      const Status s = decoder.decode(n);
      EXPECT_TRUE(s.ok()) << path.filename() << ": " << s.describe();
      while (auto f = decoder.pop_frame()) out.frames.push_back(*f);
    }
  }
  decoder.flush();
  while (auto f = decoder.pop_frame()) out.frames.push_back(*f);
  std::stable_sort(out.frames.begin(), out.frames.end(),
                   [](const auto& a, const auto& b) { return a.frame_index < b.frame_index; });
  return out;
}

// Our lines of a log against the model's, stopping at the first difference; the lines compared.
size_t compare(const std::vector<std::string>& ours, const fs::path& log) {
  const std::vector<std::string> expected = read_log(log);
  EXPECT_FALSE(expected.empty());
  for (size_t i = 0; i < std::max(ours.size(), expected.size()); ++i) {
    if (i >= ours.size()) {
      ADD_FAILURE() << "missing line " << expected[i];
      break;
    }
    if (i >= expected.size()) {
      ADD_FAILURE() << "extra line " << ours[i];
      break;
    }
    EXPECT_EQ(ours[i], expected[i]) << "line " << i + 2 << " of " << log.filename();
    if (ours[i] != expected[i]) break;
  }
  return expected.size();
}

TEST(AtlasDecoding, TileAndAtlasLogsMatchTheReferenceDecoder) {
  V3C_REQUIRE_STREAMS();
  size_t streams = 0, lines = 0;
  for (const fs::path& path : test::all_v3c_streams()) {
    if (path.extension() != ".vdmc") continue;
    SCOPED_TRACE(path.filename().string());
    const Decoded d = decode_atlas(path);
    std::vector<std::string> tile, atlas;
    for (const DecodedAtlasFrame& f : d.frames) {
      for (const std::string& line : tile_log_lines(f)) tile.push_back(without_spaces(line));
      for (const std::string& line : atlas_log_lines(f, d.vps))
        atlas.push_back(without_spaces(line));
    }
    lines += compare(tile, test::conformance_log(path, "tile_log"));
    lines += compare(atlas, test::conformance_log(path, "atlas_log"));
    ++streams;
  }
  EXPECT_EQ(streams, 20u) << "V-DMC streams";
  EXPECT_GT(lines, 200u);
}

}  // namespace
}  // namespace v3c::decoder
