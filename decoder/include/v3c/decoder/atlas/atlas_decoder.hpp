// The atlas decoding process: atlas NAL units in, decoded atlas frames out, each with its tiles
// and their patches. Patches of P tiles predict from the co-located tile (the tile of the same
// tile id) of the frames of the tile's reference atlas frame list.
//
// V-DMC atlases (ISO/IEC 23090-29) give mesh patches (mesh_patch.hpp): what a patch does not code
// comes from the reference patch, the AFPS and the ASPS, in the test model v14's order
// (docs/deviations.md lists where it departs from the standard's text). V-PCC atlases
// (ISO/IEC 23090-5 9.2.7) give each patch's 2D placement.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "v3c/decoder/atlas/mesh_patch.hpp"
#include "v3c/syntax/atlas/atlas_tile_layer.hpp"
#include "v3c/syntax/sei/sei.hpp"
#include "v3c/syntax/status.hpp"
#include "v3c/syntax/v3c/frame_order.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::decoder {

// Where a patch comes from: coded new (ref_index -1), or predicted from patch ref_patch of the
// co-located tile of the frame at reference index ref_index: ref_order is that frame's order count
// and ref_decode_index its decode_index, ref_order -1 when the frame or the patch is not known.
struct PatchOrigin {
  int32_t ref_index = -1;
  int64_t ref_patch = -1;
  int64_t ref_order = -1;
  uint64_t ref_decode_index = 0;
};

struct DecodedTile {
  uint32_t tile_id = 0;
  uint32_t type = 0;  // ath_type
  uint32_t afps_id = 0;
  std::shared_ptr<const AtlasFrameParameterSet> afps;  // as it was when the tile was decoded
  // Tile index: the geometry tiles first, then the attribute tiles; kUnknownTile for a tile id
  // that is not in the AFPS's layout (its area is then unknown).
  static constexpr uint32_t kUnknownTile = UINT32_MAX;
  uint32_t index = 0;
  bool attribute = false;  // a V-DMC attribute tile (its area: in attribute 0's frame)
  std::optional<PatchArea> area;
  std::vector<uint32_t> patch_modes;      // atdu_patch_mode per patch (none in skip tiles)
  std::vector<PatchOrigin> origins;       // per patch
  std::vector<MeshPatch> patches;         // V-DMC
  std::vector<VpccPatch2d> vpcc_patches;  // V-PCC
  // V-PCC: the tile's syntax as coded (its header and patch data units; not with placement_only).
  std::shared_ptr<const AtlasTileLayer> vpcc_layer;
  size_t patch_count() const { return origins.size(); }
};

struct DecodedAtlasFrame {
  uint32_t atlas_id = 0;
  uint64_t decode_index = 0;  // in decoding order
  int64_t order = 0;          // AtlasFrmOrderCntVal
  // The frame's index over the whole stream: its order count plus the frames of the coded atlas
  // sequences before (the test model's frame index, which its logs print).
  uint64_t frame_index = 0;
  unsigned nal_unit_type = 0;  // of its first tile
  uint32_t asps_id = 0;
  uint32_t afps_id = 0;
  // The parameter sets active at its first tile, as they were then (a set re-sent later with
  // other values does not change them).
  std::shared_ptr<const AtlasSequenceParameterSet> asps;
  std::shared_ptr<const AtlasFrameParameterSet> afps;
  std::vector<DecodedTile> tiles;  // in decoding order
  // Its SEI messages: of the prefix SEI NAL units before its first tile (since the frame before)
  // and the suffix ones after its tiles, in decoding order.
  std::vector<SeiMessage> sei;
  // The zippering SEI message in force: the frame's first, or the last persistent one of an
  // earlier frame in decoding order (`zippering_persisted`).
  std::optional<Zippering> zippering;
  bool zippering_persisted = false;
};

class AtlasDecoder {
 public:
  struct Options {
    // Only what places the patches (the patch tracker of `stats`): mesh patches get their
    // submesh id, displacement id, LoD index and areas, none of the reconstruction parameters.
    bool placement_only = false;
  };
  explicit AtlasDecoder(uint32_t atlas_id = 0) : AtlasDecoder(atlas_id, Options{}) {}
  AtlasDecoder(uint32_t atlas_id, Options options) : atlas_id_(atlas_id), options_(options) {}
  AtlasDecoder(const AtlasDecoder&) = delete;
  AtlasDecoder& operator=(const AtlasDecoder&) = delete;

  // One NAL unit of the atlas sub-bitstream, in decoding order; NAL units that failed to parse are
  // skipped. A tile of a new frame completes the frame before it. Fails, naming the tile, on a
  // tile whose parameter sets are missing or whose patches name a reference that does not exist
  // (the tile is kept with the patches decoded up to there).
  [[nodiscard]] Status decode(const NalUnit& nal);
  // The end of the sub-bitstream: the last frame completes.
  void flush();
  // The next completed frame in decoding order, if any. The decoder keeps the frames it still
  // needs for reference, shared with the caller.
  std::shared_ptr<const DecodedAtlasFrame> pop_frame();

  const AtlasSequenceParameterSet* asps(uint32_t id) const;
  const AtlasFrameParameterSet* afps(uint32_t id) const;

 private:
  [[nodiscard]] Status decode_tile(const AtlasTileLayer& layer, unsigned nal_unit_type);
  void finish_frame();

  uint32_t atlas_id_;
  Options options_;
  std::array<std::shared_ptr<const AtlasSequenceParameterSet>, 16> asps_;
  std::array<std::shared_ptr<const AtlasFrameParameterSet>, 64> afps_;
  // The quantization parameters of each set, derived when it arrives.
  std::array<DisplacementQuantization, 16> asps_quantization_;
  std::array<DisplacementQuantization, 64> afps_quantization_;
  // The tile rectangles of each AFPS's layouts, made when a tile first needs them.
  struct TileLayouts {
    std::vector<TileLayout::Rect> geometry, attribute;
    std::vector<std::pair<uint32_t, size_t>> geometry_ids, attribute_ids;  // (tile id, index)
  };
  const TileLayouts& layouts(uint32_t afps_id, const AtlasFrameParameterSet& afps,
                             const AtlasSequenceParameterSet& asps);
  std::array<std::optional<TileLayouts>, 64> layouts_;
  // The frame being decoded, the frames kept for reference, the frames completed.
  std::shared_ptr<DecodedAtlasFrame> current_;
  std::vector<SeiMessage> prefix_sei_;  // for the next frame
  std::optional<Zippering> persistent_zippering_;
  std::deque<std::shared_ptr<const DecodedAtlasFrame>> references_;
  std::deque<std::shared_ptr<const DecodedAtlasFrame>> done_;
  FrameOrderCounter order_;
};

}  // namespace v3c::decoder
