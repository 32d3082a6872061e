// The V-PCC patch data units of an atlas tile (ISO/IEC 23090-5 8.3.7.2 to 8.3.7.8, with the
// point_local_reconstruction_data of 8.3.7.9), and the 2-D placement of each patch in the atlas
// frame as the decoding process derives it (TilePatch2dPosX, TilePatch2dSizeX, ... of 9.2.7).
//
// Inter, merge and skip patches are coded against patches of reference atlas frames. Parsing
// needs those only for point_local_reconstruction_data (its block count is the patch size,
// which such a patch codes as a difference); deriving the placement needs them always. Both come
// through a VpccTileState: one per tile, updated by each patch in order, reading and writing
// alike, and holding the placements of the reference frames' co-located tiles.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "v3c/syntax/atlas/atlas_tile_header.hpp"
#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/atlas/tile_context.hpp"
#include "v3c/syntax/atlas/vpcc_extensions.hpp"
#include "v3c/syntax/out_of_line_variant.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// atdu_patch_mode of I tiles (I_*) and of P tiles (P_*) of V-PCC.
struct VpccPatchMode {
  static constexpr unsigned I_INTRA = 0;
  static constexpr unsigned I_RAW = 1;
  static constexpr unsigned I_EOM = 2;
  static constexpr unsigned I_END = 14;
  static constexpr unsigned P_SKIP = 0;
  static constexpr unsigned P_MERGE = 1;
  static constexpr unsigned P_INTER = 2;
  static constexpr unsigned P_INTRA = 3;
  static constexpr unsigned P_RAW = 4;
  static constexpr unsigned P_EOM = 5;
  static constexpr unsigned P_END = 14;
};

// "I_RAW", "P_MERGE", ...; nullptr for a mode reserved in that tile type.
constexpr const char* vpcc_patch_mode_name(uint64_t ath_type, uint64_t mode) {
  constexpr std::array<const char*, 3> i_modes{"I_INTRA", "I_RAW", "I_EOM"};
  constexpr std::array<const char*, 6> p_modes{"P_SKIP",  "P_MERGE", "P_INTER",
                                               "P_INTRA", "P_RAW",   "P_EOM"};
  if (mode == 14) return ath_type == I_TILE ? "I_END" : "P_END";
  if (ath_type == I_TILE) return mode < i_modes.size() ? i_modes[mode] : nullptr;
  if (ath_type == P_TILE) return mode < p_modes.size() ? p_modes[mode] : nullptr;
  return nullptr;
}

struct PatchDataUnit {
  uint32_t pdu_2d_pos_x = 0;
  uint32_t pdu_2d_pos_y = 0;
  uint32_t pdu_2d_size_x_minus1 = 0;
  uint32_t pdu_2d_size_y_minus1 = 0;
  uint32_t pdu_3d_offset_u = 0;
  uint32_t pdu_3d_offset_v = 0;
  uint32_t pdu_3d_offset_d = 0;
  uint32_t pdu_3d_range_d = 0;
  uint8_t pdu_projection_id = 0;
  uint8_t pdu_orientation_index = 0;
  bool pdu_lod_enabled_flag = false;
  uint16_t pdu_lod_scale_x_minus1 = 0;
  uint16_t pdu_lod_scale_y_idc = 0;
  std::vector<PlrMapData> plrd;  // point_local_reconstruction_data by map; empty without PLR
};

struct InterPatchDataUnit {
  uint8_t ipdu_ref_index = 0;
  int32_t ipdu_patch_index = 0;
  int32_t ipdu_2d_pos_x = 0;
  int32_t ipdu_2d_pos_y = 0;
  int32_t ipdu_2d_delta_size_x = 0;
  int32_t ipdu_2d_delta_size_y = 0;
  int32_t ipdu_3d_offset_u = 0;
  int32_t ipdu_3d_offset_v = 0;
  int32_t ipdu_3d_offset_d = 0;
  int32_t ipdu_3d_range_d = 0;
  std::vector<PlrMapData> plrd;
};

struct MergePatchDataUnit {
  uint8_t mpdu_ref_index = 0;
  bool mpdu_override_2d_params_flag = false;
  bool mpdu_override_3d_params_flag = false;
  bool mpdu_override_plr_flag = false;
  int32_t mpdu_2d_pos_x = 0;
  int32_t mpdu_2d_pos_y = 0;
  int32_t mpdu_2d_delta_size_x = 0;
  int32_t mpdu_2d_delta_size_y = 0;
  int32_t mpdu_3d_offset_u = 0;
  int32_t mpdu_3d_offset_v = 0;
  int32_t mpdu_3d_offset_d = 0;
  int32_t mpdu_3d_range_d = 0;
  std::vector<PlrMapData> plrd;
};

struct SkipPatchDataUnit {};

