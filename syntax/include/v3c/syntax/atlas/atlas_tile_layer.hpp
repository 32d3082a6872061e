// atlas_tile_layer_rbsp (ISO/IEC 23090-5 8.3.6.10) and atlas_tile_data_unit (8.3.7.1): the tile
// header, then patches until the end mode, as V-PCC or V-DMC patches by the ASPS extension.
#pragma once

#include <cstdint>
#include <vector>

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

template <class V, class D>
Status atlas_tile_data_unit(V& v, D& d, const AtlasTileContext& ctx) {
  auto scope = v.scope("atlas_tile_data_unit", "ISO/IEC 23090-5 8.3.7.1");
  if (ctx.ath.is_skip()) return {};
  const bool vdmc = ctx.asps.asps_vdmc_extension_present_flag;
  // Patch prediction state within the tile. Reference frames are not tracked yet, so the PLR
  // data of V-PCC inter and merge patches (sized from their reference patch) cannot be read.
  VpccTileState vpcc_state;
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
      TRY(v.ue(Name("atdu_patch_mode", p), mode));
      d.atdu_patch_mode.push_back(mode);
      if (mode == kPatchModeEnd) break;
      if (vdmc) {
        d.vdmc.emplace_back();
      } else {
        d.vpcc.emplace_back();
      }
      TRY(patch(p));
    }
  } else {
    if (d.atdu_patch_mode.empty() || d.atdu_patch_mode.back() != kPatchModeEnd)
      return v.fail("atlas_tile_data_unit: the patch modes do not end with the end mode");
    for (size_t p = 0; p < d.atdu_patch_mode.size(); ++p) {
      TRY(v.ue(Name("atdu_patch_mode", p), d.atdu_patch_mode[p]));
      if (d.atdu_patch_mode[p] == kPatchModeEnd) break;
      if ((vdmc ? d.vdmc.size() : d.vpcc.size()) <= p) return v.fail("a patch has no data");
      TRY(patch(p));
    }
  }
  return {};
}

// Counts atlas frames in decoding order: a tile whose ath_atlas_frm_order_cnt_lsb differs from
// the previous tile's starts a new frame.
struct AtlasFrameCounter {
  uint64_t frames = 0;
  bool any = false;
  uint32_t last_afoc_lsb = 0;

  uint64_t frame_of(uint32_t afoc_lsb) {
    if (!any || afoc_lsb != last_afoc_lsb) ++frames;
    any = true;
    last_afoc_lsb = afoc_lsb;
    return frames - 1;
  }
};

template <class V, class L, class FindAsps, class FindAfps>
Status atlas_tile_layer_rbsp(V& v, L& l, unsigned nal_unit_type, FindAsps find_asps,
                             FindAfps find_afps, AtlasFrameCounter& frames) {
  auto scope = v.scope("atlas_tile_layer_rbsp", "ISO/IEC 23090-5 8.3.6.10");
  const AtlasSequenceParameterSet* asps = nullptr;
  const AtlasFrameParameterSet* afps = nullptr;
  TRY(atlas_tile_header(v, l.header, nal_unit_type, find_asps, find_afps, asps, afps));
  v.attribute("atlas_frame_index", frames.frame_of(l.header.ath_atlas_frm_order_cnt_lsb));
  const AtlasTileContext ctx{*asps, *afps, l.header, nal_unit_type};
  TRY(atlas_tile_data_unit(v, l.data, ctx));
  return v.rbsp_trailing_bits();
}

}  // namespace v3c
