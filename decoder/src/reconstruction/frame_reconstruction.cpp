#include "v3c/decoder/reconstruction/frame_reconstruction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "../atlas/texture_projection.hpp"
#include "../failure.hpp"
#include "v3c/decoder/reconstruction/displacement_application.hpp"
#include "v3c/decoder/reconstruction/displacements.hpp"
#include "v3c/decoder/reconstruction/lifting.hpp"
#include "v3c/decoder/reconstruction/packed_video.hpp"
#include "v3c/decoder/reconstruction/subdivision.hpp"
#include "v3c/decoder/reconstruction/texcoord_projection.hpp"
#include "v3c/decoder/reconstruction/zippering.hpp"

namespace v3c::decoder {
namespace {

unsigned texcoord_bit_depth(const V3cParameterSet& vps, const AtlasSequenceParameterSet& asps,
                            uint32_t atlas_id) {
  if (asps.vdmc.asve_projection_texcoord_enable_flag)
    return asps.vdmc.asve_projection_texcoord_output_bit_depth_minus1 + 1u;
  const VpsExtension* ext = vps.find_extension(VPS_EXT_VDMC);
  const VpsAtlas* atlas = vps.find_atlas(atlas_id);
  if (!ext || !atlas) return 0;
  const auto k = static_cast<size_t>(atlas - vps.atlases.data());
  if (k >= ext->vdmc.atlases.size() || ext->vdmc.atlases[k].mesh_attributes.empty()) return 0;
  return ext->vdmc.atlases[k].mesh_attributes[0].vps_ext_mesh_attribute_bit_depth_minus1 + 1u;
}

// What a submesh needs that is not reconstructed yet, or nothing.
std::optional<std::string> missing_tool(const AssembledFrame& frame) {
  const AspsVdmcExtension& asve = frame.atlas->asps->vdmc;
  if (asve.asve_projection_texcoord_enable_flag &&
      !asve.asve_projection_texcoord_mapping_attribute_index_present_flag)
    return "texture coordinates by projection on connected components are not derived yet";
  if (frame.atlas->zippering) {
    std::string missing =
        zippering_missing_tool(*frame.atlas->zippering, frame.atlas->zippering_persisted);
    if (!missing.empty()) return missing;
  }
  return std::nullopt;
}

// The frame of a submesh's projected texture coordinates: the ASPS's scale, mapping and block
// size, the AFPS's size and gutter of the submesh.
Status texcoord_projection_frame(const AssembledFrame& frame, uint32_t submesh_id,
                                 TexcoordProjectionFrame& out) {
  const AtlasSequenceParameterSet& asps = *frame.atlas->asps;
  const AspsVdmcExtension& asve = asps.vdmc;
  out = TexcoordProjectionFrame{};
  out.pack_scale = double(model_u40(asve.asve_projection_texcoord_upscale_factor_minus1) + 1) /
                   std::pow(2.0, double(asve.asve_projection_texcoord_log2_downscale_factor));
  out.bbox_bias = asve.asve_projection_texcoord_bbox_bias_enable_flag;
  out.block_size = 1u << asps.asps_log2_patch_packing_block_size;
  out.raw_projection_id = raw_projection_id(asps);
  out.mapping = TexcoordProjectionFrame::Mapping::components;
  if (asve.asve_projection_texcoord_mapping_attribute_index_present_flag) {
    // The VPS mesh attribute the index names: face group ids, else texture coordinates.
    out.mapping = TexcoordProjectionFrame::Mapping::texcoord;
    const VpsExtension* ext = frame.vps->find_extension(VPS_EXT_VDMC);
    const size_t index = asve.asve_projection_texcoord_mapping_attribute_index;
    if (ext && !ext->vdmc.atlases.empty() && index < ext->vdmc.atlases[0].mesh_attributes.size() &&
        ext->vdmc.atlases[0].mesh_attributes[index].vps_ext_mesh_attribute_type ==
            MESH_ATTR_FACEGROUPID)
      out.mapping = TexcoordProjectionFrame::Mapping::face_group;
  }
  const AtlasFrameParameterSet* afps = frame.atlas->afps.get();
  const int k = afps ? afps->vdmc.submesh_index(submesh_id) : -1;
  const AfpsVdmcExtension* afve = afps ? &afps->vdmc : nullptr;
  if (k < 0 || size_t(k) >= afve->afve_projection_texcoord_width.size() ||
      size_t(k) >= afve->afve_projection_texcoord_height.size() ||
      size_t(k) >= afve->afve_projection_texcoord_gutter.size())
    return failure("the AFPS gives the submesh no projected frame size");
  out.width = afve->afve_projection_texcoord_width[size_t(k)];
  out.height = afve->afve_projection_texcoord_height[size_t(k)];
  out.gutter = afve->afve_projection_texcoord_gutter[size_t(k)];
  return {};
}

// Whether the atlas's displacements are arithmetic coded (a V3C_ADD sub-bitstream).
bool arithmetic_coded_displacements(const AssembledFrame& frame) {
  const VpsAtlas* vps_atlas = frame.vps->find_atlas(frame.atlas_id);
  const VpsExtension* ext = frame.vps->find_extension(VPS_EXT_VDMC);
  if (!ext || !vps_atlas) return false;
  const auto k = static_cast<size_t>(vps_atlas - frame.vps->atlases.data());
  return k < ext->vdmc.atlases.size() && ext->vdmc.atlases[k].vps_ext_ac_displacement_present_flag;
}

}  // namespace

BasePatch base_patch(const DecodedAtlasFrame& atlas, uint32_t submesh_id) {
  for (const DecodedTile& t : atlas.tiles)
    if (!t.attribute)
      for (const MeshPatch& p : t.patches)
        if (p.submesh_id == submesh_id && p.lod_idx == 0) return {&t, &p};
  return {};
}

EdgeLengthLimit edge_length_limit(const AtlasSequenceParameterSet& asps, const MeshPatch& patch) {
  return {static_cast<uint32_t>(std::max(0, patch.subdivision_min_edge_length)),
          16 - static_cast<int32_t>(asps.asps_geometry_3d_bit_depth_minus1 + 1u)};
}

std::vector<uint32_t> subdivision_methods(const MeshPatch& patch) {
  const auto count = std::min(static_cast<size_t>(std::max(0, patch.subdivision_iteration_count)),
                              patch.subdivision_method.size());
  return {patch.subdivision_method.begin(),
          patch.subdivision_method.begin() + std::ptrdiff_t(count)};
}

DisplacementPacking displacement_packing(const AssembledFrame& frame, const BasePatch& base) {
  const AtlasSequenceParameterSet& asps = *frame.atlas->asps;
  const VpsAtlas* vps_atlas = frame.vps->find_atlas(frame.atlas_id);
  const PackingInformation* packed = packed_video(*frame.vps, frame.atlas_id);
  DisplacementPacking packing;
  packing.block_size = 1u << asps.asps_log2_patch_packing_block_size;
  packing.reverse = asps.vdmc.asve_packing_method;
  packing.components = asps.vdmc.displacement_components();
  packing.bit_depth = packed      ? packed->pin_geometry_2d_bit_depth_minus1 + 1u
                      : vps_atlas ? vps_atlas->geometry.gi_geometry_2d_bit_depth_minus1 + 1u
                                  : 0u;
  const auto& area = base.tile->area;
  packing.x = base.patch->geometry.x + (area ? area->x : 0);
  packing.y = base.patch->geometry.y + (area ? area->y : 0);
  packing.width = base.patch->geometry.width;
  return packing;
}

namespace {

// The displacements of a submesh from the frame's geometry picture (or the displacement region of
// its packed picture), before inverse quantisation. `counts`: the vertices each subdivision
// level adds.
Status video_displacements(const AssembledFrame& frame, const BasePatch& base, uint32_t submesh_id,
                           const video::Picture* geometry, const PackingInformation* packing_info,
                           std::vector<size_t> counts, std::vector<Displacement>& d) {
  const AtlasSequenceParameterSet& asps = *frame.atlas->asps;
  const MeshPatch& patch = *base.patch;
  if (!geometry) return failure("the frame has no geometry picture");
  video::Picture unpacked;
  if (packing_info) {
    TRY(packed_displacements(*geometry, *packing_info, unpacked));
    geometry = &unpacked;
  }
  const DisplacementPacking packing = displacement_packing(frame, base);
  const size_t levels = counts.size();
  // As the model, with reverse packing the counts the patch's blocks give.
  if (packing.reverse) counts = packed_vertex_counts(patch, packing.block_size);
  if (!asps.vdmc.asve_lod_patches_enable_flag)
    return unpack_displacements(*geometry, packing, counts, d);
  // A patch a level of detail in the base patch's tile, each with its vertex count.
  for (size_t l = 0; l < levels; ++l) {
    const MeshPatch* lod = nullptr;
    for (const MeshPatch& p : base.tile->patches)
      if (p.submesh_id == submesh_id && p.lod_idx == l) {
        lod = &p;
        break;
      }
    if (!lod) return failure(fmt::format("the submesh has no patch of LoD {}", l));
    DisplacementPacking at = packing;
    at.x = lod->geometry.x + (base.tile->area ? base.tile->area->x : 0);
    at.y = lod->geometry.y + (base.tile->area ? base.tile->area->y : 0);
    at.width = lod->geometry.width;
    const std::vector<size_t> n = packed_vertex_counts(*lod, packing.block_size);
    TRY(unpack_lod_patch(*geometry, at, lod->geometry.height, n.empty() ? 0 : n[0], d));
  }
  return {};
}

Status reconstruct_submesh(const AssembledFrame& frame, const DecodedSubmesh& submesh,
                           const video::Picture* geometry, const ReconstructionOptions& options,
                           Mesh& out) {
  const DecodedAtlasFrame& atlas = *frame.atlas;
  const AtlasSequenceParameterSet& asps = *atlas.asps;
  const VpsAtlas* vps_atlas = frame.vps->find_atlas(frame.atlas_id);
  const BasePatch base = base_patch(atlas, submesh.submesh_id);
  if (!base.patch) return failure("the submesh has no patch of LoD 0 in the frame");
  const MeshPatch& patch = *base.patch;
  if (auto missing = missing_tool(frame)) return failure(*missing);
  // Texture coordinates by projection, on the base mesh.
  std::shared_ptr<const Mesh> base_mesh = submesh.mesh;
  if (asps.vdmc.asve_projection_texcoord_enable_flag && patch.projection.present) {
    TexcoordProjectionFrame projection_frame;
    TRY(texcoord_projection_frame(frame, submesh.submesh_id, projection_frame));
    auto projected = std::make_shared<Mesh>(*submesh.mesh);
    TRY(project_texcoords(patch.projection, projection_frame, *projected));
    base_mesh = std::move(projected);
  }
  std::vector<uint32_t> methods = subdivision_methods(patch);
  // A level of detail beyond the signalled count is the signalled count (the model's is undefined).
  if (options.lod) methods.resize(std::min<size_t>(*options.lod, methods.size()));
  SubdividedMesh subdivided;
  TRY(subdivide(*base_mesh, methods, options.max_bytes, subdivided,
                edge_length_limit(asps, patch)));
  const PackingInformation* packing_info = packed_video(*frame.vps, frame.atlas_id);
  const bool video = (vps_atlas && vps_atlas->vps_geometry_video_present_flag) || packing_info;
  const bool arithmetic = !video && arithmetic_coded_displacements(frame);
  if (!video && !arithmetic) {
    out = std::move(subdivided.mesh);
    return {};
  }
  std::vector<size_t> counts, ends;
  for (const SubdivisionLevel& l : subdivided.levels) {
    counts.push_back(l.points - (ends.empty() ? 0 : ends.back()));
    ends.push_back(l.points);
  }
  const unsigned components = asps.vdmc.displacement_components();
  std::vector<Displacement> d;
  if (video) {
    TRY(video_displacements(frame, base, submesh.submesh_id, geometry, packing_info, counts, d));
  } else {
    const DecodedDisplacementFrame* decoded =
        frame.displacement ? frame.displacement->displacements.get() : nullptr;
    const DecodedDisplacement* layer = decoded ? decoded->find(patch.displacement_id) : nullptr;
    if (!layer)
      return failure(
          fmt::format("the frame has no decoded displacement {}", patch.displacement_id));
    if (!layer->status.ok()) return layer->status;
    // A layer without data: no displacement (the model leaves the submesh's empty).
    d = layer->type == kNoDataDispl
            ? std::vector<Displacement>(subdivided.mesh.positions.size(), {0, 0, 0})
            : layer->values();
  }
  // As the model, also on arithmetic-coded displacements (which are already dequantised).
  TRY(inverse_quantize(d, ends, patch, components));
  if (d.size() < subdivided.mesh.positions.size())
    return failure(fmt::format("{} displacements for {} subdivided vertices", d.size(),
                               subdivided.mesh.positions.size()));
  if (patch.transform_method != 0)
    TRY(inverse_lifting(d, subdivided, patch.lifting,
                        {asps.vdmc.asve_lifting_offset_present_flag,
                         asps.vdmc.asve_directional_lifting_present_flag}));
  const auto frames =
      vertex_frames(subdivided, *base_mesh, asps.vdmc.asve_interpolate_subdivided_normals_flag);
  apply_displacements(subdivided.mesh, d, frames, patch.displacement_coordinate_system,
                      asps.asps_geometry_3d_bit_depth_minus1 + 1u);
  // The model's output keeps the normals the displacements were applied along.
  subdivided.mesh.normals.reserve(frames.size());
  for (const VertexFrame& f : frames) subdivided.mesh.normals.push_back(f.normal);
  out = std::move(subdivided.mesh);
  return {};
}

// The texture coordinates of each submesh as the model leaves them: adapted to each attribute
// patch of the frame (with subtextures) and scaled, once per attribute patch; without attribute
// tiles, scaled once.
void finish_texcoords(const AssembledFrame& frame, const ReconstructionOptions& options,
                      const std::vector<uint32_t>& ids, std::vector<Mesh>& meshes) {
  const DecodedAtlasFrame& atlas = *frame.atlas;
  const unsigned bits = texcoord_bit_depth(*frame.vps, *atlas.asps, frame.atlas_id);
  const double scale = double(uint64_t{1} << bits) - 1.0;
  auto scale_uv = [&](Mesh& m) {
    if (options.normalized_texcoords) return;
    for (auto& uv : m.texcoords) {
      uv[0] = uv[0] * scale;
      uv[1] = uv[1] * scale;
    }
  };
  bool attribute_tiles = false;
  for (const DecodedTile& t : atlas.tiles)
    attribute_tiles = attribute_tiles || t.type == P_TILE_ATTR || t.type == I_TILE_ATTR;
  if (!attribute_tiles) {
    for (Mesh& m : meshes) scale_uv(m);
    return;
  }
  const AtlasSequenceParameterSet& asps = *atlas.asps;
  const VpsExtension* ext = frame.vps->find_extension(VPS_EXT_VDMC);
  const VpsAtlas* vps_atlas = frame.vps->find_atlas(frame.atlas_id);
  const VdmcAtlasExtension* vdmc = nullptr;
  if (ext && vps_atlas) {
    const auto k = static_cast<size_t>(vps_atlas - frame.vps->atlases.data());
    if (k < ext->vdmc.atlases.size()) vdmc = &ext->vdmc.atlases[k];
  }
  const bool subtexture = !asps.vdmc.asve_attribute_subtexture_enabled_flag.empty() &&
                          asps.vdmc.asve_attribute_subtexture_enabled_flag[0] && vdmc &&
                          !vdmc->vps_ext_attribute_frame_width.empty();
  for (const DecodedTile& t : atlas.tiles) {
    if (t.type != P_TILE_ATTR && t.type != I_TILE_ATTR && t.type != SKIP_TILE_ATTR) continue;
    for (const MeshPatch& p : t.patches) {
      size_t slot = ids.size();
      for (size_t i = 0; i < ids.size(); ++i)
        if (ids[i] == p.submesh_id) slot = i;
      if (slot == ids.size() || slot >= meshes.size()) continue;
      Mesh& m = meshes[slot];
      if (subtexture && !p.attribute.empty()) {
        const double w = double(vdmc->vps_ext_attribute_frame_width[0]);
        const double h = double(vdmc->vps_ext_attribute_frame_height[0]);
        const PatchArea& a = p.attribute[0];
        // As the model: the tile's horizontal offset is added, not its vertical one.
        const double x = double(a.x + (t.area ? t.area->x : 0));
        const double rx = double(a.width - 1) / (w - 1), ry = double(a.height - 1) / (h - 1);
        const double ox = x / (w - 1), oy = (h - double(a.height) - double(a.y)) / (h - 1);
        for (auto& uv : m.texcoords) {
          uv[0] = uv[0] * rx;
          uv[1] = uv[1] * ry;
          uv[0] = uv[0] + ox;
          uv[1] = uv[1] + oy;
        }
      }
      scale_uv(m);
    }
  }
}

void append(Mesh& to, const Mesh& m) {
  const auto points = static_cast<int32_t>(to.positions.size());
  const auto uvs = static_cast<int32_t>(to.texcoords.size());
  to.positions.insert(to.positions.end(), m.positions.begin(), m.positions.end());
  to.texcoords.insert(to.texcoords.end(), m.texcoords.begin(), m.texcoords.end());
  to.normals.insert(to.normals.end(), m.normals.begin(), m.normals.end());
  for (auto t : m.triangles) to.triangles.push_back({t[0] + points, t[1] + points, t[2] + points});
  for (auto t : m.texcoord_triangles)
    to.texcoord_triangles.push_back({t[0] + uvs, t[1] + uvs, t[2] + uvs});
}

}  // namespace

Status reconstruct_frame(const AssembledFrame& frame, const video::Picture* geometry,
                         const ReconstructionOptions& options, ReconstructedFrame& out) {
  out = ReconstructedFrame{};
  out.atlas_id = frame.atlas_id;
  out.frame_index = frame.output_index;
  if (!frame.atlas || !frame.atlas->asps || !frame.vps)
    return failure("the frame has no decoded atlas frame or VPS");
  if (!frame.base_mesh || !frame.base_mesh->decoded)
    return failure("the frame has no decoded base mesh");
  const DecodedBaseMeshFrame& base = *frame.base_mesh->decoded;
  const size_t slots = std::max<size_t>(base.submesh_count, base.submesh_ids.size());
  out.submeshes.resize(slots);
  out.submesh_status.resize(slots);
  Status first;
  for (const DecodedSubmesh& s : base.submeshes) {
    if (s.submesh_index >= slots) continue;
    if (s.mesh) {
      const BasePatch base_of = base_patch(*frame.atlas, s.submesh_id);
      if (base_of.patch && missing_tool(frame)) out.unsupported = true;
    }
    Status st =
        s.mesh ? reconstruct_submesh(frame, s, geometry, options, out.submeshes[s.submesh_index])
               : s.status;
    if (!st.ok()) {
      st = failure(fmt::format("frame {}, submesh {}: {}", frame.output_index, s.submesh_id,
                               st.error().message));
      out.submeshes[s.submesh_index] = Mesh{};
      if (first.ok()) first = st;
    }
    out.submesh_status[s.submesh_index] = std::move(st);
  }
  finish_texcoords(frame, options, base.submesh_ids, out.submeshes);
  for (const Mesh& m : out.submeshes) append(out.mesh, m);
  if (first.ok() && frame.atlas->zippering && out.submeshes.size() > 1) {
    std::vector<Mesh> zippered = out.submeshes;
    Status st = zipper(*frame.atlas->zippering, frame.atlas->zippering_persisted, zippered);
    if (!st.ok()) {
      out.unsupported = out.unsupported || missing_tool(frame).has_value();
      return failure(fmt::format("frame {}: {}", frame.output_index, st.error().message));
    }
    Mesh& post = out.post_reconstructed.emplace();
    for (const Mesh& m : zippered) append(post, m);
  }
  return first;
}

}  // namespace v3c::decoder