struct RawPatchDataUnit {
  bool rpdu_patch_in_auxiliary_video_flag = false;
  uint32_t rpdu_2d_pos_x = 0;
  uint32_t rpdu_2d_pos_y = 0;
  uint32_t rpdu_2d_size_x_minus1 = 0;
  uint32_t rpdu_2d_size_y_minus1 = 0;
  uint32_t rpdu_3d_offset_u = 0;
  uint32_t rpdu_3d_offset_v = 0;
  uint32_t rpdu_3d_offset_d = 0;
  uint32_t rpdu_points_minus1 = 0;
};

// epdu_associated_patch_idx[i] and epdu_points[i].
struct EomPatchAssociation {
  uint32_t epdu_associated_patch_idx = 0;
  uint32_t epdu_points = 0;
};

struct EomPatchDataUnit {
  bool epdu_patch_in_auxiliary_video_flag = false;
  uint32_t epdu_2d_pos_x = 0;
  uint32_t epdu_2d_pos_y = 0;
  uint32_t epdu_2d_size_x_minus1 = 0;
  uint32_t epdu_2d_size_y_minus1 = 0;
  uint32_t epdu_patch_count_minus1 = 0;
  std::vector<EomPatchAssociation> associations;  // [i], epdu_patch_count_minus1 + 1 of them
};

// One patch: reading makes the alternative its patch mode names; monostate before that.
using VpccPatch =
    OutOfLineVariant<std::monostate, PatchDataUnit, InterPatchDataUnit, MergePatchDataUnit,
                     SkipPatchDataUnit, RawPatchDataUnit, EomPatchDataUnit>;

// The syntax structure of each alternative of VpccPatch, by index.
constexpr const char* vpcc_patch_structure_name(size_t index) {
  constexpr std::array<const char*, 7> names{"no patch data unit",    "patch_data_unit",
                                             "inter_patch_data_unit", "merge_patch_data_unit",
                                             "skip_patch_data_unit",  "raw_patch_data_unit",
                                             "eom_patch_data_unit"};
  return index < names.size() ? names[index] : "?";
}

// The placement of a patch in the atlas frame, in atlas samples: TilePatch2dPosX/Y, and
// TilePatch2dSizeX/Y in the patch's own axes, which pdu_orientation_index may transpose in the
// atlas (atlas_size_x() and atlas_size_y() give its extent there). `known` is false when the
// placement depends on a reference patch that was not given.
struct VpccPatch2d {
  int64_t pos_x = 0;
  int64_t pos_y = 0;
  int64_t size_x = 0;
  int64_t size_y = 0;
  uint8_t orientation = 0;  // pdu_orientation_index, inherited by predicted patches
  bool known = false;
  bool in_auxiliary_video = false;  // a raw or EOM patch placed in the auxiliary video instead

  // FPO_SWAP, FPO_ROT90, FPO_ROT270 and FPO_MROT90 exchange the patch's width and height.
  bool transposed() const {
    return orientation == 1 || orientation == 2 || orientation == 4 || orientation == 6;
  }
  int64_t atlas_size_x() const { return transposed() ? size_y : size_x; }
  int64_t atlas_size_y() const { return transposed() ? size_x : size_y; }
};

// What the patches of one tile need beyond the tile header and the parameter sets.
struct VpccTileState {
  // The placements of the patches of the co-located tile in each reference atlas frame, by
  // reference index (the order of the tile's reference atlas frame list); nullptr or missing:
  // that frame is not known.
  std::vector<const std::vector<VpccPatch2d>*> references;
  int64_t pred_patch_idx = 0;        // PredPatchIdx
  std::vector<VpccPatch2d> patches;  // the tile's patches so far, by patch index
  bool record = true;                // keep `patches` (a caller that needs none clears it)

  void add(const VpccPatch2d& r) {
    if (record) patches.push_back(r);
  }

  const VpccPatch2d* reference(unsigned ref_index, int64_t patch_index) const {
    if (ref_index >= references.size() || !references[ref_index] || patch_index < 0) return nullptr;
    const auto& ref = *references[ref_index];
    return static_cast<uint64_t>(patch_index) < ref.size() ? &ref[static_cast<size_t>(patch_index)]
                                                           : nullptr;
  }
};

// PatchPackingBlockSize.
inline int64_t vpcc_patch_packing_block_size(const AtlasTileContext& ctx) {
  return int64_t{1} << ctx.asps.asps_log2_patch_packing_block_size;
}

// BlockCnt( xSize, ySize ): the patch packing blocks a patch of that size covers.
inline uint64_t vpcc_block_count(const VpccPatch2d& r, const AtlasTileContext& ctx) {
  const int64_t b = vpcc_patch_packing_block_size(ctx);
  if (r.size_x <= 0 || r.size_y <= 0) return 0;
  const auto x = static_cast<uint64_t>((r.size_x + b - 1) / b);
  const auto y = static_cast<uint64_t>((r.size_y + b - 1) / b);
  // Saturates: a count that large is refused by the resize of plr_data anyway.
  if (x > UINT32_MAX || y > UINT32_MAX) return UINT64_MAX;
  return x * y;
}

