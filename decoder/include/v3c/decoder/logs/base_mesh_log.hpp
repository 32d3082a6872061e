// The reference decoder's base-mesh conformance log (V-DMC test model v14,
// *_conformance_dec_basemesh_log.txt): per base-mesh frame of a coded sequence, by frame order
// count, its submesh count and, per submesh slot, the vertex count, whether it has texture
// coordinates and the MD5 of its mesh (docs/hashes.md).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "v3c/decoder/basemesh/decoded_base_mesh.hpp"

namespace v3c::decoder {

inline constexpr const char* kBaseMeshLogHeader = "**********BASEMESH BITSTREAM**********";
// Order counts without a frame logged at most (the rest are left out).
inline constexpr uint64_t kMaxEmptyFrameSlots = 1024;

// The slots of a log by frame order count, as the model writes them: every count from 0 to the
// largest, `slot(order, frame)` with the frame of that count or nullptr; counts no frame has are
// visited up to kMaxEmptyFrameSlots of them (a stream whose counts jump by thousands does not
// make the log grow without its frames).
template <class Frame, class Slot>
void for_each_order_slot(const std::map<int64_t, const Frame*>& by_order, Slot slot) {
  if (by_order.empty()) return;
  const int64_t last = by_order.rbegin()->first;
  uint64_t empty = 0;
  for (int64_t order = 0; order <= last; ++order) {
    const auto it = by_order.find(order);
    if (it == by_order.end() && ++empty > kMaxEmptyFrameSlots) {
      order = by_order.upper_bound(order)->first - 1;
      continue;
    }
    slot(order, it == by_order.end() ? nullptr : it->second);
  }
}

// What the log keeps of a frame: without its meshes, only their counts and MD5s.
struct BaseMeshLogFrame {
  struct Submesh {
    uint32_t submesh_index = 0;
    size_t vertices = 0;
    bool texcoords = false;
    std::string md5;
  };
  int64_t order = 0;
  uint32_t submesh_count = 0;
  std::vector<uint32_t> submesh_ids;
  std::vector<Submesh> submeshes;  // the decoded ones
};
BaseMeshLogFrame base_mesh_log_frame(const DecodedBaseMeshFrame& frame);

// The lines after the header for the frames of one coded sequence, in any order: one slot per
// order count from 0 to the largest, and in each one per submesh index up to the largest count
// of any frame's BMFPS; a slot without a decoded mesh logs 0 vertices and the MD5 of nothing, as
// the model does.
std::vector<std::string> base_mesh_log_lines(const std::vector<BaseMeshLogFrame>& frames);
std::vector<std::string> base_mesh_log_lines(
    const std::vector<std::shared_ptr<const DecodedBaseMeshFrame>>& frames);

}  // namespace v3c::decoder
