// The descriptors of vdmc_patches.hpp and their instantiations.
#include "v3c/syntax/atlas/vdmc_patches.hpp"

#include "out_of_line_variant_members.hpp"

namespace v3c {

// Visits alternative T of a patch with `visit`: made when reading, looked up when writing (a
// failure naming both kinds when the patch holds another one).
template <class T, class V, class P, class F>
Status vdmc_patch_alternative(V& v, P& patch, unsigned p, unsigned patch_mode,
                              const AtlasTileContext& ctx, F visit) {
  if constexpr (V::reading) {
    return visit(patch.template emplace<T>());
  } else {
    const T* t = std::get_if<T>(&patch);
    if (!t)
      return v.fail("patch " + std::to_string(p) + " of a " +
                    atlas_tile_type_name(ctx.ath.ath_type) + " tile has atdu_patch_mode " +
                    std::to_string(patch_mode) + " (" +
                    vdmc_patch_mode_name(ctx.ath.ath_type, patch_mode) + "), which needs a " +
                    T::kStructure + ", but the structure holds " + vdmc_patch_kind(patch));
    return visit(*t);
  }
}

template <class V, class P>
Status vdmc_patch_information_data(V& v, P& patch, unsigned p, unsigned patch_mode,
                                   const AtlasTileContext& ctx) {
  namespace m = vdmc_patch_mode;
  const unsigned type = ctx.ath.ath_type;
  const auto intra = [&](auto& mdu) { return mesh_patch_data_unit(v, mdu, ctx); };
  const auto inter = [&](auto& imdu) { return inter_mesh_patch_data_unit(v, imdu, ctx); };
  const auto merge = [&](auto& mmdu) { return merge_mesh_patch_data_unit(v, mmdu, ctx); };
  const auto skip = [&](auto& smdu) { return skip_mesh_patch_data_unit(v, smdu); };
  using Intra = MeshPatchDataUnit;
  using Inter = InterMeshPatchDataUnit;
  using Merge = MergeMeshPatchDataUnit;
  using Skip = SkipMeshPatchDataUnit;
  if (type == I_TILE && patch_mode == m::I_INTRA)
    return vdmc_patch_alternative<Intra>(v, patch, p, patch_mode, ctx, intra);
  if (type == P_TILE) {
    switch (patch_mode) {
      case m::P_SKIP:
        return vdmc_patch_alternative<Skip>(v, patch, p, patch_mode, ctx, skip);
      case m::P_MERGE:
        return vdmc_patch_alternative<Merge>(v, patch, p, patch_mode, ctx, merge);
      case m::P_INTER:
        return vdmc_patch_alternative<Inter>(v, patch, p, patch_mode, ctx, inter);
      case m::P_INTRA:
        return vdmc_patch_alternative<Intra>(v, patch, p, patch_mode, ctx, intra);
      default:
        break;
    }
  }
  if (type == I_TILE_ATTR && patch_mode == m::I_INTRA_ATTR)
    return vdmc_patch_alternative<Intra>(v, patch, p, patch_mode, ctx, intra);
  if (type == P_TILE_ATTR && patch_mode == m::P_SKIP_ATTR)
    return vdmc_patch_alternative<Skip>(v, patch, p, patch_mode, ctx, skip);
  if (type == P_TILE_ATTR && patch_mode == m::P_INTRA_ATTR)
    return vdmc_patch_alternative<Intra>(v, patch, p, patch_mode, ctx, intra);
  const char* tile = atlas_tile_type_name(type);
  return v.fail("atdu_patch_mode " + std::to_string(patch_mode) + " of patch " + std::to_string(p) +
                " is reserved in a " +
                (tile ? std::string(tile) : "reserved (ath_type " + std::to_string(type) + ")") +
                " tile");
}

template Status vdmc_patch_information_data(Measurer&, const VdmcPatch&, unsigned int, unsigned int,
                                            const AtlasTileContext&);
template Status vdmc_patch_information_data(Reader&, VdmcPatch&, unsigned int, unsigned int,
                                            const AtlasTileContext&);
template Status vdmc_patch_information_data(Writer&, VdmcPatch&, unsigned int, unsigned int,
                                            const AtlasTileContext&);
template Status vdmc_patch_information_data(Writer&, const VdmcPatch&, unsigned int, unsigned int,
                                            const AtlasTileContext&);

// The members of VdmcPatch, compiled here only (out_of_line_variant.hpp).
template class OutOfLineVariant<std::monostate, MeshPatchDataUnit, InterMeshPatchDataUnit,
                                MergeMeshPatchDataUnit, SkipMeshPatchDataUnit>;

}  // namespace v3c
