// The V-DMC reference decoder's tile logs (*_conformance_dec_tile_log.txt): a line per tile of
// each atlas frame.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace v3c::test {

struct TileLogLine {
  uint64_t frame_index = 0;  // AtlasFrameIndex: the frame's output position
  uint64_t tile_id = 0;      // TileID
  uint64_t order_cnt = 0;    // AtlasFrameOrderCntVal
  uint64_t tile_type = 0;    // TileType: ath_type
  uint64_t patches = 0;      // TileTotalMeshpatches
};

// The tile lines of the tile log of `stream` (its folder holds the logs), in the log's order.
std::vector<TileLogLine> tile_log(const std::filesystem::path& stream);

}  // namespace v3c::test
