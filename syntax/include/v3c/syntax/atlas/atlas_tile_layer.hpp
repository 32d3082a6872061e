// atlas_tile_layer_rbsp (ISO/IEC 23090-5 8.3.6.10) and atlas_tile_data_unit (8.3.7.1): the tile
// header, then patches until the end mode, as V-PCC or V-DMC patches by the ASPS extension.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/atlas_frames.hpp"
#include "v3c/syntax/atlas/atlas_tile_header.hpp"
#include "v3c/syntax/atlas/tile_context.hpp"
#include "v3c/syntax/atlas/vdmc_patches.hpp"
#include "v3c/syntax/atlas/vpcc_patches.hpp"
#include "v3c/syntax/parameter_set_lookup.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

constexpr uint32_t kPatchModeEnd = 14;  // I_END, P_END, I_END_ATTR, P_END_ATTR

struct AtlasTileDataUnit {
  std::vector<uint32_t> atdu_patch_mode;  // the last one is the end mode
  std::vector<VdmcPatch> vdmc;            // by patch index, V-DMC tiles
  std::vector<VpccPatch> vpcc;            // by patch index, V-PCC tiles
  size_t patch_count() const { return atdu_patch_mode.empty() ? 0 : atdu_patch_mode.size() - 1; }
};

struct AtlasTileLayer {
  AtlasTileHeader header;
  AtlasTileDataUnit data;
};

namespace detail {
template <bool Vdmc, unsigned TileType>
const char* patch_mode_name_in(uint64_t mode) {
  if constexpr (Vdmc)
    return mode > 14 ? nullptr : vdmc_patch_mode_name(TileType, static_cast<unsigned>(mode));
  return vpcc_patch_mode_name(TileType, mode);
}
}  // namespace detail

// The names of atdu_patch_mode in a tile of type `ath_type` (they depend on it, and on whether
// the atlas is V-DMC's).
inline NameFn patch_mode_names(bool vdmc, uint32_t ath_type) {
  switch (ath_type) {
    case I_TILE:
      return vdmc ? detail::patch_mode_name_in<true, I_TILE>
                  : detail::patch_mode_name_in<false, I_TILE>;
    case P_TILE:
      return vdmc ? detail::patch_mode_name_in<true, P_TILE>
                  : detail::patch_mode_name_in<false, P_TILE>;
    case I_TILE_ATTR:
      return vdmc ? detail::patch_mode_name_in<true, I_TILE_ATTR> : nullptr;
    case P_TILE_ATTR:
      return vdmc ? detail::patch_mode_name_in<true, P_TILE_ATTR> : nullptr;
    default:
      return nullptr;
  }
}

// `vpcc_state` holds the placements of the reference frames' co-located tiles and receives those
// of this tile's V-PCC patches.
template <class V, class D>
Status atlas_tile_data_unit(V& v, D& d, const AtlasTileContext& ctx, VpccTileState& vpcc_state);

// A tile on its own, without reference frames (V-DMC tiles need none).
template <class V, class D>
Status atlas_tile_data_unit(V& v, D& d, const AtlasTileContext& ctx);

template <class V, class L>
Status atlas_tile_layer_rbsp(V& v, L& l, unsigned nal_unit_type,
                             ParameterSetLookup<AtlasSequenceParameterSet> find_asps,
                             ParameterSetLookup<AtlasFrameParameterSet> find_afps,
                             AtlasFrameCounter& frames);

}  // namespace v3c