// NumRefIdxActive of the tile.
inline unsigned vpcc_num_ref_idx_active(const AtlasTileContext& ctx) {
  const AtlasTileHeader& ath = ctx.ath;
  if (ath.ath_type != P_TILE && ath.ath_type != SKIP_TILE) return 0;
  if (ath.ath_num_ref_idx_active_override_flag) return ath.ath_num_ref_idx_active_minus1 + 1;
  const uint32_t entries = ath.active_ref_list(ctx.asps).num_ref_entries;
  const uint32_t fallback = ctx.afps.afps_num_ref_idx_default_active_minus1 + 1;
  return entries < fallback ? entries : fallback;
}

// AuxTileHeight[ TileIDToIndex[ ath_id ] ] > 0: the tile has rows in the auxiliary video.
inline bool vpcc_tile_has_auxiliary_video(const AtlasTileContext& ctx) {
  const TileLayout& t = ctx.afps.tiles;
  for (size_t i = 0; i < t.tile_id.size() && i < t.auxiliary_video_tile_row_height.size(); ++i)
    if (t.tile_id[i] == ctx.ath.ath_id) return t.auxiliary_video_tile_row_height[i] > 0;
  return false;
}

// The bits of rpdu_3d_offset_u, _v, _d: ath_raw_3d_offset_axis_bit_count_minus1 + 1, that
// element inferred, when not coded, as Max(0, asps_geometry_3d_bit_depth_minus1 -
// asps_geometry_2d_bit_depth_minus1) - 1.
inline unsigned vpcc_raw_3d_offset_bits(const AtlasTileContext& ctx) {
  if (ctx.afps.afps_raw_3d_offset_bit_count_explicit_mode_flag)
    return ctx.ath.ath_raw_3d_offset_axis_bit_count_minus1 + 1;
  const int d3 = ctx.asps.asps_geometry_3d_bit_depth_minus1;
  const int d2 = ctx.asps.asps_geometry_2d_bit_depth_minus1;
  return d3 > d2 ? static_cast<unsigned>(d3 - d2) : 0u;
}

// The placement of each kind of patch. Inter, merge and skip patches take it from a reference
// patch and move PredPatchIdx as the V-PCC test model does.
inline VpccPatch2d vpcc_patch_2d(const PatchDataUnit& u, const AtlasTileContext& ctx) {
  const int64_t b = vpcc_patch_packing_block_size(ctx);
  VpccPatch2d r;
  r.pos_x = int64_t{u.pdu_2d_pos_x} * b;
  r.pos_y = int64_t{u.pdu_2d_pos_y} * b;
  r.size_x = (int64_t{u.pdu_2d_size_x_minus1} + 1) << ctx.ath.ath_patch_size_x_info_quantizer;
  r.size_y = (int64_t{u.pdu_2d_size_y_minus1} + 1) << ctx.ath.ath_patch_size_y_info_quantizer;
  r.orientation = u.pdu_orientation_index;
  r.known = true;
  return r;
}

inline VpccPatch2d vpcc_patch_2d(const InterPatchDataUnit& u, const AtlasTileContext& ctx,
                                 VpccTileState& s) {
  const int64_t ref_patch_idx = s.pred_patch_idx + u.ipdu_patch_index;  // RefPatchIdx
  s.pred_patch_idx = ref_patch_idx + 1;
  const VpccPatch2d* ref = s.reference(u.ipdu_ref_index, ref_patch_idx);
  if (!ref || !ref->known) return {};
  const int64_t b = vpcc_patch_packing_block_size(ctx);
  VpccPatch2d r = *ref;
  r.pos_x += int64_t{u.ipdu_2d_pos_x} * b;
  r.pos_y += int64_t{u.ipdu_2d_pos_y} * b;
  r.size_x +=
      int64_t{u.ipdu_2d_delta_size_x} * (int64_t{1} << ctx.ath.ath_patch_size_x_info_quantizer);
  r.size_y +=
      int64_t{u.ipdu_2d_delta_size_y} * (int64_t{1} << ctx.ath.ath_patch_size_y_info_quantizer);
  return r;
}

