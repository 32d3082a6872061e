#include "support/tile_log.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include "support/streams.hpp"

namespace v3c::test {

std::vector<TileLogLine> tile_log(const std::filesystem::path& stream) {
  const std::filesystem::path path = conformance_log(stream, "tile_log");
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  const std::regex frame(R"(^AtlasFrameIndex = (\d+))");
  const std::regex tile(R"(TileID =\s*(\d+), AtlasFrameOrderCntVal = (\d+), TileType = (\d+),)"
                        R"(.*TileTotalMeshpatches =\s*(\d+))");
  std::vector<TileLogLine> out;
  uint64_t frame_index = 0;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, frame)) {
      frame_index = std::stoull(m[1]);
    } else if (std::regex_search(line, m, tile)) {
      out.push_back({frame_index, std::stoull(m[1]), std::stoull(m[2]), std::stoull(m[3]),
                     std::stoull(m[4])});
    }
  }
  return out;
}

}  // namespace v3c::test
