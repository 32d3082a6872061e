// The descriptors of atlas_tile_layer.hpp and their instantiations.
#include "v3c/syntax/atlas/atlas_tile_layer.hpp"

namespace v3c {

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

template <class V, class D>
Status atlas_tile_data_unit(V& v, D& d, const AtlasTileContext& ctx) {
  VpccTileState vpcc_state;
  return atlas_tile_data_unit(v, d, ctx, vpcc_state);
}

template <class V, class L>
Status atlas_tile_layer_rbsp(V& v, L& l, unsigned nal_unit_type,
                             ParameterSetLookup<AtlasSequenceParameterSet> find_asps,
                             ParameterSetLookup<AtlasFrameParameterSet> find_afps,
                             AtlasFrameCounter& frames) {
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

template Status atlas_tile_data_unit(Measurer&, const AtlasTileDataUnit&, const AtlasTileContext&);
template Status atlas_tile_data_unit(Measurer&, const AtlasTileDataUnit&, const AtlasTileContext&,
                                     VpccTileState&);
template Status atlas_tile_data_unit(Reader&, AtlasTileDataUnit&, const AtlasTileContext&);
template Status atlas_tile_data_unit(Reader&, AtlasTileDataUnit&, const AtlasTileContext&,
                                     VpccTileState&);
template Status atlas_tile_data_unit(Writer&, AtlasTileDataUnit&, const AtlasTileContext&,
                                     VpccTileState&);
template Status atlas_tile_data_unit(Writer&, const AtlasTileDataUnit&, const AtlasTileContext&);
template Status atlas_tile_data_unit(Writer&, const AtlasTileDataUnit&, const AtlasTileContext&,
                                     VpccTileState&);
template Status atlas_tile_layer_rbsp(
    Reader&, AtlasTileLayer&, unsigned int, ParameterSetLookup<AtlasSequenceParameterSet>,
    ParameterSetLookup<AtlasFrameParameterSet>,
    AtlasFrameList<std::vector<VpccPatch2d, std::allocator<VpccPatch2d> > >&);
template Status atlas_tile_layer_rbsp(
    Writer&, AtlasTileLayer&, unsigned int, ParameterSetLookup<AtlasSequenceParameterSet>,
    ParameterSetLookup<AtlasFrameParameterSet>,
    AtlasFrameList<std::vector<VpccPatch2d, std::allocator<VpccPatch2d> > >&);
template Status atlas_tile_layer_rbsp(
    Writer&, const AtlasTileLayer&, unsigned int, ParameterSetLookup<AtlasSequenceParameterSet>,
    ParameterSetLookup<AtlasFrameParameterSet>,
    AtlasFrameList<std::vector<VpccPatch2d, std::allocator<VpccPatch2d> > >&);

}  // namespace v3c
