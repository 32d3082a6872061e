// The V-DMC atlas decoding process: atlas NAL units in, decoded atlas frames out, each with its
// tiles and their mesh patches (mesh_patch.hpp). Patches of P tiles predict from the co-located
// tile (same tile index) of the frames of the tile's reference atlas frame list; what they do not
// code comes from the reference patch, the AFPS and the ASPS, in the test model v14's order
// (docs/deviations.md lists where it departs from the standard's text).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <vector>

#include "v3c/decoder/atlas/mesh_patch.hpp"
#include "v3c/syntax/status.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::decoder {

struct DecodedTile {
  uint32_t tile_id = 0;
  uint32_t type = 0;  // ath_type
  uint32_t afps_id = 0;
  uint32_t index = 0;  // tile index: the geometry tiles first, then the attribute tiles
  PatchArea area{0, 0, 0, 0};
  std::vector<MeshPatch> patches;
};

struct DecodedAtlasFrame {
  uint32_t atlas_id = 0;
  uint64_t decode_index = 0;  // in decoding order
  int64_t order = 0;          // AtlasFrmOrderCntVal
  // The frame's index over the whole stream: its order count plus the frames of the coded atlas
  // sequences before (the test model's frame index, which its logs print).
  uint64_t frame_index = 0;
  uint32_t asps_id = 0;
  uint32_t afps_id = 0;
  std::vector<DecodedTile> tiles;  // in decoding order
};

class VdmcAtlasDecoder {
 public:
  explicit VdmcAtlasDecoder(uint32_t atlas_id = 0) : atlas_id_(atlas_id) {}

  // One NAL unit of the atlas sub-bitstream, in decoding order; NAL units that failed to parse are
  // skipped. A tile of a new frame completes the frame before it. Fails, naming the tile, on a
  // tile whose parameter sets are missing or whose patches name a reference that does not exist
  // (the tile is kept with the patches decoded up to there).
  [[nodiscard]] Status decode(const NalUnit& nal);
  // The end of the sub-bitstream: the last frame completes.
  void flush();
  // The next completed frame in decoding order, if any.
  std::optional<DecodedAtlasFrame> pop_frame();

  const AtlasSequenceParameterSet* asps(uint32_t id) const;
  const AtlasFrameParameterSet* afps(uint32_t id) const;

 private:
  [[nodiscard]] Status decode_tile(const AtlasTileLayer& layer, unsigned nal_unit_type);
  void finish_frame();

  uint32_t atlas_id_;
  std::array<std::optional<AtlasSequenceParameterSet>, 16> asps_;
  std::array<std::optional<AtlasFrameParameterSet>, 64> afps_;
  // The quantization parameters of each set, derived when it arrives.
  std::array<DisplacementQuantization, 16> asps_quantization_;
  std::array<DisplacementQuantization, 64> afps_quantization_;
  // The frame being decoded, and the frames kept for reference (by frame index).
  std::optional<DecodedAtlasFrame> current_;
  std::deque<DecodedAtlasFrame> references_;
  std::deque<DecodedAtlasFrame> done_;
  uint64_t frames_ = 0;
  uint32_t last_lsb_ = 0;
  int64_t last_msb_ = 0;
  int64_t last_order_ = 0;
  uint32_t last_asps_ = 0;
  uint64_t sequence_base_ = 0;    // frame index of the current sequence's order count 0
  uint64_t sequence_frames_ = 0;  // frames the current sequence spans (largest order count + 1)
};

}  // namespace v3c::decoder