inline VpccPatch2d vpcc_patch_2d(const MergePatchDataUnit& u, unsigned p,
                                 const AtlasTileContext& ctx, VpccTileState& s) {
  s.pred_patch_idx = p;
  const VpccPatch2d* ref = s.reference(u.mpdu_ref_index, p);
  if (!ref || !ref->known) return {};
  VpccPatch2d r = *ref;
  if (u.mpdu_override_2d_params_flag) {
    const int64_t b = vpcc_patch_packing_block_size(ctx);
    r.pos_x += int64_t{u.mpdu_2d_pos_x} * b;
    r.pos_y += int64_t{u.mpdu_2d_pos_y} * b;
    r.size_x +=
        int64_t{u.mpdu_2d_delta_size_x} * (int64_t{1} << ctx.ath.ath_patch_size_x_info_quantizer);
    r.size_y +=
        int64_t{u.mpdu_2d_delta_size_y} * (int64_t{1} << ctx.ath.ath_patch_size_y_info_quantizer);
  }
  return r;
}

inline VpccPatch2d vpcc_patch_2d(const SkipPatchDataUnit&, unsigned p, VpccTileState& s) {
  s.pred_patch_idx += p;
  const VpccPatch2d* ref = s.reference(0, p);
  return ref ? *ref : VpccPatch2d{};
}

// Raw and EOM patches are placed in whole patch packing blocks.
inline VpccPatch2d vpcc_block_patch_2d(uint32_t pos_x, uint32_t pos_y, uint32_t size_x_minus1,
                                       uint32_t size_y_minus1, bool in_auxiliary_video,
                                       const AtlasTileContext& ctx) {
  const int64_t b = vpcc_patch_packing_block_size(ctx);
  VpccPatch2d r;
  r.pos_x = int64_t{pos_x} * b;
  r.pos_y = int64_t{pos_y} * b;
  r.size_x = (int64_t{size_x_minus1} + 1) * b;
  r.size_y = (int64_t{size_y_minus1} + 1) * b;
  r.known = true;
  r.in_auxiliary_video = in_auxiliary_video;
  return r;
}

// Derives the placement of patch p, the next patch of the tile, from its parsed data unit, and
// adds it to the state: for a caller that has the patches but did not visit them with the state.
inline VpccPatch2d vpcc_derive_patch_2d(VpccTileState& s, const VpccPatch& patch, unsigned p,
                                        const AtlasTileContext& ctx) {
  VpccPatch2d r;
  if (const auto* pdu = std::get_if<PatchDataUnit>(&patch)) {
    r = vpcc_patch_2d(*pdu, ctx);
  } else if (const auto* ipdu = std::get_if<InterPatchDataUnit>(&patch)) {
    r = vpcc_patch_2d(*ipdu, ctx, s);
  } else if (const auto* mpdu = std::get_if<MergePatchDataUnit>(&patch)) {
    r = vpcc_patch_2d(*mpdu, p, ctx, s);
  } else if (const auto* spdu = std::get_if<SkipPatchDataUnit>(&patch)) {
    r = vpcc_patch_2d(*spdu, p, s);
  } else if (const auto* rpdu = std::get_if<RawPatchDataUnit>(&patch)) {
    r = vpcc_block_patch_2d(rpdu->rpdu_2d_pos_x, rpdu->rpdu_2d_pos_y, rpdu->rpdu_2d_size_x_minus1,
                            rpdu->rpdu_2d_size_y_minus1, rpdu->rpdu_patch_in_auxiliary_video_flag,
                            ctx);
  } else if (const auto* epdu = std::get_if<EomPatchDataUnit>(&patch)) {
    r = vpcc_block_patch_2d(epdu->epdu_2d_pos_x, epdu->epdu_2d_pos_y, epdu->epdu_2d_size_x_minus1,
                            epdu->epdu_2d_size_y_minus1, epdu->epdu_patch_in_auxiliary_video_flag,
                            ctx);
  }
  s.add(r);
  return r;
}

template <class V, class U>
Status patch_data_unit(V& v, U& u, const AtlasTileContext& ctx, VpccTileState& s);

template <class V, class U>
Status inter_patch_data_unit(V& v, U& u, const AtlasTileContext& ctx, VpccTileState& s);

template <class V, class U>
Status eom_patch_data_unit(V& v, U& u, const AtlasTileContext& ctx, VpccTileState& s);

// patch_information_data( tileID, patchIdx, patchMode ) (ISO/IEC 23090-5 8.3.7.2), within the
// scope the tile data unit opened. `s` is the tile's state: patches visit it in order.
template <class V, class P>
Status vpcc_patch_information_data(V& v, P& patch, unsigned p, unsigned patch_mode,
                                   const AtlasTileContext& ctx, VpccTileState& s);

// The form atlas_tile_data_unit calls today: a state of its own for this one patch, so no
// reference frames and no earlier patches. Everything parses except the
// point_local_reconstruction_data of inter and merge patches, which fails clearly.
template <class V, class P>
Status vpcc_patch_information_data(V& v, P& patch, unsigned p, unsigned patch_mode,
                                   const AtlasTileContext& ctx);

}  // namespace v3c
