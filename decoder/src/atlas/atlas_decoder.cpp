#include "v3c/decoder/atlas/atlas_decoder.hpp"

#include <algorithm>
#include <string>
#include <variant>

#include "../element_at.hpp"
#include "texture_projection.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "vdmc_parameters.hpp"

namespace v3c::decoder {
namespace {

// Frames kept for reference: the largest decoded atlas frame buffer.
constexpr size_t kReferenceFrames = 16;

Status fail(const std::string& message) { return Status(Error{message, "atlas decoding", 0}); }

uint32_t add(uint32_t base, int64_t delta) {
  return static_cast<uint32_t>(static_cast<int64_t>(base) + delta);
}

// A 32-bit sum of coded values, wrapping as the model's int32_t arithmetic does on its platform
// (hostile values must not overflow here).
int32_t wrapped_sum(int32_t a, int32_t b) { return static_cast<int32_t>(int64_t{a} + b); }

// What one tile's patches read: its parameter sets and its reference frames' co-located tiles.
struct TileContext {
  const AtlasSequenceParameterSet& asps;
  const AtlasFrameParameterSet& afps;
  const AtlasTileHeader& ath;
  const DisplacementQuantization& asps_quantization;
  const DisplacementQuantization& afps_quantization;
  std::vector<const DecodedTile*> references;  // by reference index, nullptr where unknown
  std::vector<int64_t> reference_orders;       // their frames' order counts, -1 where unknown
  std::vector<uint64_t> reference_decode_indices;
  PatchArea tile_area;
  uint32_t block = 1;             // patch packing block size
  uint32_t size_x_quantizer = 1;  // of attribute patch sizes
  bool placement_only = false;    // AtlasDecoder::Options
  int64_t predictor = 0;          // the patch index the next predicted patch counts from
};

// The lifting offsets of an inter or merge patch: the reference patch's plus the coded deltas
// (the reference's first iteration's for every iteration when the patch has more iterations).
void predict_lifting_offsets(const MeshPatch& ref, const std::vector<LiftingOffsetDelta>& deltas,
                             unsigned iterations, LiftingParameters& out) {
  const unsigned ref_iterations =
      static_cast<unsigned>(std::max(0, ref.subdivision_iteration_count));
  out.offset_numerator.assign(iterations, 0);
  out.offset_denominator_minus1.assign(iterations, 0);
  out.offset.assign(iterations, 0);
  for (unsigned i = 0; i < iterations; ++i) {
    const unsigned from = iterations > ref_iterations ? 0 : i;
    const bool known = ref_iterations != 0;  // a reference without iterations predicts 0
    const int32_t num = known ? element_at(ref.lifting.offset_numerator, from) : 0;
    const int32_t den = known ? element_at(ref.lifting.offset_denominator_minus1, from) : 0;
    const LiftingOffsetDelta d = element_at(deltas, i);
    out.offset_numerator[i] = wrapped_sum(num, d.lifting_offset_delta_values_numerator);
    out.offset_denominator_minus1[i] = wrapped_sum(den, d.lifting_offset_delta_values_denominator);
    const int64_t divisor = int64_t{out.offset_denominator_minus1[i]} + 1;
    out.offset[i] =
        divisor != 0 ? static_cast<double>(out.offset_numerator[i]) / static_cast<double>(divisor)
                     : 0;
  }
}

void predict_directional_lifting(const MeshPatch& ref, const DirectionalLiftingDelta& d,
                                 LiftingParameters& out) {
  out.directional = true;
  out.mean_numerator =
      wrapped_sum(ref.lifting.mean_numerator, d.directional_lifting_delta_mean_num);
  out.mean_denominator =
      wrapped_sum(ref.lifting.mean_denominator, d.directional_lifting_delta_mean_deno);
  out.std_numerator = wrapped_sum(ref.lifting.std_numerator, d.directional_lifting_delta_std_num);
  out.std_denominator =
      wrapped_sum(ref.lifting.std_denominator, d.directional_lifting_delta_std_deno);
  out.mean = out.mean_denominator != 0 ? static_cast<double>(out.mean_numerator) /
                                             static_cast<double>(out.mean_denominator)
                                       : 0;
  out.std_deviation = out.std_denominator != 0 ? static_cast<double>(out.std_numerator) /
                                                     static_cast<double>(out.std_denominator)
                                               : 0;
}

// The weights of a patch that codes no lifting transform parameters: the AFPS's where it codes
// them, else the ASPS's.
void inherited_lifting_weights(const TileContext& c, LiftingParameters& out) {
  const AfpsVdmcExtension& afve = c.afps.vdmc;
  if (afve.afve_transform_parameters_present_flag)
    derive_lifting_weights(afve.lifting, afve.afve_subdivision_iteration_count, out);
  else
    derive_lifting_weights(c.asps.vdmc.lifting, c.asps.vdmc.asve_subdivision_iteration_count, out);
}

void copy_iq_offsets(const std::vector<VdmcIqOffset>& coded, unsigned lods, unsigned components,
                     MeshPatch& p) {
  p.inverse_quantization_offsets.assign(lods, {});
  size_t x = 0;
  for (unsigned i = 0; i < lods; ++i)
    for (unsigned j = 0; j < components && j < 3; ++j)
      for (unsigned k = 0; k < 3; ++k, ++x) {
        const VdmcIqOffset o = element_at(coded, x);
        // The model holds them in 8 bits.
        p.inverse_quantization_offsets[i][j][k] = {
            static_cast<int8_t>(o.iq_offset_sign), static_cast<int8_t>(o.iq_offset_first_precision),
            static_cast<int8_t>(o.iq_offset_second_precision)};
      }
}

// I_INTRA and P_INTRA patches of geometry tiles.
MeshPatch intra_patch(const MeshPatchDataUnit& m, const TileContext& c) {
  const AspsVdmcExtension& asve = c.asps.vdmc;
  const AfpsVdmcExtension& afve = c.afps.vdmc;
  MeshPatch p;
  p.submesh_id = m.mdu_submesh_id;
  p.displacement_id = m.mdu_displacement_id;
  p.lod_idx = asve.asve_lod_patches_enable_flag ? m.mdu_lod_idx : 0;
  if (!asve.asve_displacement_id_present_flag)
    p.geometry = {m.mdu_geometry_2d_pos_x * c.block, m.mdu_geometry_2d_pos_y * c.block,
                  (m.mdu_geometry_2d_size_x_minus1 + 1) * c.block,
                  (m.mdu_geometry_2d_size_y_minus1 + 1) * c.block};
  if (c.placement_only) return p;
  p.attribute.assign(asve.attribute_nominal_frame_size_count(), PatchArea{});
  if (p.lod_idx == 0) {
    const unsigned count = m.mdu_subdivision_iteration_count;
    p.subdivision_iteration_count = static_cast<int32_t>(count);
    for (unsigned it = 0; it < count; ++it)
      p.subdivision_method.push_back(m.mdu_subdivision_method_present_flag
                                         ? m.mdu_subdivision_method[it]
                                         : afps_subdivision_method(c.afps, c.asps, it));
    if (asve.asve_edge_based_subdivision_flag && count != 0)
      p.subdivision_min_edge_length = m.mdu_edge_based_subdivision_flag
                                          ? m.mdu_subdivision_min_edge_length
                                          : afps_subdivision_min_edge_length(c.afps, c.asps);
    p.displacement_coordinate_system = m.mdu_displacement_coordinate_system;
    p.transform_method = m.mdu_transform_method;
    if (p.transform_method > 0) {
      LiftingParameters& l = p.lifting;
      if (m.mdu_lifting_offset_present_flag) {
        for (const MduLiftingOffset& o : m.lifting_offsets) {
          l.offset_numerator.push_back(o.mdu_lifting_offset_values_numerator);
          l.offset_denominator_minus1.push_back(
              static_cast<int32_t>(o.mdu_lifting_offset_values_denominator_minus1));
          l.offset.push_back(
              static_cast<double>(o.mdu_lifting_offset_values_numerator) /
              static_cast<double>(o.mdu_lifting_offset_values_denominator_minus1 + 1));
        }
      }
      const VdmcLiftingTransformParameters& ltp =
          m.mdu_transform_parameters_present_flag && m.lifting ? *m.lifting.get()
                                                               : afps_lifting(c.afps, c.asps);
      if (asve.asve_directional_lifting_present_flag) {
        l.directional = true;
        const double deno = ltp.vltp_directional_lifting_scale_denominator_minus1 + 1.0;
        l.directional_scale[0] = ltp.vltp_directional_lifting_scale1 / deno;
        l.directional_scale[1] =
            l.directional_scale[0] + ltp.vltp_directional_lifting_delta_scale2 / deno;
        l.directional_scale[2] =
            l.directional_scale[1] + ltp.vltp_directional_lifting_delta_scale3 / deno;
        l.mean_numerator = m.mdu_directional_lifting_mean_num;
        l.mean_denominator = static_cast<int32_t>(m.mdu_directional_lifting_mean_deno_minus1 + 1);
        l.std_numerator = static_cast<int32_t>(m.mdu_directional_lifting_std_num);
        l.std_denominator = static_cast<int32_t>(m.mdu_directional_lifting_std_deno_minus1 + 1);
        l.mean = static_cast<double>(l.mean_numerator) / static_cast<double>(l.mean_denominator);
        l.std_deviation =
            static_cast<double>(l.std_numerator) / static_cast<double>(l.std_denominator);
      }
      if (m.mdu_transform_parameters_present_flag && m.lifting)
        derive_lifting_weights(*m.lifting.get(), count, l);
      else
        inherited_lifting_weights(c, l);
    }
    // The quantization parameters of the patch, else of the AFPS, else of the ASPS.
    p.inverse_quantization_skip = !m.mdu_quantization_present_flag &&
                                  !afve.afve_quantization_parameters_present_flag &&
                                  !asve.asve_quantization_parameters_present_flag;
    if (m.mdu_quantization_present_flag && m.quantization)
      p.quantization =
          derive_quantization(*m.quantization.get(), 2, count + 1, true, c.asps,
                              &c.afps_quantization, afve.afve_subdivision_iteration_count + 1u);
    else
      p.quantization = afve.afve_quantization_parameters_present_flag ? c.afps_quantization
                                                                      : c.asps_quantization;
    if (asve.asve_inverse_quantization_offset_present_flag &&
        m.mdu_inverse_quantization_offset_enable_flag) {
      p.inverse_quantization_offset = true;
      copy_iq_offsets(m.iq_offsets, count + 1, asve.displacement_components(), p);
    }
  }
  // The model takes one level per LoD patch, whatever the displacement ids.
  const size_t levels = asve.asve_lod_patches_enable_flag
                            ? 1
                            : static_cast<size_t>(p.subdivision_iteration_count) + 1;
  for (size_t i = 0; i < levels; ++i) {
    const MduBlock b = element_at(m.blocks, i);
    p.block_count.push_back(b.mdu_block_count);
    p.last_pos_in_block.push_back(b.mdu_last_pos_in_block);
  }
  if (p.lod_idx == 0 && asve.asve_projection_texcoord_enable_flag) {
    const int submesh = afve.submesh_index(p.submesh_id);
    if (submesh >= 0 &&
        element_at(afve.afve_projection_texcoord_present_flag, static_cast<size_t>(submesh)) &&
        m.texture_projection)
      decode_texture_projection(*m.texture_projection.get(), c.asps, p.projection);
  }
  return p;
}

// Intra patches of attribute tiles: their area in each attribute frame.
MeshPatch attribute_patch(const MeshPatchDataUnit& m, const TileContext& c) {
  const AspsVdmcExtension& asve = c.asps.vdmc;
  MeshPatch p;
  p.submesh_id = m.mdu_submesh_id;
  p.attribute.assign(asve.attribute_nominal_frame_size_count(), PatchArea{});
  for (size_t a = 0; a < p.attribute.size(); ++a) {
    if (element_at(asve.asve_attribute_subtexture_enabled_flag, a)) {
      // The model scales both sizes by the X quantizer.
      p.attribute[a] = {m.mdu_attributes_2d_pos_x * c.block, m.mdu_attributes_2d_pos_y * c.block,
                        (m.mdu_attributes_2d_size_x_minus1 + 1) * c.size_x_quantizer,
                        (m.mdu_attributes_2d_size_y_minus1 + 1) * c.size_x_quantizer};
    } else {
      p.attribute[a] = {0, 0, c.tile_area.width, c.tile_area.height};
    }
  }
  return p;
}

MeshPatch inter_patch(const InterMeshPatchDataUnit& m, const MeshPatch& ref, const TileContext& c) {
  const AspsVdmcExtension& asve = c.asps.vdmc;
  MeshPatch p = ref;
  if (!asve.asve_displacement_id_present_flag) {
    const int64_t b = c.block;
    p.geometry = {add(ref.geometry.x, m.imdu_2d_delta_pos_x * b),
                  add(ref.geometry.y, m.imdu_2d_delta_pos_y * b),
                  add(ref.geometry.width, m.imdu_2d_delta_size_x * b),
                  add(ref.geometry.height, m.imdu_2d_delta_size_y * b)};
  }
  if (c.placement_only) return p;
  if (m.imdu_lod_idx == 0) {
    // Subdivision, coordinate system and transform method are the reference patch's.
    const unsigned count = m.imdu_subdivision_iteration_count;
    if (p.transform_method > 0) {
      LiftingParameters& l = p.lifting;
      if (asve.asve_lifting_offset_present_flag && m.imdu_lifting_offset_present_flag)
        predict_lifting_offsets(ref, m.lifting_offsets, count, l);
      if (asve.asve_directional_lifting_present_flag)
        predict_directional_lifting(ref, m.directional_lifting, l);
      if (m.imdu_transform_method == VDMC_TRANSFORM_LINEAR_LIFTING &&
          (m.imdu_transform_method_present_flag || m.imdu_transform_parameters_present_flag ||
           m.imdu_subdivision_iteration_count_present_flag)) {
        derive_lifting_weights(m.lifting ? *m.lifting.get() : VdmcLiftingTransformParameters{},
                               count, l);
      } else {
        inherited_lifting_weights(c, l);
      }
    }
    p.inverse_quantization_offset = asve.asve_inverse_quantization_offset_present_flag &&
                                    m.imdu_inverse_quantization_offset_enable_flag;
    if (p.inverse_quantization_offset)
      copy_iq_offsets(m.iq_offsets, count + 1, asve.displacement_components(), p);
  }
  const size_t levels = asve.asve_lod_patches_enable_flag
                            ? 1
                            : static_cast<size_t>(p.subdivision_iteration_count) + 1;
  p.block_count.resize(levels, 0);
  p.last_pos_in_block.resize(levels, 0);
  for (size_t i = 0; i < levels; ++i) {
    const ImduBlock d = element_at(m.blocks, i);
    p.block_count[i] = add(element_at(ref.block_count, i), d.imdu_delta_block_count);
    p.last_pos_in_block[i] =
        add(element_at(ref.last_pos_in_block, i), d.imdu_delta_last_pos_in_block);
  }
  if (asve.asve_projection_texcoord_enable_flag && m.imdu_lod_idx == 0 &&
      m.imdu_texture_projection_present_flag && m.texture_projection)
    decode_texture_projection_inter(*m.texture_projection.get(), c.asps, ref.projection,
                                    p.projection);
  return p;
}

MeshPatch merge_patch(const MergeMeshPatchDataUnit& m, const MeshPatch& ref, const TileContext& c) {
  const AspsVdmcExtension& asve = c.asps.vdmc;
  MeshPatch p = ref;
  if (c.placement_only) return p;
  const unsigned count = m.mmdu_subdivision_iteration_count;
  if (p.transform_method > 0) {
    if (asve.asve_lifting_offset_present_flag && m.mmdu_lifting_offset_present_flag)
      predict_lifting_offsets(ref, m.lifting_offsets, count, p.lifting);
    if (asve.asve_directional_lifting_present_flag)
      predict_directional_lifting(ref, m.directional_lifting, p.lifting);
    if (asve.asve_projection_texcoord_enable_flag && m.mmdu_texture_projection_present_flag &&
        m.texture_projection)
      decode_texture_projection_merge(*m.texture_projection.get(), p.projection);
  }
  p.inverse_quantization_offset = asve.asve_inverse_quantization_offset_present_flag &&
                                  m.mmdu_inverse_quantization_offset_enable_flag;
  if (p.inverse_quantization_offset)
    copy_iq_offsets(m.iq_offsets, count + 1, asve.displacement_components(), p);
  return p;
}

bool is_attribute_tile(uint32_t type) {
  return type == I_TILE_ATTR || type == P_TILE_ATTR || type == SKIP_TILE_ATTR;
}

}  // namespace

const AtlasSequenceParameterSet* AtlasDecoder::asps(uint32_t id) const {
  return id < asps_.size() ? asps_[id].get() : nullptr;
}
const AtlasFrameParameterSet* AtlasDecoder::afps(uint32_t id) const {
  return id < afps_.size() ? afps_[id].get() : nullptr;
}

Status AtlasDecoder::decode(const NalUnit& nal) {
  if (!nal.rbsp_parsed || !nal.status.ok()) return {};
  if (const auto* s = std::get_if<AtlasSequenceParameterSet>(&nal.structure)) {
    const uint32_t id = s->asps_atlas_sequence_parameter_set_id;
    if (id >= asps_.size()) return fail("ASPS id " + std::to_string(id) + " is beyond 15");
    asps_[id] = std::make_shared<const AtlasSequenceParameterSet>(*s);
    for (auto& l : layouts_) l.reset();
    const AspsVdmcExtension& asve = s->vdmc;
    asps_quantization_[id] =
        asve.asve_quantization_parameters_present_flag
            ? derive_quantization(asve.quantization, 0, asve.asve_subdivision_iteration_count + 1u,
                                  true, *s, nullptr, 0)
            : DisplacementQuantization{};
    return {};
  }
  if (const auto* f = std::get_if<AtlasFrameParameterSet>(&nal.structure)) {
    const uint32_t id = f->afps_atlas_frame_parameter_set_id;
    if (id >= afps_.size()) return fail("AFPS id " + std::to_string(id) + " is beyond 63");
    afps_[id] = std::make_shared<const AtlasFrameParameterSet>(*f);
    layouts_[id].reset();
    const AtlasSequenceParameterSet* s = asps(f->afps_atlas_sequence_parameter_set_id);
    afps_quantization_[id] = {};
    if (s && s->vdmc.asve_quantization_parameters_present_flag) {
      const AfpsVdmcExtension& afve = f->vdmc;
      afps_quantization_[id] = derive_quantization(
          afps_quantization(*f, *s), 1, afve.afve_subdivision_iteration_count + 1u,
          afve.afve_quantization_parameters_present_flag, *s,
          &asps_quantization_[f->afps_atlas_sequence_parameter_set_id],
          s->vdmc.asve_subdivision_iteration_count + 1u);
    }
    return {};
  }
  if (const auto* layer = std::get_if<AtlasTileLayer>(&nal.structure))
    return decode_tile(*layer, nal.header.nal_unit_type);
  if (const auto* sei = std::get_if<SeiRbsp>(&nal.structure)) {
    const unsigned type = nal.header.nal_unit_type;
    std::vector<SeiMessage>* to = type == NAL_PREFIX_NSEI || type == NAL_PREFIX_ESEI ? &prefix_sei_
                                  : current_ ? &current_->sei
                                             : nullptr;
    if (to) to->insert(to->end(), sei->messages.begin(), sei->messages.end());
  }
  return {};
}

const AtlasDecoder::TileLayouts& AtlasDecoder::layouts(uint32_t afps_id,
                                                       const AtlasFrameParameterSet& afps,
                                                       const AtlasSequenceParameterSet& asps) {
  std::optional<TileLayouts>& slot = layouts_[afps_id];
  if (slot) return *slot;
  TileLayouts& l = slot.emplace();
  // More tiles than this are not placed (their patches still count).
  constexpr uint64_t kMaxTiles = uint64_t{1} << 16;
  auto build = [](const TileLayout& t, uint64_t width, uint64_t height,
                  std::vector<TileLayout::Rect>& rects,
                  std::vector<std::pair<uint32_t, size_t>>& ids) {
    if (t.tile_count() > kMaxTiles) return;
    rects = t.tile_rects(width, height);
    for (size_t i = 0; i < t.tile_id.size() && i < rects.size(); ++i)
      ids.emplace_back(t.tile_id[i], i);
    std::stable_sort(ids.begin(), ids.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
  };
  build(afps.tiles, asps.asps_frame_width, asps.asps_frame_height, l.geometry, l.geometry_ids);
  if (!afps.vdmc.attribute_tiles.empty() && !asps.vdmc.asve_attribute_frame_width.empty())
    build(afps.vdmc.attribute_tiles[0], asps.vdmc.asve_attribute_frame_width[0],
          asps.vdmc.asve_attribute_frame_height[0], l.attribute, l.attribute_ids);
  return l;
}

namespace {

// The index of tile `id` in a layout (a tile id given twice names its last tile), or SIZE_MAX.
size_t find_tile(const std::vector<std::pair<uint32_t, size_t>>& ids, uint32_t id) {
  auto it = std::upper_bound(ids.begin(), ids.end(), id,
                             [](uint32_t v, const auto& entry) { return v < entry.first; });
  if (it == ids.begin() || (--it)->first != id) return SIZE_MAX;
  return it->second;
}

}  // namespace

Status AtlasDecoder::decode_tile(const AtlasTileLayer& layer, unsigned nal_unit_type) {
  const AtlasTileHeader& ath = layer.header;
  const AtlasFrameParameterSet* f = afps(ath.ath_atlas_frame_parameter_set_id);
  const AtlasSequenceParameterSet* s = f ? asps(f->afps_atlas_sequence_parameter_set_id) : nullptr;
  if (!f || !s)
    return fail("tile " + std::to_string(ath.ath_id) + ": its AFPS " +
                std::to_string(ath.ath_atlas_frame_parameter_set_id) + " or its ASPS is missing");
  const bool vdmc = s->asps_vdmc_extension_present_flag;

  // The frame: its order count and index over the stream.
  const uint32_t lsb = ath.ath_atlas_frm_order_cnt_lsb;
  if (!current_ || order_.starts_frame(lsb)) {
    if (current_) finish_frame();
    const FrameOrder o = order_.start(lsb, s->afoc_lsb_bits(), restarts_order_count(nal_unit_type),
                                      f->afps_atlas_sequence_parameter_set_id);
    auto frame = std::make_shared<DecodedAtlasFrame>();
    frame->atlas_id = atlas_id_;
    frame->decode_index = o.decode_index;
    frame->order = o.order;
    frame->frame_index = o.frame_index;
    frame->nal_unit_type = nal_unit_type;
    frame->asps_id = f->afps_atlas_sequence_parameter_set_id;
    frame->afps_id = ath.ath_atlas_frame_parameter_set_id;
    frame->asps = asps_[frame->asps_id];
    frame->afps = afps_[frame->afps_id];
    frame->sei = std::move(prefix_sei_);
    prefix_sei_.clear();
    for (const SeiMessage& m : frame->sei) {
      const auto* v = std::get_if<VdmcRegisteredSei>(&m.payload.data);
      if (!v || !std::holds_alternative<Zippering>(v->payload)) continue;
      frame->zippering = std::get<Zippering>(v->payload);
      persistent_zippering_.reset();
      if (frame->zippering->zp_persistence_flag) persistent_zippering_ = frame->zippering;
      break;
    }
    if (!frame->zippering && persistent_zippering_) {
      frame->zippering = persistent_zippering_;
      frame->zippering_persisted = true;
    }
    current_ = std::move(frame);
  }
  DecodedAtlasFrame& frame = *current_;
  Status status;

  DecodedTile tile;
  tile.tile_id = ath.ath_id;
  tile.type = ath.ath_type;
  tile.afps_id = ath.ath_atlas_frame_parameter_set_id;
  tile.afps = afps_[tile.afps_id];
  tile.attribute = vdmc && is_attribute_tile(ath.ath_type);
  if (!vdmc && !options_.placement_only) tile.vpcc_layer = std::make_shared<AtlasTileLayer>(layer);
  const TileLayouts& l = layouts(tile.afps_id, *f, *s);
  const size_t in_layout = find_tile(tile.attribute ? l.attribute_ids : l.geometry_ids, ath.ath_id);
  if (in_layout == SIZE_MAX) {
    tile.index = DecodedTile::kUnknownTile;
    status = fail("tile id " + std::to_string(ath.ath_id) + " is not in the AFPS's tile layout");
  } else {
    tile.index = static_cast<uint32_t>(in_layout + (tile.attribute ? f->tiles.tile_count() : 0));
    const TileLayout::Rect& r = (tile.attribute ? l.attribute : l.geometry)[in_layout];
    tile.area = PatchArea{static_cast<uint32_t>(r.x), static_cast<uint32_t>(r.y),
                          static_cast<uint32_t>(r.width), static_cast<uint32_t>(r.height)};
  }
  tile.origins.reserve(layer.data.patch_count());
  if (vdmc) tile.patches.reserve(layer.data.patch_count());
  tile.patch_modes.assign(
      layer.data.atdu_patch_mode.begin(),
      layer.data.atdu_patch_mode.begin() + static_cast<std::ptrdiff_t>(layer.data.patch_count()));

  const uint32_t block = uint32_t{1} << s->asps_log2_patch_packing_block_size;
  TileContext c{*s,
                *f,
                ath,
                asps_quantization_[frame.asps_id],
                afps_quantization_[tile.afps_id],
                {},
                {},
                {},
                tile.area.value_or(PatchArea{0, 0, 0, 0}),
                block,
                s->asps_patch_size_quantizer_present_flag
                    ? uint32_t{1} << ath.ath_patch_size_x_info_quantizer
                    : block,
                options_.placement_only};
  // The reference atlas frame list (8.2.3.2): short-term entries step back from the current
  // frame index, long-term entries name a frame by its order count's LSBs. The co-located tile:
  // the same tile id (the last one of that id).
  const RefListStruct& list = ath.active_ref_list(*s);
  int64_t previous = static_cast<int64_t>(frame.frame_index);
  const int64_t max_lsb = int64_t{1} << s->afoc_lsb_bits();
  for (uint32_t i = 0; i < list.num_ref_entries && i < list.st_ref_atlas_frame_flag.size(); ++i) {
    const DecodedAtlasFrame* rf = nullptr;
    if (list.st_ref_atlas_frame_flag[i]) {
      previous -= (list.straf_entry_sign_flag[i] ? 1 : -1) * int64_t{list.abs_delta_afoc_st[i]};
      for (const auto& r : references_)
        if (static_cast<int64_t>(r->frame_index) == previous) rf = r.get();
    } else {
      for (const auto& r : references_)
        if (((r->order % max_lsb) + max_lsb) % max_lsb == int64_t{element_at(list.afoc_lsb_lt, i)})
          rf = r.get();
    }
    const DecodedTile* t = nullptr;
    if (rf)
      for (auto it = rf->tiles.rbegin(); it != rf->tiles.rend() && !t; ++it)
        if (it->tile_id == tile.tile_id) t = &*it;
    c.references.push_back(t);
    c.reference_orders.push_back(rf ? rf->order : -1);
    c.reference_decode_indices.push_back(rf ? rf->decode_index : 0);
  }
  // The origin of a predicted patch, and the reference patch when it is known.
  auto origin = [&](unsigned ref_index, int64_t patch) {
    PatchOrigin o{static_cast<int32_t>(ref_index), patch, -1};
    const DecodedTile* t = ref_index < c.references.size() ? c.references[ref_index] : nullptr;
    if (t && patch >= 0 && static_cast<uint64_t>(patch) < t->patch_count()) {
      o.ref_order = c.reference_orders[ref_index];
      o.ref_decode_index = c.reference_decode_indices[ref_index];
    }
    tile.origins.push_back(o);
    return t && o.ref_order >= 0 ? t : nullptr;
  };
  auto unknown = [&](const char* kind, const PatchOrigin& o) {
    if (status.ok())
      status = fail("tile " + std::to_string(ath.ath_id) + " of atlas frame " +
                    std::to_string(frame.frame_index) + ": a " + kind + " patch names patch " +
                    std::to_string(o.ref_patch) + " of reference index " +
                    std::to_string(o.ref_index) + ", which is not known");
  };

  if (ath.is_skip()) {
    // A skip tile repeats its first reference frame's co-located tile.
    const DecodedTile* t = c.references.empty() ? nullptr : c.references[0];
    if (!t) status = fail("skip tile " + std::to_string(ath.ath_id) + " has no reference tile");
    for (size_t p = 0; t && p < t->patch_count(); ++p) (void)origin(0, static_cast<int64_t>(p));
    if (t) {
      tile.patches = t->patches;
      tile.vpcc_patches = t->vpcc_patches;
    }
  } else if (!vdmc) {
    VpccTileState state;
    if (ath.ath_type != I_TILE)  // the patches of an intra tile predict from none
      for (const DecodedTile* t : c.references)
        state.references.push_back(t ? &t->vpcc_patches : nullptr);
    const AtlasTileContext ctx{*s, *f, ath, nal_unit_type};
    state.patches.reserve(layer.data.vpcc.size());
    for (size_t p = 0; p < layer.data.vpcc.size(); ++p) {
      const VpccPatch& patch = layer.data.vpcc[p];
      if (const auto* i = std::get_if<InterPatchDataUnit>(&patch))
        (void)origin(i->ipdu_ref_index, state.pred_patch_idx + i->ipdu_patch_index);
      else if (const auto* m = std::get_if<MergePatchDataUnit>(&patch))
        (void)origin(m->mpdu_ref_index, static_cast<int64_t>(p));
      else if (std::holds_alternative<SkipPatchDataUnit>(patch))
        (void)origin(0, static_cast<int64_t>(p));
      else
        tile.origins.push_back({});
      (void)vpcc_derive_patch_2d(state, patch, static_cast<unsigned>(p), ctx);
    }
    tile.vpcc_patches = std::move(state.patches);
  } else {
    auto predicted = [&](unsigned ref_index, int64_t index, const char* kind) -> const MeshPatch* {
      const DecodedTile* t = origin(ref_index, index);
      if (!t) unknown(kind, tile.origins.back());
      return t ? &t->patches[static_cast<size_t>(index)] : nullptr;
    };
    for (const VdmcPatch& patch : layer.data.vdmc) {
      if (const auto* m = std::get_if<MeshPatchDataUnit>(&patch)) {
        tile.origins.push_back({});
        tile.patches.push_back(tile.attribute ? attribute_patch(*m, c) : intra_patch(*m, c));
      } else if (const auto* i = std::get_if<InterMeshPatchDataUnit>(&patch)) {
        const int64_t index = c.predictor + i->imdu_patch_index;
        c.predictor = index + 1;
        const MeshPatch* r = predicted(i->imdu_ref_index, index, "inter");
        tile.patches.push_back(r ? inter_patch(*i, *r, c) : MeshPatch{});
      } else if (const auto* g = std::get_if<MergeMeshPatchDataUnit>(&patch)) {
        const MeshPatch* r = predicted(g->mmdu_ref_index, c.predictor++, "merge");
        tile.patches.push_back(r ? merge_patch(*g, *r, c) : MeshPatch{});
      } else if (std::holds_alternative<SkipMeshPatchDataUnit>(patch)) {
        const MeshPatch* r = predicted(0, c.predictor++, "skip");
        tile.patches.push_back(r ? *r : MeshPatch{});
      } else {
        tile.origins.push_back({});
        tile.patches.emplace_back();
      }
    }
  }
  frame.tiles.push_back(std::move(tile));
  return status;
}

void AtlasDecoder::finish_frame() {
  if (!current_) return;
  std::shared_ptr<const DecodedAtlasFrame> done = std::move(current_);
  references_.push_back(done);
  if (references_.size() > kReferenceFrames) references_.pop_front();
  done_.push_back(std::move(done));
}

void AtlasDecoder::flush() { finish_frame(); }

std::shared_ptr<const DecodedAtlasFrame> AtlasDecoder::pop_frame() {
  if (done_.empty()) return nullptr;
  std::shared_ptr<const DecodedAtlasFrame> f = std::move(done_.front());
  done_.pop_front();
  return f;
}

}  // namespace v3c::decoder
