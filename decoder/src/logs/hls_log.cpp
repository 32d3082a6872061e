#include "v3c/decoder/logs/hls_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>

#include "../atlas/vdmc_parameters.hpp"
#include "little_endian.hpp"
#include "v3c/decoder/md5.hpp"

namespace v3c::decoder {
namespace {

void put_float(std::vector<uint8_t>& out, float value) {
  put(out, std::bit_cast<uint32_t>(value), 4);
}

int64_t lod_delta(const VdmcQuantizationParameters& q, size_t lod, size_t k) {
  if (lod >= q.vqp_lod_delta_quantization_parameter_value.size()) return 0;
  const auto& value = q.vqp_lod_delta_quantization_parameter_value[lod];
  const auto& sign = q.vqp_lod_delta_quantization_parameter_sign[lod];
  if (k >= value.size()) return 0;
  return (k < sign.size() && sign[k] ? -1 : 1) * int64_t{value[k]};
}

// The quantisation block: per component the QP of each of `count` levels of detail (the model
// writes `count`, not count + 1) and the log2 LoD inverse scale, then the direct flag and the
// bit-depth offset. `qp(i, k)` gives the derived QP.
template <class Qp>
void put_quantization(std::vector<uint8_t>& out, const VdmcQuantizationParameters& q,
                      unsigned count, unsigned components, Qp qp) {
  for (unsigned k = 0; k < components; ++k) {
    for (unsigned i = 0; i < count; ++i) put(out, static_cast<uint64_t>(qp(i, k)));
    // With per-LoD quantisation the model's scales are zero.
    put(out, !q.vqp_lod_quantization_flag && k < q.vqp_log2_lod_inverse_scale.size()
                 ? q.vqp_log2_lod_inverse_scale[k]
                 : 0);
  }
  put(out, q.vqp_direct_quantization_enabled_flag);
  if (!q.vqp_direct_quantization_enabled_flag)
    put(out, static_cast<uint64_t>(int64_t{q.vqp_bit_depth_offset}), 2);
}

// The lifting weights as the model keeps them, in float: the valence flag (1 where not read),
// then per level the prediction weight (1 unless adaptive) and the update weight (0 when
// skipped, level 0's unless adaptive).
void put_lifting(std::vector<uint8_t>& out, const VdmcLiftingTransformParameters& l, unsigned count,
                 unsigned written) {
  std::vector<float> update(count, 0), prediction(count, 0);
  for (unsigned i = 0; i < count; ++i) {
    if (!l.vltp_skip_update_flag) {
      for (unsigned k = 0; k < count; ++k) {
        const bool own = l.vltp_adaptive_update_weight_flag || k == 0;
        update[k] = own && k < l.vltp_lifting_update_weight_numerator.size()
                        ? static_cast<float>(
                              double(l.vltp_lifting_update_weight_numerator[k]) /
                              (double(l.vltp_lifting_update_weight_denominator_minus1[k]) + 1.0))
                        : update[0];
      }
    }
    prediction[i] =
        l.vltp_adaptive_prediction_weight_flag &&
                i < l.vltp_lifting_prediction_weight_numerator.size()
            ? static_cast<float>(
                  double(l.vltp_lifting_prediction_weight_numerator[i]) /
                  (double(l.vltp_lifting_prediction_weight_denominator_minus1[i]) + 1.0))
            : 1.0F;
  }
  put(out, l.vltp_skip_update_flag ? 1 : l.vltp_valence_update_weight_flag);
  for (unsigned i = 0; i < written; ++i) {
    put_float(out, i < count ? prediction[i] : 0.0F);
    put_float(out, i < count ? update[i] : 0.0F);
  }
}

void asps_bytes(std::vector<uint8_t>& out, const AtlasSequenceParameterSet& asps) {
  put(out, asps.asps_frame_width, 4);
  put(out, asps.asps_frame_height & 0xFFFF, 4);  // the model keeps it in 16 bits
  put(out, asps.asps_geometry_3d_bit_depth_minus1);
  put(out, asps.asps_geometry_2d_bit_depth_minus1);
  put(out, asps.asps_map_count_minus1);
  put(out, asps.asps_max_number_projections_minus1);
  put(out, asps.asps_patch_precedence_order_flag);

  const AspsVdmcExtension& e = asps.vdmc;
  const unsigned count = e.asve_subdivision_iteration_count;
  const unsigned components = e.displacement_components();
  put(out, count);
  for (unsigned i = 0; i < count; ++i)
    put(out, i < e.asve_subdivision_method.size() ? e.asve_subdivision_method[i] : 0);
  put(out, e.asve_edge_based_subdivision_flag && count ? e.asve_subdivision_min_edge_length : 0, 2);
  put(out, e.asve_1d_displacement_flag);
  put(out, e.asve_interpolate_subdivided_normals_flag);
  put(out, e.asve_quantization_parameters_present_flag);
  if (e.asve_quantization_parameters_present_flag) {
    const VdmcQuantizationParameters& q = e.quantization;
    put_quantization(out, q, count, components, [&](unsigned i, unsigned k) -> int64_t {
      if (!q.vqp_lod_quantization_flag)
        return k < q.vqp_quantization_parameters.size() ? q.vqp_quantization_parameters[k] : 0;
      return int64_t{static_cast<int8_t>(e.asve_displacement_reference_qp_minus49)} + 49 +
             lod_delta(q, i, k);
    });
  }
  if (count) put(out, e.asve_transform_method);
  put(out, e.asve_lifting_offset_present_flag);
  put(out, e.asve_directional_lifting_present_flag);
  if (count && e.asve_transform_method == VDMC_TRANSFORM_LINEAR_LIFTING)
    put_lifting(out, e.lifting, count, count);
  put(out, e.asve_attribute_information_present_flag);
  if (e.asve_attribute_information_present_flag) {
    put(out, e.asve_attribute_frame_size_count);
    for (unsigned i = 0; i < e.attribute_nominal_frame_size_count(); ++i) {
      put(out, i < e.asve_attribute_frame_width.size() ? e.asve_attribute_frame_width[i] : 0, 4);
      put(out, i < e.asve_attribute_frame_height.size() ? e.asve_attribute_frame_height[i] : 0, 4);
      put(out, i < e.asve_attribute_subtexture_enabled_flag.size()
                   ? e.asve_attribute_subtexture_enabled_flag[i]
                   : 0);
    }
  }
  put(out, e.asve_displacement_id_present_flag);
  put(out, e.asve_lod_patches_enable_flag);
  put(out, e.asve_packing_method);
  put(out, e.asve_projection_texcoord_enable_flag);
  if (!e.asve_projection_texcoord_enable_flag) return;
  put(out, e.asve_projection_texcoord_mapping_attribute_index_present_flag);
  if (e.asve_projection_texcoord_mapping_attribute_index_present_flag)
    put(out, e.asve_projection_texcoord_mapping_attribute_index);
  put(out, e.asve_projection_texcoord_output_bit_depth_minus1);
  put(out, e.asve_projection_texcoord_bbox_bias_enable_flag);
  // As the model reads the u(40): its first 20 bits are the low half.
  const uint64_t coded = e.asve_projection_texcoord_upscale_factor_minus1;
  put(out, ((coded & 0xFFFFF) << 20) | (coded >> 20), 5);
  put(out, e.asve_projection_texcoord_log2_downscale_factor);
  put(out, e.asve_projection_raw_texcoord_present_flag);
  if (e.asve_projection_raw_texcoord_present_flag)
    put(out, e.asve_projection_raw_texcoord_bit_depth_minus1);
}

void afps_bytes(std::vector<uint8_t>& out, const AtlasSequenceParameterSet& asps,
                const AtlasFrameParameterSet& afps) {
  const TileLayout& t = afps.tiles;
  put(out, t.num_tiles_in_atlas_frame_minus1);
  const auto rects = t.tile_rects(asps.asps_frame_width, asps.asps_frame_height);
  uint64_t aux_offset = 0;
  for (uint32_t i = 0; i < t.tile_count(); ++i) {
    const TileLayout::Rect r = i < rects.size() ? rects[i] : TileLayout::Rect{};
    const uint64_t aux_height =
        asps.asps_auxiliary_video_enabled_flag && i < t.auxiliary_video_tile_row_height.size()
            ? uint64_t{t.auxiliary_video_tile_row_height[i]} * 64
            : 0;
    aux_offset += aux_height;  // as the model: including the tile's own
    for (uint64_t v : {r.x, r.y, r.width, r.height, aux_offset, aux_height}) put(out, v, 2);
    put(out, t.signalled_tile_id_flag && i < t.tile_id.size() ? t.tile_id[i] : i, 2);
  }

  const AspsVdmcExtension& a = asps.vdmc;
  const AfpsVdmcExtension& e = afps.vdmc;
  const unsigned count = e.afve_subdivision_iteration_count;
  put(out, count);
  for (unsigned i = 0; i < count; ++i) put(out, afps_subdivision_method(afps, asps, i));
  put(out, afps_subdivision_min_edge_length(afps, asps), 2);
  if (e.afve_quantization_parameters_present_flag) {
    const VdmcQuantizationParameters& q = e.quantization;
    const unsigned reference = a.asve_subdivision_iteration_count;
    // As the model: both steps from the AFPS's own deltas.
    auto asps_qp = [&](unsigned i, unsigned k) -> int64_t {
      if (!q.vqp_lod_quantization_flag)
        return k < q.vqp_quantization_parameters.size() ? q.vqp_quantization_parameters[k] : 0;
      return int64_t{static_cast<int8_t>(a.asve_displacement_reference_qp_minus49)} + 49 +
             lod_delta(q, i, k);
    };
    put_quantization(out, q, count, a.displacement_components(), [&](unsigned i, unsigned k) {
      if (!q.vqp_lod_quantization_flag) return asps_qp(i, k);
      return (count <= reference ? asps_qp(i, k) : asps_qp(0, k)) + lod_delta(q, i, k);
    });
  }
  put(out, e.afve_transform_method);
  if (e.afve_transform_method == VDMC_TRANSFORM_LINEAR_LIFTING &&
      e.afve_transform_method_present_flag)
    put_lifting(out, e.lifting, count, a.asve_subdivision_iteration_count);
  if (a.asve_attribute_information_present_flag) {
    auto put_tiles = [&](const TileLayout& l) {
      put(out, l.tile_count());
      for (uint32_t i = 0; i < l.tile_count(); ++i)
        put(out, i < l.tile_id.size() ? l.tile_id[i] : i, 2);
    };
    put(out, e.afve_consistent_tiling_across_attributes_flag);
    if (e.afve_consistent_tiling_across_attributes_flag) {
      put(out, e.afve_reference_attribute_idx);
      if (e.afve_reference_attribute_idx < e.attribute_tiles.size())
        put_tiles(e.attribute_tiles[e.afve_reference_attribute_idx]);
    } else {
      for (const TileLayout& l : e.attribute_tiles) put_tiles(l);
    }
  }
  const unsigned submeshes = e.afmi_num_submeshes_in_atlas_frame_minus1 + 1u;
  put(out, submeshes);
  for (unsigned i = 0; i < submeshes; ++i)
    put(out, i < e.afmi_submesh_id.size() ? e.afmi_submesh_id[i] : i, 2);
  if (!a.asve_projection_texcoord_enable_flag) return;
  for (unsigned i = 0; i < submeshes; ++i) {
    const bool present = i < e.afve_projection_texcoord_present_flag.size() &&
                         e.afve_projection_texcoord_present_flag[i];
    put(out, present);
    if (!present) continue;
    put(out, i < e.afve_projection_texcoord_width.size() ? e.afve_projection_texcoord_width[i] : 0,
        4);
    put(out,
        i < e.afve_projection_texcoord_height.size() ? e.afve_projection_texcoord_height[i] : 0, 4);
    put(out,
        i < e.afve_projection_texcoord_gutter.size() ? e.afve_projection_texcoord_gutter[i] : 0, 4);
  }
}

}  // namespace

std::vector<uint8_t> hls_bytes(const AtlasSequenceParameterSet& asps,
                               const AtlasFrameParameterSet& afps) {
  std::vector<uint8_t> out;
  asps_bytes(out, asps);
  afps_bytes(out, asps, afps);
  return out;
}

std::vector<uint8_t> zippering_bytes(const Zippering& z) {
  std::vector<uint8_t> out;
  put(out, z.zp_persistence_flag);
  put(out, z.zp_reset_flag);
  put(out, z.zp_instances_updated);
  for (const ZipperingInstance& n : z.instances) {
    put(out, n.zp_instance_index);
    put(out, n.zp_instance_cancel_flag);
    if (n.zp_instance_cancel_flag) continue;
    put(out, n.zp_method_type);
    const unsigned count = n.zp_number_of_submeshes_minus1 + 1u;
    if (n.zp_method_type == 1) {
      put(out, n.zp_max_match_distance);
      if (n.zp_max_match_distance == 0) continue;
      put(out, n.zp_send_distance_per_submesh);
      if (n.zp_send_distance_per_submesh) {
        put(out, n.zp_number_of_submeshes_minus1);
        for (const ZipperingSubmesh& m : n.submeshes) {
          put(out, m.zp_max_match_distance_per_submesh);
          if (m.zp_max_match_distance_per_submesh == 0) continue;
          put(out, m.zp_send_distance_per_border_point);
          if (!m.zp_send_distance_per_border_point) continue;
          put(out, m.zp_number_of_border_points);
          for (uint32_t d : m.zp_distance_per_border_point) put(out, d);
        }
        continue;
      }
      put(out, n.zp_send_distance_per_submesh_pair);
      if (!n.zp_send_distance_per_submesh_pair) continue;
      put(out, n.zp_linear_segmentation_flag);
      put(out, n.zp_number_of_submeshes_minus1);
      for (unsigned p = 0; p + 1 < count && p < n.submeshes.size(); ++p) {
        const auto& pairs = n.submeshes[p].zp_max_match_distance_per_submesh_pair;
        const size_t written = n.zp_linear_segmentation_flag ? 1 : count - p - 1;
        for (size_t t = 0; t < written; ++t) put(out, t < pairs.size() ? pairs[t] : 0);
      }
    } else if (n.zp_method_type == 2) {
      put(out, n.zp_method_for_unmatched_lods);
      put(out, n.zp_number_of_submeshes_minus1);
      put(out, n.zp_delta_flag);
      for (const ZipperingSubmesh& m : n.submeshes) put(out, m.zp_number_of_border_points);
      // The points an earlier point matched are not signalled, nor hashed.
      std::vector<std::vector<uint8_t>> matched(n.submeshes.size());
      for (size_t p = 0; p < n.submeshes.size(); ++p)
        matched[p].assign(n.submeshes[p].border_points.size(), 0);
      for (size_t p = 0; p < n.submeshes.size(); ++p)
        for (size_t b = 0; b < n.submeshes[p].border_points.size(); ++b) {
          if (matched[p][b]) continue;
          const ZipperingBorderPoint& e = n.submeshes[p].border_points[b];
          const uint32_t submesh = e.zp_border_point_match_submesh_index;
          put(out, static_cast<uint64_t>(n.zp_delta_flag
                                             ? int64_t{e.zp_border_point_match_submesh_index_delta}
                                             : int64_t{submesh}));
          if (submesh == count) continue;
          put(out, static_cast<uint64_t>(n.zp_delta_flag
                                             ? int64_t{e.zp_border_point_match_border_index_delta}
                                             : int64_t{e.zp_border_point_match_border_index}));
          if (submesh > p && submesh < matched.size() &&
              e.zp_border_point_match_border_index < matched[submesh].size())
            matched[submesh][e.zp_border_point_match_border_index] = 1;
        }
    } else if (n.zp_method_type == 3) {
      put(out, n.zp_number_of_submeshes_minus1);
      for (const ZipperingSubmesh& m : n.submeshes) {
        put(out, m.zp_crack_count_per_submesh);
        for (const auto& c : m.zp_boundary_index)
          for (uint32_t b : c) put(out, b);
      }
    }
  }
  return out;
}

HlsLogFrame hls_log_frame(const DecodedAtlasFrame& frame) {
  HlsLogFrame out;
  out.decode_index = frame.decode_index;
  for (const SeiMessage& m : frame.sei) {
    const SeiPayloadData& data = m.payload.data;
    const auto* v = std::get_if<VdmcRegisteredSei>(&data);
    if (v && std::holds_alternative<Zippering>(v->payload)) {
      out.lines.push_back("**********ZIPPERING_SEI***********");
      out.lines.push_back(fmt::format("SEI{:02}-{:02}MD5 = {}", m.payloadType, v->vdmcPayloadType,
                                      md5_hex(zippering_bytes(std::get<Zippering>(v->payload)))));
      continue;
    }
    // The other messages the model hashes into this log. It looks for the decoded atlas
    // information hash among the prefix messages, where it cannot be (a suffix message): never.
    const bool hashed = std::holds_alternative<ComponentCodecMapping>(data) ||
                        std::holds_alternative<AttributeTransformationParams>(data) ||
                        (v && !std::holds_alternative<ReservedSeiMessage>(v->payload));
    if (hashed && !out.unsupported)
      out.unsupported =
          fmt::format("its SEI message of payload type {} is not hashed yet", m.payloadType);
  }
  const DecodedTile* last = frame.tiles.empty() ? nullptr : &frame.tiles.back();
  const AtlasFrameParameterSet* afps = last && last->afps ? last->afps.get() : frame.afps.get();
  if (frame.asps && afps)
    out.lines.push_back(fmt::format("AtlasFrameIndex = {}, HLSMD5 = {}", frame.order,
                                    md5_hex(hls_bytes(*frame.asps, *afps))));
  return out;
}

}  // namespace v3c::decoder
