// The atlas frames of one atlas in decoding order: their index, their atlas frame order count
// (ISO/IEC 23090-5 8.2.3.1) and what each tile keeps for later frames (for the parser, the patch
// placements of V-PCC tiles), which the inter, merge and skip patches of later frames predict
// from (the reference atlas frame list of each tile, 8.2.3.2, equation 26 for short-term
// entries).
#pragma once

#include <cstdint>
#include <deque>
#include <iterator>
#include <map>
#include <vector>

#include "v3c/syntax/atlas/asps.hpp"
#include "v3c/syntax/atlas/atlas_tile_header.hpp"
#include "v3c/syntax/atlas/vpcc_patches.hpp"
#include "v3c/syntax/v3c/frame_order.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"

namespace v3c {

template <class Tile>
class AtlasFrameList {
 public:
  // Frames kept for reference: the largest decoded atlas frame buffer, and the current frame.
  static constexpr size_t kKeptFrames = 17;

  // The frame a tile belongs to, in decoding order: a tile whose ath_atlas_frm_order_cnt_lsb
  // differs from the previous tile's starts a new frame.
  uint64_t frame_of(const AtlasTileHeader& ath, unsigned nal_unit_type,
                    const AtlasSequenceParameterSet& asps) {
    const uint32_t lsb = ath.ath_atlas_frm_order_cnt_lsb;
    if (counter_.starts_frame(lsb)) {
      const FrameOrder o =
          counter_.start(lsb, asps.afoc_lsb_bits(), restarts_order_count(nal_unit_type),
                         asps.asps_atlas_sequence_parameter_set_id);
      if (decoded_.size() == kKeptFrames) decoded_.pop_front();
      decoded_.push_back(Frame{o.order, {}});
    }
    return counter_.current().decode_index;
  }

  // Atlas frame order count of the current frame.
  int64_t current_order() const { return decoded_.empty() ? 0 : decoded_.back().afoc; }

  // What the co-located tile (same ath_id) kept in each frame of the tile's reference atlas frame
  // list, by reference index; nullptr where that frame or tile is not known. Into `out`, whose
  // memory a caller reading tile after tile keeps.
  void references(const AtlasTileHeader& ath, const AtlasSequenceParameterSet& asps,
                  std::vector<const Tile*>& out) const {
    out.clear();
    const RefListStruct& list = ath.active_ref_list(asps);
    if (decoded_.empty()) return;
    const int64_t current = decoded_.back().afoc;
    const int64_t max_lsb = int64_t{1} << asps.afoc_lsb_bits();
    int64_t previous = current;
    for (uint32_t i = 0; i < list.num_ref_entries && i < list.st_ref_atlas_frame_flag.size(); ++i) {
      const Frame* f = nullptr;
      if (list.st_ref_atlas_frame_flag[i]) {
        const int64_t delta =
            (list.straf_entry_sign_flag[i] ? 1 : -1) * int64_t{list.abs_delta_afoc_st[i]};
        previous -= delta;
        f = find(previous, 0);
      } else {
        f = find(list.afoc_lsb_lt[i], max_lsb);
      }
      const Tile* tile = nullptr;
      if (f) {
        const auto it = f->tiles.find(ath.ath_id);
        if (it != f->tiles.end()) tile = &it->second;
      }
      out.push_back(tile);
    }
  }

  // Keeps what a tile of the current frame leaves for later frames.
  void record(uint32_t tile_id, Tile tile) {
    if (!decoded_.empty()) decoded_.back().tiles[tile_id] = std::move(tile);
  }

 private:
  struct Frame {
    int64_t afoc = 0;
    std::map<uint32_t, Tile> tiles;  // by ath_id
  };

  // The most recent earlier frame whose order count is `afoc` (max_lsb 0) or whose order count
  // modulo max_lsb is `afoc` (a long-term entry, identified by its LSBs).
  const Frame* find(int64_t afoc, int64_t max_lsb) const {
    if (decoded_.empty()) return nullptr;
    // From the frame before the current one back (iterators: a deque's [] divides).
    for (auto it = std::next(decoded_.rbegin()); it != decoded_.rend(); ++it) {
      const int64_t a = it->afoc;
      if (max_lsb ? ((a % max_lsb) + max_lsb) % max_lsb == afoc : a == afoc) return &*it;
    }
    return nullptr;
  }

  FrameOrderCounter counter_;
  std::deque<Frame> decoded_;
};

using AtlasFrameCounter = AtlasFrameList<std::vector<VpccPatch2d>>;

}  // namespace v3c
