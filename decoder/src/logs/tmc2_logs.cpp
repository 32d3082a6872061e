#include "v3c/decoder/logs/tmc2_logs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>
#include <variant>

#include "little_endian.hpp"
#include "v3c/decoder/md5.hpp"

namespace v3c::decoder {
namespace {

// TMC2's PatchParams of one patch (PccLibCommon PCCCodec.h), as its decoder fills them.
struct Tmc2Patch {
  enum Type : uint8_t { projected = 0, raw = 1, eom = 2 } type = projected;
  uint64_t pos_x = 0, pos_y = 0, size_x = 0, size_y = 0;  // in packing blocks (projected)
  uint64_t offset_u = 0, offset_v = 0, offset_d = 0, range_d = 0;
  uint8_t projection = 0, orientation = 0;
  uint64_t lod_x = 1, lod_y = 1;
  bool in_auxiliary_video = false;
  uint64_t raw_points = 0;
  std::vector<uint32_t> eom_points;
  int64_t index = 0;  // in the tile's patch data units
};

std::vector<Tmc2Patch> tmc2_patches(const DecodedTile& tile, const AtlasSequenceParameterSet& asps,
                                    const AtlasFrameParameterSet& afps) {
  std::vector<Tmc2Patch> out;
  const AtlasTileLayer& layer = *tile.vpcc_layer;
  const AtlasTileHeader& ath = layer.header;
  const uint64_t block = uint64_t{1} << asps.asps_log2_patch_packing_block_size;
  const uint64_t min_d = uint64_t{1} << ath.ath_pos_min_d_quantizer;
  for (size_t p = 0; p < layer.data.vpcc.size(); ++p) {
    const VpccPatch& patch = layer.data.vpcc[p];
    Tmc2Patch t;
    t.index = static_cast<int64_t>(p);
    if (const auto* pdu = std::get_if<PatchDataUnit>(&patch)) {
      t.pos_x = pdu->pdu_2d_pos_x;
      t.pos_y = pdu->pdu_2d_pos_y;
      t.size_x = uint64_t{pdu->pdu_2d_size_x_minus1} + 1;
      t.size_y = uint64_t{pdu->pdu_2d_size_y_minus1} + 1;
      if (asps.asps_patch_size_quantizer_present_flag) {
        t.size_x = ((t.size_x << ath.ath_patch_size_x_info_quantizer) + block - 1) / block;
        t.size_y = ((t.size_y << ath.ath_patch_size_y_info_quantizer) + block - 1) / block;
      }
      t.offset_u = pdu->pdu_3d_offset_u;
      t.offset_v = pdu->pdu_3d_offset_v;
      t.offset_d = pdu->pdu_3d_offset_d * min_d;
      // TMC2 scales the range by pos_min_d_quantizer, not pos_delta_max_d_quantizer.
      const uint64_t size_d = pdu->pdu_3d_range_d == 0 ? 0 : pdu->pdu_3d_range_d * min_d - 1;
      t.range_d = asps.asps_normal_axis_max_delta_value_enabled_flag ? size_d : 0;
      t.projection = pdu->pdu_projection_id;
      t.orientation = pdu->pdu_orientation_index;
      if (pdu->pdu_lod_enabled_flag) {
        t.lod_x = uint64_t{pdu->pdu_lod_scale_x_minus1} + 1;
        t.lod_y = pdu->pdu_lod_scale_y_idc + (t.lod_x > 1 ? 1u : 2u);
      }
    } else if (const auto* rpdu = std::get_if<RawPatchDataUnit>(&patch)) {
      t.type = Tmc2Patch::raw;
      t.pos_x = rpdu->rpdu_2d_pos_x;
      t.pos_y = rpdu->rpdu_2d_pos_y;
      t.size_x = uint64_t{rpdu->rpdu_2d_size_x_minus1} + 1;
      t.size_y = uint64_t{rpdu->rpdu_2d_size_y_minus1} + 1;
      // TMC2 scales the offsets by 2^(2D geometry bit depth) unless their bit count is explicit.
      const unsigned shift = afps.afps_raw_3d_offset_bit_count_explicit_mode_flag
                                 ? 0
                                 : asps.asps_geometry_2d_bit_depth_minus1 + 1u;
      t.offset_u = uint64_t{rpdu->rpdu_3d_offset_u} << shift;
      t.offset_v = uint64_t{rpdu->rpdu_3d_offset_v} << shift;
      t.offset_d = uint64_t{rpdu->rpdu_3d_offset_d} << shift;
      t.range_d = 1;
      t.in_auxiliary_video = rpdu->rpdu_patch_in_auxiliary_video_flag;
      t.raw_points = uint64_t{rpdu->rpdu_points_minus1} + 1;
    } else if (const auto* epdu = std::get_if<EomPatchDataUnit>(&patch)) {
      t.type = Tmc2Patch::eom;
      t.pos_x = epdu->epdu_2d_pos_x;
      t.pos_y = epdu->epdu_2d_pos_y;
      t.size_x = uint64_t{epdu->epdu_2d_size_x_minus1} + 1;
      t.size_y = uint64_t{epdu->epdu_2d_size_y_minus1} + 1;
      t.range_d = 1;
      t.in_auxiliary_video = epdu->epdu_patch_in_auxiliary_video_flag;
      for (const EomPatchAssociation& a : epdu->associations) t.eom_points.push_back(a.epdu_points);
    } else {
      continue;  // tmc2_unsupported refuses frames with other patches
    }
    out.push_back(std::move(t));
  }
  return out;
}

// atlasPatchCommonByteString + atlasPatchApplicationByteString over the patches, projected ones
// first, then raw, then EOM (TMC2 groups them so, whatever their order in the tile).
std::vector<uint8_t> patch_bytes(const std::vector<Tmc2Patch>& patches) {
  std::vector<uint8_t> bytes;
  for (const Tmc2Patch::Type type : {Tmc2Patch::projected, Tmc2Patch::raw, Tmc2Patch::eom})
    for (const Tmc2Patch& t : patches) {
      if (t.type != type) continue;
      put(bytes, t.type, 1);
      for (uint64_t v :
           {t.pos_x, t.pos_y, t.size_x, t.size_y, t.offset_u, t.offset_v, t.offset_d, t.range_d})
        put(bytes, v, 2);
      put(bytes, t.projection, 1);
      put(bytes, t.orientation, 1);
      put(bytes, t.lod_x, 2);
      put(bytes, t.lod_y, 2);
      put(bytes, t.in_auxiliary_video, 1);
      if (t.type == Tmc2Patch::raw) put(bytes, t.raw_points, 2);
      if (t.type == Tmc2Patch::eom) {
        put(bytes, t.eom_points.size(), 2);
        for (uint32_t n : t.eom_points) put(bytes, n, 2);
      }
    }
  return bytes;
}

// The block-to-patch map as TMC2 hashes it: its formulas divide the positions and sizes (already
// in blocks) by the block size once more and ignore the orientation; a block is written as its
// patch index's low byte and a zero byte, 0xFF for none.
std::vector<uint8_t> block_to_patch_bytes(const std::vector<Tmc2Patch>& patches,
                                          const AtlasSequenceParameterSet& asps) {
  const uint64_t block = uint64_t{1} << asps.asps_log2_patch_packing_block_size;
  const uint64_t w = (asps.asps_frame_width + block - 1) / block;
  const uint64_t h = (asps.asps_frame_height + block - 1) / block;
  std::vector<int64_t> map(w * h, -1);
  for (const Tmc2Patch& t : patches) {
    if (t.type != Tmc2Patch::projected) continue;  // raw and EOM outside auxiliary video
    const uint64_t x0 = t.pos_x / block, y0 = t.pos_y / block;  // TMC2's double division
    const uint64_t bw = (t.size_x + block - 1) / block, bh = (t.size_y + block - 1) / block;
    for (uint64_t y = y0; y < y0 + bh && y < h; ++y)
      for (uint64_t x = x0; x < x0 + bw && x < w; ++x) {
        int64_t& cell = map[y * w + x];
        if (!asps.asps_patch_precedence_order_flag || cell == -1) cell = t.index;
      }
  }
  std::vector<uint8_t> bytes;
  bytes.reserve(map.size() * 2);
  for (int64_t v : map) {
    bytes.push_back(v < 0 ? uint8_t{0xFF} : static_cast<uint8_t>(v & 0xFF));
    bytes.push_back(0);
  }
  return bytes;
}

const DecodedTile* first_tile(const DecodedAtlasFrame& f) {
  return f.tiles.empty() ? nullptr : &f.tiles.front();
}

}  // namespace

std::string tmc2_unsupported(const DecodedAtlasFrame& f) {
  const DecodedTile* tile = first_tile(f);
  if (!tile || !tile->vpcc_layer || !f.asps || !f.afps)
    return "an atlas frame without its tile or parameter sets";
  const AtlasSequenceParameterSet& asps = *f.asps;
  if (f.tiles.size() > 1 || f.afps->tiles.tile_count() > 1)
    return "TMC2's logs of atlas frames of several tiles";
  if (asps.asps_plr_enabled_flag) return "TMC2's logs of point local reconstruction";
  if (asps.asps_auxiliary_video_enabled_flag) return "TMC2's logs of auxiliary video";
  if (asps.asps_pixel_deinterleaving_enabled_flag) return "TMC2's logs of pixel deinterleaving";
  for (const VpccPatch& p : tile->vpcc_layer->data.vpcc)
    if (!std::holds_alternative<PatchDataUnit>(p) && !std::holds_alternative<RawPatchDataUnit>(p) &&
        !std::holds_alternative<EomPatchDataUnit>(p))
      return "TMC2's logs of inter, merge and skip patches";
  if (tile->vpcc_layer->header.is_skip()) return "TMC2's logs of skip tiles";
  return "";
}

std::vector<uint8_t> tmc2_high_level_bytes(const DecodedAtlasFrame& f) {
  const AtlasSequenceParameterSet& a = *f.asps;
  std::vector<uint8_t> b;
  // aspsCommonByteString
  put(b, a.asps_frame_width, 4);
  put(b, a.asps_frame_height, 4);
  put(b, a.asps_geometry_3d_bit_depth_minus1, 1);
  put(b, a.asps_geometry_2d_bit_depth_minus1, 1);
  put(b, a.asps_map_count_minus1, 1);
  put(b, a.asps_extended_projection_enabled_flag ? a.asps_max_number_projections_minus1 : 5, 1);
  put(b, a.asps_patch_precedence_order_flag, 1);
  // aspsApplicationByteString (pixel deinterleaving, auxiliary video and PLR are refused)
  put(b, a.asps_raw_patch_enabled_flag, 1);
  put(b, a.asps_eom_patch_enabled_flag, 1);
  if (a.asps_eom_patch_enabled_flag && a.asps_map_count_minus1 == 0)
    put(b, a.asps_eom_fix_bit_count_minus1, 1);
  put(b, a.asps_plr_enabled_flag, 1);
  // TMC2 hashes its defaults (1 and 3) where the V-PCC extension does not code the values.
  put(b,
      a.asps_vpcc_extension_present_flag ? a.vpcc.asps_vpcc_remove_duplicate_point_enabled_flag : 1,
      1);
  const bool thickness_coded =
      a.asps_vpcc_extension_present_flag &&
      (a.asps_pixel_deinterleaving_enabled_flag || a.asps_plr_enabled_flag);
  put(b, thickness_coded ? a.vpcc.asps_vpcc_surface_thickness_minus1 : 3, 2);
  // afpsCommonByteString of one tile: the whole frame.
  const TileLayout& t = f.afps->tiles;
  put(b, t.num_tiles_in_atlas_frame_minus1, 1);
  for (uint64_t v : {uint64_t{0}, uint64_t{0}, uint64_t{a.asps_frame_width},
                     uint64_t{a.asps_frame_height}, uint64_t{0}, uint64_t{0},
                     uint64_t{t.signalled_tile_id_flag && !t.tile_id.empty() ? t.tile_id[0] : 0}})
    put(b, v, 2);
  return b;
}

std::vector<uint8_t> tmc2_patch_bytes(const DecodedTile& tile, const DecodedAtlasFrame& f) {
  return patch_bytes(tmc2_patches(tile, *f.asps, *f.afps));
}

std::vector<uint8_t> tmc2_block_to_patch_bytes(const DecodedTile& tile,
                                               const DecodedAtlasFrame& f) {
  return block_to_patch_bytes(tmc2_patches(tile, *f.asps, *f.afps), *f.asps);
}

std::string tmc2_hls_lines(const DecodedAtlasFrame& f) {
  return fmt::format("AtlasFrameIndex = {}\nHLSMD5 = {}\n", f.order,
                     md5_hex(tmc2_high_level_bytes(f)));
}

std::string tmc2_atlas_lines(const DecodedAtlasFrame& f, const V3cParameterSet& vps) {
  const AtlasSequenceParameterSet& asps = *f.asps;
  const DecodedTile& tile = *first_tile(f);
  const std::vector<Tmc2Patch> patches = tmc2_patches(tile, asps, *f.afps);
  size_t counts[3] = {0, 0, 0};
  for (const Tmc2Patch& p : patches) ++counts[p.type];
  // TMC2 takes the VPS's first atlas, and its first attribute's dimension.
  const VpsAtlas* atlas = vps.atlases.empty() ? nullptr : &vps.atlases.front();
  const AttributeInformation* ai = atlas ? &atlas->attribute : nullptr;
  const unsigned dimension = ai && ai->ai_attribute_count > 0 && !ai->attributes.empty()
                                 ? ai->attributes[0].ai_attribute_dimension_minus1 + 1u
                                 : 0u;
  return fmt::format(
      "AtlasFrameIndex = {}\nAtlasFrameOrderCntVal = {},  AtlasFrameWidthMax =  {}, "
      "AtlasFrameHeightMax = {}, AtlasID = {}, ASPSFrameSize = {}, VPSMapCount = {}, "
      "AttributeCount = {}, AttributeDimension = {}, NumTilesAtlasFrame = {}, "
      "AtlasTotalNumProjPatches = {}, AtlasTotalNumRawPatches = {}, AtlasTotalNumEomPatches = {}, "
      " Atlas MD5 = {}, Atlas B2P MD5 = {}\n",
      f.order, f.order, asps.asps_frame_width, asps.asps_frame_height,
      atlas ? atlas->vps_atlas_id : 0u, uint64_t{asps.asps_frame_width} * asps.asps_frame_height,
      atlas ? atlas->vps_map_count_minus1 + 1u : 1u, ai ? ai->ai_attribute_count : 0u, dimension,
      f.afps->tiles.tile_count(), counts[0], counts[1], counts[2], md5_hex(patch_bytes(patches)),
      md5_hex(block_to_patch_bytes(patches, asps)));
}

std::string tmc2_tile_lines(const DecodedAtlasFrame& f) {
  const AtlasSequenceParameterSet& asps = *f.asps;
  std::string out = fmt::format("AtlasFrameIndex = {}\n", f.order);
  for (const DecodedTile& tile : f.tiles) {
    const AtlasTileHeader& ath = tile.vpcc_layer->header;
    const std::vector<Tmc2Patch> patches = tmc2_patches(tile, asps, *f.afps);
    // The tile log prints the order count's LSBs as coded, not the frame's order count.
    out += fmt::format(
        "TileID = {}, AtlasFrameOrderCntVal = {}, TileType = {}, TileOffsetX = 0, TileOffsetY = "
        "0, TileWidth = {}, TileHeight = {},  Tile MD5 = {}, Tile B2P MD5 = {}\n",
        ath.ath_id, ath.ath_atlas_frm_order_cnt_lsb, ath.ath_type, asps.asps_frame_width,
        asps.asps_frame_height, md5_hex(patch_bytes(patches)),
        md5_hex(block_to_patch_bytes(patches, asps)));
  }
  return out;
}

std::array<std::string, 3> tmc2_picture_md5s(const video::Picture& picture,
                                             Tmc2PictureSection::Kind kind, unsigned bit_depth) {
  std::array<std::string, 3> out;
  const bool wide = kind != Tmc2PictureSection::Kind::occupancy;
  for (size_t k = 0; k < 3 && k < picture.planes.size(); ++k) {
    const video::Plane& plane = picture.planes[k];
    const unsigned shift = plane.bit_depth > bit_depth ? plane.bit_depth - bit_depth : 0;
    // TMC2's reduction to the requested bit depth, clamped to a 10-bit range.
    const uint32_t ceiling = shift ? (1u << (10 - std::min(shift, 10u))) - 1 : UINT32_MAX;
    std::vector<uint8_t> bytes;
    bytes.reserve(size_t{plane.width} * plane.height * (wide ? 2 : 1));
    for (uint32_t y = 0; y < plane.height; ++y)
      for (uint32_t x = 0; x < plane.width; ++x) {
        uint32_t v = plane.sample(x, y);
        if (shift) v = std::min((v + (1u << (shift - 1))) >> shift, ceiling);
        bytes.push_back(static_cast<uint8_t>(v));
        if (wide) bytes.push_back(static_cast<uint8_t>(v >> 8));
      }
    out[k] = md5_hex(bytes);
  }
  return out;
}

std::string tmc2_picture_log(std::vector<Tmc2PictureSection> sections) {
  using Kind = Tmc2PictureSection::Kind;
  std::stable_sort(sections.begin(), sections.end(), [](const auto& a, const auto& b) {
    return std::tuple(a.kind, a.attribute_index, a.auxiliary, a.map_index) <
           std::tuple(b.kind, b.attribute_index, b.auxiliary, b.map_index);
  });
  std::string out;
  for (const Tmc2PictureSection& s : sections) {
    const unsigned aux = s.auxiliary ? 1 : 0;
    if (s.kind == Kind::occupancy) {
      out += "Occupancy\nMapIdx = 0, AuxiliaryVideoFlag = 0\n";
    } else if (s.kind == Kind::geometry) {
      // Auxiliary geometry has no section line of its own.
      if (!s.auxiliary) out += "Geometry\n";
      out += fmt::format("MapIdx = {}, AuxiliaryVideoFlag = {}\n", s.map_index, aux);
    } else {
      out += fmt::format(
          "Attribute\nAttrIdx = {}, AttrPartIdx = 0, AttrTypeID = {}, MapIdx = {}, "
          "AuxiliaryVideoFlag = {}\n",
          s.multiple_map_streams ? s.attribute_index : 0u, s.attribute_type, s.map_index, aux);
    }
    for (size_t i = 0; i < s.pictures.size(); ++i)
      out += fmt::format(
          " IdxOutOrderCntVal = {},  MD5checksumChan0 = {},  MD5checksumChan1 = {},  "
          "MD5checksumChan2 = {} \n",
          i, s.pictures[i][0], s.pictures[i][1], s.pictures[i][2]);
    out += fmt::format("Width =  {}, Height = {} \n", s.width, s.height);
  }
  return out;
}

}  // namespace v3c::decoder
