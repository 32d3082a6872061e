#include "v3c/decoder/logs/atlas_logs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "../atlas/texture_projection.hpp"
#include "../element_at.hpp"
#include "little_endian.hpp"
#include "v3c/decoder/md5.hpp"

namespace v3c::decoder {
namespace {

// A floating-point value to 32 bits as the model's (uint32_t) cast gives it on x86-64 (through a
// 64-bit integer); 0 where even that is out of range, which the model leaves undefined.
uint32_t model_uint32(double d) {
  if (!(d > -9.2e18 && d < 9.2e18)) return 0;
  return static_cast<uint32_t>(static_cast<int64_t>(d));
}

uint32_t float_bits(double d) {
  const float f = static_cast<float>(d);
  uint32_t b = 0;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

void put_area(std::vector<uint8_t>& out, const PatchArea& a) {
  put(out, a.x, 2);
  put(out, a.y, 2);
  put(out, a.width, 2);
  put(out, a.height, 2);
}

void put_projection(std::vector<uint8_t>& out, const TextureProjection& t,
                    const AtlasSequenceParameterSet& asps) {
  const AspsVdmcExtension& asve = asps.vdmc;
  put(out, t.subpatches.size(), 2);
  const uint32_t raw_id = raw_projection_id(asps);
  for (const ProjectionSubpatch& s : t.subpatches) {
    put(out, static_cast<uint32_t>(s.face_id), 2);
    if (s.projection_id == raw_id) {
      put(out, s.num_raw_uv_minus1 + 1u, 2);
      for (size_t i = 0; i < s.u.size() && i < s.v.size(); ++i) {
        // The model multiplies by the bit depth minus 1, in float.
        const float bits = asve.asve_projection_raw_texcoord_bit_depth_minus1;
        put(out, model_uint32(s.u[i] * bits), 2);
        put(out, model_uint32(s.v[i] * bits), 2);
      }
      continue;
    }
    put(out, 0, 2);  // no raw coordinates
    put(out, s.projection_id, 1);
    put(out, s.orientation_id, 1);
    put(out, s.pos_x, 2);
    put(out, s.pos_y, 2);
    put(out, s.size_x_minus1 + 1, 2);
    put(out, s.size_y_minus1 + 1, 2);
    if (asve.asve_projection_texcoord_bbox_bias_enable_flag) {
      put(out, s.bias_x, 2);
      put(out, s.bias_y, 2);
    }
    float scale = 1.0f;
    if (s.scale_present) {
      scale = static_cast<float>(t.frame_scale);
      const double up =
          static_cast<double>(model_u40(asve.asve_projection_texcoord_upscale_factor_minus1) + 1);
      const double down = std::pow(2, asve.asve_projection_texcoord_log2_downscale_factor);
      const auto patch_scale = static_cast<float>(up / down);
      for (uint32_t i = 0; i < s.subpatch_scale; ++i) scale *= patch_scale;
    }
    put(out, model_uint32(scale), 4);
  }
}

}  // namespace

void append_patch_bytes(std::vector<uint8_t>& out, const MeshPatch& p, int attribute,
                        const AtlasSequenceParameterSet& asps, const AtlasFrameParameterSet& afps) {
  const AspsVdmcExtension& asve = asps.vdmc;
  put(out, p.submesh_id, 2);
  if (attribute >= 0) {
    put_area(out, element_at(p.attribute, static_cast<size_t>(attribute)));
    return;
  }
  if (asve.asve_displacement_id_present_flag)
    put(out, p.displacement_id, 2);
  else
    put_area(out, p.geometry);
  put(out, p.lod_idx, 1);
  const auto iterations = static_cast<size_t>(std::max(0, p.subdivision_iteration_count));
  const unsigned components = asve.displacement_components();
  if (p.lod_idx == 0) {
    put(out, iterations, 1);
    for (size_t i = 0; i < iterations; ++i)
      put(out, static_cast<uint32_t>(element_at(p.subdivision_method, i)), 1);
    put(out, static_cast<uint32_t>(p.subdivision_min_edge_length), 2);
    put(out, p.inverse_quantization_skip, 1);
    if (!p.inverse_quantization_skip) {
      const DisplacementQuantization& q = p.quantization;
      put(out, q.lod_quantization, 1);
      put(out, static_cast<uint32_t>(q.bit_depth_offset), 2);
      for (unsigned k = 0; k < components && k < 3; ++k) {
        for (size_t i = 0; i <= iterations; ++i) {
          const std::array<double, 3> qp = element_at(q.lod_qp, i);
          put(out, model_uint32(qp[k]), 1);
        }
        put(out, q.log2_lod_inverse_scale[k], 1);
      }
      put(out, q.direct_quantization, 1);
      put(out, p.inverse_quantization_offset, 1);
      if (p.inverse_quantization_offset)
        for (size_t i = 0; i <= iterations; ++i) {
          const auto level = element_at(p.inverse_quantization_offsets, i);
          for (unsigned j = 0; j < components && j < 3; ++j)
            for (unsigned k = 0; k < 3; ++k)
              for (int8_t v : level[j][k]) put(out, static_cast<uint8_t>(v), 1);
        }
    }
    put(out, p.displacement_coordinate_system, 1);
    put(out, p.transform_method, 1);
    if (p.transform_method == VDMC_TRANSFORM_LINEAR_LIFTING) {
      const LiftingParameters& l = p.lifting;
      if (asve.asve_lifting_offset_present_flag)
        for (size_t i = 0; i < iterations; ++i) {
          put(out, static_cast<uint32_t>(element_at(l.offset_numerator, i)), 1);
          put(out, static_cast<uint32_t>(element_at(l.offset_denominator_minus1, i)), 1);
        }
      if (asve.asve_directional_lifting_present_flag) {
        put(out, static_cast<uint32_t>(l.mean_numerator), 1);
        put(out, static_cast<uint32_t>(l.mean_denominator), 1);
        put(out, static_cast<uint32_t>(l.std_numerator), 1);
        put(out, static_cast<uint32_t>(l.std_denominator), 1);
      }
      put(out, l.skip_update, 1);
      put(out, l.valence_update_weight, 1);
      for (size_t i = 0; i < iterations; ++i) {
        put(out, float_bits(element_at(l.update_weight, i)), 4);
        put(out, float_bits(element_at(l.prediction_weight, i)), 4);
      }
    }
  }
  const size_t levels = !asve.asve_lod_patches_enable_flag || asve.asve_displacement_id_present_flag
                            ? iterations + 1
                            : 1;
  for (size_t i = 0; i < levels; ++i) {
    put(out, element_at(p.block_count, i), 4);
    put(out, element_at(p.last_pos_in_block, i), 3);  // the model drops the top byte
  }
  const int submesh = afps.vdmc.submesh_index(p.submesh_id);
  if (p.lod_idx == 0 && submesh >= 0 &&
      element_at(afps.vdmc.afve_projection_texcoord_present_flag, static_cast<size_t>(submesh)))
    put_projection(out, p.projection, asps);
}

namespace {

// The attribute whose tile layout has the tile (the last one, as the model searches).
int attribute_of_tile(const AtlasFrameParameterSet& afps, uint32_t tile_id) {
  int attribute = 0;
  const auto& layouts = afps.vdmc.attribute_tiles;
  for (size_t i = 0; i < layouts.size(); ++i)
    if (std::find(layouts[i].tile_id.begin(), layouts[i].tile_id.end(), tile_id) !=
        layouts[i].tile_id.end())
      attribute = static_cast<int>(i);
  return attribute;
}

bool logged(const DecodedTile& t) {
  // The model decodes no patches into skip tiles; its logs hash only the tiles it decoded.
  return !t.patches.empty() && t.type != SKIP_TILE && t.type != SKIP_TILE_ATTR;
}

}  // namespace

std::vector<uint8_t> atlas_patch_bytes(const DecodedAtlasFrame& frame) {
  std::vector<uint8_t> bytes;
  if (!frame.asps) return bytes;
  for (const DecodedTile& t : frame.tiles) {
    if (!logged(t) || !t.afps) continue;
    const int attribute = t.attribute ? attribute_of_tile(*t.afps, t.tile_id) : -1;
    for (const MeshPatch& p : t.patches)
      append_patch_bytes(bytes, p, attribute, *frame.asps, *t.afps);
  }
  return bytes;
}

std::vector<uint8_t> tile_patch_bytes(const DecodedAtlasFrame& frame, const DecodedTile& tile) {
  std::vector<uint8_t> bytes;
  if (!frame.asps || !tile.afps || !logged(tile)) return bytes;
  const int attribute = tile.attribute ? attribute_of_tile(*tile.afps, tile.tile_id) : -1;
  for (const MeshPatch& p : tile.patches) {
    bytes.push_back(static_cast<uint8_t>(tile.type));  // before every patch
    append_patch_bytes(bytes, p, attribute, *frame.asps, *tile.afps);
  }
  return bytes;
}

std::vector<std::string> atlas_log_lines(const DecodedAtlasFrame& frame,
                                         const V3cParameterSet& vps) {
  std::vector<std::string> lines{fmt::format("AtlasFrameIndex = {}", frame.frame_index)};
  const AtlasSequenceParameterSet* asps = frame.asps.get();
  const AtlasFrameParameterSet* afps = frame.afps.get();
  if (!asps || !afps) return lines;
  // The atlas in the VPS, and its V-DMC and packed-video extensions.
  const VpsAtlas* atlas = vps.find_atlas(frame.atlas_id);
  if (!atlas) return lines;
  const VpsAtlas& a = *atlas;
  const auto k = static_cast<size_t>(atlas - vps.atlases.data());  // its index in the VPS
  const VpsExtension* packed = vps.find_extension(VPS_EXT_PACKED);
  const VpsExtension* vdmc = vps.find_extension(VPS_EXT_VDMC);
  const VdmcAtlasExtension* ext =
      vdmc && k < vdmc->vdmc.atlases.size() ? &vdmc->vdmc.atlases[k] : nullptr;
  unsigned attributes = 0;
  if (a.vps_attribute_video_present_flag)
    attributes = a.attribute.ai_attribute_count;
  else if (packed && k < packed->packed.vps_packed_video_present_flag.size() &&
           packed->packed.vps_packed_video_present_flag[k] && k < packed->packed.packing.size())
    attributes = packed->packed.packing[k].pin_attribute_count;
  uint64_t width_max = 0, height_max = 0;
  if (ext) {
    const size_t sizes = ext->vps_ext_consistent_attribute_frame_flag
                             ? ext->vps_ext_attribute_frame_width.size()
                             : attributes;
    for (size_t i = 0; i < sizes && i < ext->vps_ext_attribute_frame_width.size(); ++i) {
      width_max = std::max<uint64_t>(width_max, ext->vps_ext_attribute_frame_width[i]);
      height_max = std::max<uint64_t>(height_max, ext->vps_ext_attribute_frame_height[i]);
    }
  }
  uint64_t attribute_tiles_max = 0;
  for (const TileLayout& t : afps->vdmc.attribute_tiles)
    attribute_tiles_max = std::max<uint64_t>(attribute_tiles_max, t.tile_count());
  uint64_t patches = 0;
  for (const DecodedTile& t : frame.tiles)
    if (logged(t) && t.afps) patches += t.patches.size();
  lines.push_back(fmt::format(
      // The model's spacing, to the byte.
      "AtlasFrameOrderCntVal = {}, AtlasID = {: d}, AtlasFrameWidth =  {}, AtlasFrameHeight = {}, "
      "ASPSFrameSize = {}, AttributeCount  = {: d}, AttributeFrameWidthMax =  {}, "
      "AttributeFrameHeightMax = {}, AttributeFrameSizeMax = {}, BasemeshAttributeCount  = {: d}, "
      "NumGeometryTilesAtlasFrame   = {: d}, NumAttributeTilesAtlasFrameMax   = {: d}, "
      "NumSubmeshes = {: d}, AtlasTotalMeshpatches = {: d}, ATLASMD5 = {}",
      frame.frame_index, int64_t{frame.atlas_id}, asps->asps_frame_width, asps->asps_frame_height,
      uint64_t{asps->asps_frame_width} * asps->asps_frame_height, int64_t{attributes}, width_max,
      height_max, width_max * height_max, int64_t{ext ? ext->vps_ext_mesh_data_attribute_count : 0},
      static_cast<int64_t>(afps->tiles.tile_count()), static_cast<int64_t>(attribute_tiles_max),
      int64_t{afps->vdmc.afmi_num_submeshes_in_atlas_frame_minus1} + 1,
      static_cast<int64_t>(patches), md5_hex(atlas_patch_bytes(frame))));
  return lines;
}

std::vector<std::string> tile_log_lines(const DecodedAtlasFrame& frame) {
  std::vector<std::string> lines{fmt::format("AtlasFrameIndex = {}", frame.frame_index)};
  std::vector<const DecodedTile*> tiles;
  for (const DecodedTile& t : frame.tiles)
    if (logged(t) && t.index != DecodedTile::kUnknownTile) tiles.push_back(&t);
  std::stable_sort(tiles.begin(), tiles.end(),
                   [](const DecodedTile* a, const DecodedTile* b) { return a->index < b->index; });
  for (const DecodedTile* t : tiles) {
    if (!t->afps || !frame.asps) continue;
    const PatchArea area = t->area.value_or(PatchArea{0, 0, 0, 0});
    lines.push_back(fmt::format(
        "TileID = {: d}, AtlasFrameOrderCntVal = {}, TileType = {}, TileOffsetX = {}, "
        "TileOffsetY = {}, TileWidth = {}, TileHeight = {}, TileTotalMeshpatches = {: d}, "
        "TILEMD5 = {}",
        int64_t{t->tile_id}, frame.frame_index, t->type, area.x, area.y, area.width, area.height,
        static_cast<int64_t>(t->patches.size()), md5_hex(tile_patch_bytes(frame, *t))));
  }
  return lines;
}

}  // namespace v3c::decoder
