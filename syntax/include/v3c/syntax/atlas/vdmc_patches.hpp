// The V-DMC patches of an atlas tile (ISO/IEC 23090-29): patch_information_data (8.3.7.2 of the
// V-DMC test model v14) dispatching by tile type and patch mode to the mesh patch data units.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>

#include "v3c/syntax/atlas/mesh_patch_data_units.hpp"
#include "v3c/syntax/atlas/tile_context.hpp"
#include "v3c/syntax/out_of_line_variant.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// One patch of a V-DMC tile; monostate until a patch is read into it.
using VdmcPatch = OutOfLineVariant<std::monostate, MeshPatchDataUnit, InterMeshPatchDataUnit,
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

// patch_information_data(tileID, patchIdx, patchMode) of a V-DMC tile. Skip tiles have no
// patches (atlas_tile_data_unit does not call this for them).
template <class V, class P>
Status vdmc_patch_information_data(V& v, P& patch, unsigned p, unsigned patch_mode,
                                   const AtlasTileContext& ctx);

}  // namespace v3c
