// The V-DMC patches of an atlas tile (ISO/IEC 23090-29): patch_information_data (8.3.7.2 of the
// V-DMC test model v14) dispatching by tile type and patch mode to the mesh patch data units.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>

#include "v3c/syntax/atlas/mesh_patch_data_units.hpp"
#include "v3c/syntax/atlas/tile_context.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// One patch of a V-DMC tile; monostate until a patch is read into it.
using VdmcPatch = std::variant<std::monostate, MeshPatchDataUnit, InterMeshPatchDataUnit,
                               MergeMeshPatchDataUnit, SkipMeshPatchDataUnit>;

// The patch modes of V-DMC tiles, by tile type; 14 ends every tile (kPatchModeEnd). Scoped: the
// V-PCC modes share the names with other values.
namespace vdmc_patch_mode {
inline constexpr unsigned I_INTRA = 0;  // I_TILE
inline constexpr unsigned P_SKIP = 0;   // P_TILE
inline constexpr unsigned P_MERGE = 1;
inline constexpr unsigned P_INTER = 2;
inline constexpr unsigned P_INTRA = 3;
inline constexpr unsigned I_INTRA_ATTR = 0;  // I_TILE_ATTR
// P_TILE_ATTR, as the spec's enumeration has them. The test model v14 reads mode 0 of a
// P_TILE_ATTR tile as an intra patch; none of the conformance streams has such a tile.
inline constexpr unsigned P_SKIP_ATTR = 0;
inline constexpr unsigned P_INTRA_ATTR = 1;
inline constexpr unsigned END = 14;  // I_END, P_END, I_END_ATTR, P_END_ATTR
}  // namespace vdmc_patch_mode

// The name of a patch mode in a tile of type `ath_type`; nullptr for a reserved one.
constexpr const char* vdmc_patch_mode_name(unsigned ath_type, unsigned mode) {
  namespace m = vdmc_patch_mode;
  if (mode == m::END) {
    switch (ath_type) {
      case I_TILE:
        return "I_END";
      case P_TILE:
        return "P_END";
      case I_TILE_ATTR:
        return "I_END_ATTR";
      case P_TILE_ATTR:
        return "P_END_ATTR";
      default:
        return nullptr;
    }
  }
  switch (ath_type) {
    case I_TILE:
      return mode == m::I_INTRA ? "I_INTRA" : nullptr;
    case P_TILE:
      switch (mode) {
        case m::P_SKIP:
          return "P_SKIP";
        case m::P_MERGE:
          return "P_MERGE";
        case m::P_INTER:
          return "P_INTER";
        case m::P_INTRA:
          return "P_INTRA";
        default:
          return nullptr;
      }
    case I_TILE_ATTR:
      return mode == m::I_INTRA_ATTR ? "I_INTRA_ATTR" : nullptr;
    case P_TILE_ATTR:
      return mode == m::P_SKIP_ATTR    ? "P_SKIP_ATTR"
             : mode == m::P_INTRA_ATTR ? "P_INTRA_ATTR"
                                       : nullptr;
    default:
      return nullptr;
  }
}

// The spec structure a patch holds.
inline const char* vdmc_patch_kind(const VdmcPatch& patch) {
  return std::visit(
      [](const auto& x) -> const char* {
        using T = std::remove_cvref_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return "no patch data unit";
        } else {
          return T::kStructure;
        }
      },
      patch);
}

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

// patch_information_data(tileID, patchIdx, patchMode) of a V-DMC tile. Skip tiles have no
// patches (atlas_tile_data_unit does not call this for them).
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

}  // namespace v3c
