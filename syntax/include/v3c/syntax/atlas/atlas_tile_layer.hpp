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
Status atlas_tile_data_unit(V& v, D& d, const AtlasTileContext& ctx, VpccTileState& vpcc_state) {
  auto scope = v.scope("atlas_tile_data_unit", "ISO/IEC 23090-5 8.3.7.1");
  if (ctx.ath.is_skip()) return {};
  const bool vdmc = ctx.asps.asps_vdmc_extension_present_flag;
  auto patch = [&](size_t p) -> Status {
    auto s = v.scope(Name("patch_information_data", p), "ISO/IEC 23090-5 8.3.7.2");
    const unsigned mode = d.atdu_patch_mode[p];
    if (vdmc) return vdmc_patch_information_data(v, d.vdmc[p], static_cast<unsigned>(p), mode, ctx);
    return vpcc_patch_information_data(v, d.vpcc[p], static_cast<unsigned>(p), mode, ctx,
                                       vpcc_state);
  };
  if constexpr (V::reading) {
    for (size_t p = 0;; ++p) {
      uint32_t mode = 0;
      TRY(v.ue(Name("atdu_patch_mode", p), mode, patch_mode_names(vdmc, ctx.ath.ath_type)));
      d.atdu_patch_mode.push_back(mode);
      if (mode == kPatchModeEnd) break;
      if (vdmc) {
        TRY(v.append(d.vdmc, "patches"));
      } else {
        TRY(v.append(d.vpcc, "patches"));
      }
      TRY(patch(p));
    }
  } else {
    if (d.atdu_patch_mode.empty() || d.atdu_patch_mode.back() != kPatchModeEnd)
      return v.fail("atlas_tile_data_unit: the patch modes do not end with the end mode");
    for (size_t p = 0; p < d.atdu_patch_mode.size(); ++p) {
      TRY(v.ue(Name("atdu_patch_mode", p), d.atdu_patch_mode[p],
               patch_mode_names(vdmc, ctx.ath.ath_type)));
      if (d.atdu_patch_mode[p] == kPatchModeEnd) break;
      if ((vdmc ? d.vdmc.size() : d.vpcc.size()) <= p) return v.fail("a patch has no data");
      TRY(patch(p));
    }
  }
  return {};
}

// A tile on its own, without reference frames (V-DMC tiles need none).
template <class V, class D>
Status atlas_tile_data_unit(V& v, D& d, const AtlasTileContext& ctx) {
  VpccTileState vpcc_state;
  return atlas_tile_data_unit(v, d, ctx, vpcc_state);
}

template <class V, class L, class FindAsps, class FindAfps>
Status atlas_tile_layer_rbsp(V& v, L& l, unsigned nal_unit_type, FindAsps find_asps,
                             FindAfps find_afps, AtlasFrameCounter& frames) {
  auto scope = v.scope("atlas_tile_layer_rbsp", "ISO/IEC 23090-5 8.3.6.10");
  const AtlasSequenceParameterSet* asps = nullptr;
  const AtlasFrameParameterSet* afps = nullptr;
  TRY(atlas_tile_header(v, l.header, nal_unit_type, find_asps, find_afps, asps, afps));
  v.attribute("atlas_frame_index", frames.frame_of(l.header, nal_unit_type, *asps));
  const AtlasTileContext ctx{*asps, *afps, l.header, nal_unit_type};
  VpccTileState state;
  const bool vpcc = !asps->asps_vdmc_extension_present_flag;
  if (vpcc) frames.references(l.header, *asps, state.references);
  TRY(atlas_tile_data_unit(v, l.data, ctx, state));
  if (vpcc) {
    // A skip tile repeats the patches of its first reference frame.
    if (l.header.is_skip() && !state.references.empty() && state.references[0])
      state.patches = *state.references[0];
    frames.record(l.header.ath_id, std::move(state.patches));
  }
  return v.rbsp_trailing_bits();
}

}  // namespace v3c
