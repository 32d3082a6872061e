// The descriptors of vdmc_sei.hpp and their instantiations.
#include "v3c/syntax/sei/vdmc_sei.hpp"

#include "out_of_line_variant_members.hpp"

namespace v3c::sei_detail {

// Zippering method 1: distances, per submesh or per pair of submeshes.
template <class V, class N>
Status zippering_distances(V& v, N& n, unsigned k) {
  TRY(v.ue(Name("zp_max_match_distance", k), n.zp_max_match_distance));
  if (n.zp_max_match_distance == 0) return {};
  const unsigned bits = ceil_log2(uint64_t{n.zp_max_match_distance} + 1);
  TRY(v.u(1, Name("zp_send_distance_per_submesh", k), n.zp_send_distance_per_submesh));
  if (n.zp_send_distance_per_submesh) {
    TRY(v.u(6, Name("zp_number_of_submeshes_minus1", k), n.zp_number_of_submeshes_minus1));
    const unsigned count = n.zp_number_of_submeshes_minus1 + 1u;
    TRY(v.resize(n.submeshes, count, bits, "zp_number_of_submeshes_minus1"));
    for (unsigned p = 0; p < count; ++p) {
      auto& m = n.submeshes[p];
      TRY(v.u(bits, Name("zp_max_match_distance_per_submesh", k, p),
              m.zp_max_match_distance_per_submesh));
      if (m.zp_max_match_distance_per_submesh == 0) continue;
      TRY(v.u(1, Name("zp_send_distance_per_border_point", k, p),
              m.zp_send_distance_per_border_point));
      if (!m.zp_send_distance_per_border_point) continue;
      TRY(v.ue(Name("zp_number_of_border_points", k, p), m.zp_number_of_border_points));
      const unsigned point_bits = ceil_log2(uint64_t{m.zp_max_match_distance_per_submesh} + 1);
      TRY(v.resize(m.zp_distance_per_border_point, m.zp_number_of_border_points, point_bits,
                   "zp_number_of_border_points"));
      for (uint32_t b = 0; b < m.zp_number_of_border_points; ++b)
        TRY(v.u(point_bits, Name("zp_distance_per_border_point", k, p, b),
                m.zp_distance_per_border_point[b]));
    }
    return {};
  }
  TRY(v.u(1, Name("zp_send_distance_per_submesh_pair", k), n.zp_send_distance_per_submesh_pair));
  if (!n.zp_send_distance_per_submesh_pair) return {};
  TRY(v.u(1, Name("zp_linear_segmentation_flag", k), n.zp_linear_segmentation_flag));
  TRY(v.u(6, Name("zp_number_of_submeshes_minus1", k), n.zp_number_of_submeshes_minus1));
  const unsigned count = n.zp_number_of_submeshes_minus1 + 1u;
  TRY(v.resize(n.submeshes, count, 0, "zp_number_of_submeshes_minus1"));
  for (unsigned p = 0; p + 1 < count; ++p) {
    auto& m = n.submeshes[p];
    const unsigned pairs = n.zp_linear_segmentation_flag ? 1 : count - p - 1;
    TRY(v.resize(m.zp_max_match_distance_per_submesh_pair, pairs, bits,
                 "zp_number_of_submeshes_minus1"));
    for (unsigned t = 0; t < pairs; ++t)
      TRY(v.u(bits, Name("zp_max_match_distance_per_submesh_pair", k, p, t),
              m.zp_max_match_distance_per_submesh_pair[t]));
  }
  return {};
}

// Zippering method 2: for every border point not matched yet, the submesh and border point it
// matches (the derived ZipperingBorderPointMatchIndexFlag marks the points matched from an
// earlier submesh, which are not signalled again).
template <class V, class N>
Status zippering_matches(V& v, N& n, unsigned k) {
  TRY(v.ue(Name("zp_method_for_unmatched_lods", k), n.zp_method_for_unmatched_lods));
  TRY(v.u(6, Name("zp_number_of_submeshes_minus1", k), n.zp_number_of_submeshes_minus1));
  TRY(v.u(1, Name("zp_delta_flag", k), n.zp_delta_flag));
  const unsigned count = n.zp_number_of_submeshes_minus1 + 1u;
  const unsigned submesh_bits = ceil_log2(uint64_t{count} + 1);
  TRY(v.resize(n.submeshes, count, 1, "zp_number_of_submeshes_minus1"));
  // A point that is signalled takes at least one bit, and a match, which spares one later point,
  // at least two (two submesh index bits, or two se(v)): the points of all submeshes are at most
  // as many as the bits left.
  uint64_t budget = 0;
  if constexpr (V::reading) budget = v.bits_left();
  std::vector<std::vector<uint8_t>> matched(count);
  for (unsigned p = 0; p < count; ++p) {
    auto& m = n.submeshes[p];
    TRY(v.ue(Name("zp_number_of_border_points", k, p), m.zp_number_of_border_points));
    if constexpr (V::reading) {
      if (m.zp_number_of_border_points > budget)
        return v.fail("zp_number_of_border_points " + std::to_string(m.zp_number_of_border_points) +
                      " is more than the bits left can code");
      budget -= m.zp_number_of_border_points;
    }
    TRY(v.resize(m.border_points, m.zp_number_of_border_points, 1, "zp_number_of_border_points"));
    matched[p].assign(m.zp_number_of_border_points, 0);
  }
  for (unsigned p = 0; p < count; ++p) {
    auto& m = n.submeshes[p];
    int64_t prev_submesh = 0;
    int64_t prev_border = 0;
    for (uint32_t b = 0; b < m.zp_number_of_border_points; ++b) {
      if (matched[p][b]) continue;
      auto& e = m.border_points[b];
      int64_t submesh = 0;
      int64_t border = 0;
      const uint64_t at = v.file_bit();
      if (n.zp_delta_flag) {
        TRY(v.se(Name("zp_border_point_match_submesh_index_delta", k, p, b),
                 e.zp_border_point_match_submesh_index_delta));
        submesh = prev_submesh + e.zp_border_point_match_submesh_index_delta;
        prev_submesh = submesh;
        if (submesh < 0 || submesh > count)
          return v.fail_at(at, "zp_border_point_match_submesh_index " + std::to_string(submesh) +
                                   " names no submesh of " + std::to_string(count));
        TRY(v.infer(Name("zp_border_point_match_submesh_index", k, p, b),
                    e.zp_border_point_match_submesh_index, submesh));
        if (submesh == count) continue;
        TRY(v.se(Name("zp_border_point_match_border_index_delta", k, p, b),
                 e.zp_border_point_match_border_index_delta));
        border = prev_border + e.zp_border_point_match_border_index_delta;
        prev_border = border;
        if (border < 0 || border > std::numeric_limits<uint32_t>::max())
          return v.fail("zp_border_point_match_border_index " + std::to_string(border) +
                        " is out of range");
        TRY(v.infer(Name("zp_border_point_match_border_index", k, p, b),
                    e.zp_border_point_match_border_index, border));
      } else {
        TRY(v.u(submesh_bits, Name("zp_border_point_match_submesh_index", k, p, b),
                e.zp_border_point_match_submesh_index));
        submesh = e.zp_border_point_match_submesh_index;
        if (submesh > count)
          return v.fail_at(at, "zp_border_point_match_submesh_index " + std::to_string(submesh) +
                                   " names no submesh of " + std::to_string(count));
        if (submesh == count) continue;
        const uint32_t points =
            n.submeshes[static_cast<size_t>(submesh)].zp_number_of_border_points;
        if (points == 0)
          return v.fail_at(at, "zp_border_point_match_submesh_index " + std::to_string(submesh) +
                                   " names a submesh without border points");
        TRY(v.u(ceil_log2(points), Name("zp_border_point_match_border_index", k, p, b),
                e.zp_border_point_match_border_index));
        border = e.zp_border_point_match_border_index;
      }
      if (submesh <= p) continue;
      auto& target = matched[static_cast<size_t>(submesh)];
      if (static_cast<uint64_t>(border) < target.size()) {
        target[static_cast<size_t>(border)] = 1;
      } else {
        v.diagnose(Severity::error, "zippering-border-point",
                   "border point " + std::to_string(border) + " of submesh " +
                       std::to_string(submesh) + " does not exist (it has " +
                       std::to_string(target.size()) + ")");
      }
    }
  }
  return {};
}

// Zippering method 3: boundary triangles of the cracks of every submesh.
template <class V, class N>
Status zippering_cracks(V& v, N& n, unsigned k) {
  TRY(v.u(6, Name("zp_number_of_submeshes_minus1", k), n.zp_number_of_submeshes_minus1));
  const unsigned count = n.zp_number_of_submeshes_minus1 + 1u;
  TRY(v.resize(n.submeshes, count, 1, "zp_number_of_submeshes_minus1"));
  for (unsigned p = 0; p < count; ++p) {
    auto& m = n.submeshes[p];
    TRY(v.ue(Name("zp_crack_count_per_submesh", k, p), m.zp_crack_count_per_submesh));
    TRY(v.resize(m.zp_boundary_index, m.zp_crack_count_per_submesh, 3,
                 "zp_crack_count_per_submesh"));
    for (uint32_t c = 0; c < m.zp_crack_count_per_submesh; ++c)
      for (unsigned b = 0; b < 3; ++b)  // [k] is the instance index of the enclosing update
        TRY(v.ue(Name("zp_boundary_index", p, c, b), m.zp_boundary_index[c][b]));
  }
  return {};
}

}  // namespace v3c::sei_detail

namespace v3c {

template <class V, class S>
Status zippering(V& v, S& s) {
  auto scope = v.scope("zippering", "ISO/IEC 23090-29 F.2.3");
  TRY(v.u(1, "zp_persistence_flag", s.zp_persistence_flag));
  TRY(v.u(1, "zp_reset_flag", s.zp_reset_flag));
  TRY(v.u(8, "zp_instances_updated", s.zp_instances_updated));
  TRY(v.resize(s.instances, s.zp_instances_updated, 9, "zp_instances_updated"));
  for (unsigned i = 0; i < s.zp_instances_updated; ++i) {
    auto& n = s.instances[i];
    TRY(v.u(8, Name("zp_instance_index", i), n.zp_instance_index));
    const unsigned k = n.zp_instance_index;
    TRY(v.u(1, Name("zp_instance_cancel_flag", k), n.zp_instance_cancel_flag));
    if (n.zp_instance_cancel_flag) continue;
    TRY(v.ue(Name("zp_method_type", k), n.zp_method_type));
    if (n.zp_method_type == 1) TRY(sei_detail::zippering_distances(v, n, k));
    if (n.zp_method_type == 2) TRY(sei_detail::zippering_matches(v, n, k));
    if (n.zp_method_type == 3) TRY(sei_detail::zippering_cracks(v, n, k));
  }
  return {};
}

template <class V, class S>
Status submesh_soi_relationship_indication(V& v, S& s) {
  auto scope = v.scope("submesh_SOI_relationship_indication", "ISO/IEC 23090-29 F.2.4");
  TRY(v.u(1, "persistence_association_flag", s.persistence_association_flag));
  TRY(v.ue("number_of_active_scene_objects", s.number_of_active_scene_objects));
  TRY(v.ue("submesh_id_length_minus1", s.submesh_id_length_minus1));
  const unsigned object_bits = sei_detail::ceil_log2(s.number_of_active_scene_objects);
  const uint64_t id_bits = uint64_t{s.submesh_id_length_minus1} + 1;
  TRY(v.resize(s.objects, s.number_of_active_scene_objects, object_bits + 1,
               "number_of_active_scene_objects"));
  for (uint32_t i = 0; i < s.number_of_active_scene_objects; ++i) {
    auto& o = s.objects[i];
    TRY(v.u(object_bits, Name("soi_object_idx", i), o.soi_object_idx));
    TRY(v.ue(Name("number_of_submesh_included", i), o.number_of_submesh_included));
    TRY(v.resize(o.submesh_id, o.number_of_submesh_included, id_bits + 1,
                 "number_of_submesh_included"));
    TRY(v.resize(o.completely_included, o.number_of_submesh_included, 1,
                 "number_of_submesh_included"));
    for (uint32_t j = 0; j < o.number_of_submesh_included; ++j) {
      TRY(sei_detail::u_v(v, id_bits, Name("submesh_id", i, j), o.submesh_id[j]));
      TRY(v.u(1, Name("completely_included", i, j), o.completely_included[j]));
    }
  }
  return {};
}

template <class V, class S>
Status submesh_distortion_indication(V& v, S& s) {
  auto scope = v.scope("submesh_distortion_indication", "ISO/IEC 23090-29 F.2.5");
  TRY(v.ue("number_of_submesh_indicated_minus1", s.number_of_submesh_indicated_minus1));
  TRY(v.ue("submesh_id_length_minus1", s.submesh_id_length_minus1));
  const uint64_t id_bits = uint64_t{s.submesh_id_length_minus1} + 1;
  TRY(v.resize(s.submeshes, uint64_t{s.number_of_submesh_indicated_minus1} + 1, id_bits + 13,
               "number_of_submesh_indicated_minus1"));
  for (uint32_t i = 0; i <= s.number_of_submesh_indicated_minus1; ++i) {
    auto& m = s.submeshes[i];
    TRY(sei_detail::u_v(v, id_bits, Name("submesh_id", i), m.submesh_id));
    TRY(v.ue(Name("number_of_vertices_of_original_submesh", i),
             m.number_of_vertices_of_original_submesh));
    TRY(v.u(3, Name("subdivision_iteration_count", i), m.subdivision_iteration_count));
    TRY(v.ue(Name("number_of_distortion_indicated_minus1", i),
             m.number_of_distortion_indicated_minus1));
    TRY(v.resize(m.metrics, uint64_t{m.number_of_distortion_indicated_minus1} + 1, 8,
                 "number_of_distortion_indicated_minus1"));
    for (uint32_t j = 0; j <= m.number_of_distortion_indicated_minus1; ++j) {
      auto& d = m.metrics[j];
      TRY(v.u(8, Name("distortion_metrics_type", i, j), d.distortion_metrics_type));
      TRY(v.resize(d.distortion, m.subdivision_iteration_count, 1, "subdivision_iteration_count"));
      for (unsigned it = 0; it < m.subdivision_iteration_count; ++it)
        TRY(v.ue(Name("distortion", i, j, it), d.distortion[it]));
    }
  }
  return {};
}

template <class V, class S>
Status lod_extraction_information(V& v, S& s) {
  auto scope = v.scope("LoD_extraction_information", "ISO/IEC 23090-29 F.2.6");
  TRY(v.u(2, "lei_extractable_unit_type_idx", s.lei_extractable_unit_type_idx));
  TRY(v.u(6, "lei_number_of_submesh_minus1", s.lei_number_of_submesh_minus1));
  const unsigned type = s.lei_extractable_unit_type_idx;
  TRY(v.resize(s.submeshes, s.lei_number_of_submesh_minus1 + 1u, 4,
               "lei_number_of_submesh_minus1"));
  for (unsigned m = 0; m <= s.lei_number_of_submesh_minus1; ++m) {
    auto& e = s.submeshes[m];
    TRY(v.ue(Name("lei_submesh_id", m), e.lei_submesh_id));
    TRY(v.u(3, Name("lei_subdivision_iteration_count", m), e.lei_subdivision_iteration_count));
    const unsigned lods = e.lei_subdivision_iteration_count + 1u;
    TRY(v.resize(e.lei_mcts_idx, type == 0 ? lods : 0, 1, "lei_subdivision_iteration_count"));
    TRY(v.resize(e.lei_subpicture_idx, type == 1 ? lods : 0, 1, "lei_subdivision_iteration_count"));
    for (unsigned i = 0; i < lods; ++i) {
      if (type == 0) {
        TRY(v.ue(Name("lei_mcts_idx", m, i), e.lei_mcts_idx[i]));
      } else if (type == 1) {
        TRY(v.ue(Name("lei_subpicture_idx", m, i), e.lei_subpicture_idx[i]));
      }
    }
  }
  return {};
}

template <class V, class S>
Status tile_submesh_mapping(V& v, S& s) {
  auto scope = v.scope("tile_submesh_mapping", "ISO/IEC 23090-29 F.2.7");
  TRY(v.u(1, "tsm_persistence_mapping_flag", s.tsm_persistence_mapping_flag));
  TRY(v.ue("tsm_number_tiles_minus1", s.tsm_number_tiles_minus1));
  TRY(v.ue("tsm_tile_id_length_minus1", s.tsm_tile_id_length_minus1));
  TRY(v.u(1, "tsm_codec_tile_signal_flag", s.tsm_codec_tile_signal_flag));
  if (s.tsm_codec_tile_signal_flag) {
    TRY(v.u(1, "tsm_geo_codec_tile_alignment_flag", s.tsm_geo_codec_tile_alignment_flag));
    TRY(v.u(1, "tsm_attr_codec_tile_alignment_flag", s.tsm_attr_codec_tile_alignment_flag));
  }
  const bool aligned = s.tsm_geo_codec_tile_alignment_flag || s.tsm_attr_codec_tile_alignment_flag;
  const uint64_t id_bits = uint64_t{s.tsm_tile_id_length_minus1} + 1;
  // Codec tiles counted so far, by tile type, when the codec tiles follow the tiles in order.
  uint64_t counted[2] = {0, 0};
  TRY(v.resize(s.tiles, uint64_t{s.tsm_number_tiles_minus1} + 1, id_bits + 8,
               "tsm_number_tiles_minus1"));
  for (uint32_t i = 0; i <= s.tsm_number_tiles_minus1; ++i) {
    auto& t = s.tiles[i];
    TRY(sei_detail::u_v(v, id_bits, Name("tsm_tile_id", i), t.tsm_tile_id));
    TRY(v.u(1, Name("tsm_tile_type_flag", i), t.tsm_tile_type_flag));
    TRY(v.u(6, Name("tsm_num_submeshes_minus1", i), t.tsm_num_submeshes_minus1));
    TRY(v.ue(Name("tsm_submesh_id_length_minus1", i), t.tsm_submesh_id_length_minus1));
    const uint64_t submesh_bits = uint64_t{t.tsm_submesh_id_length_minus1} + 1;
    TRY(v.resize(t.tsm_submesh_id, t.tsm_num_submeshes_minus1 + 1u, submesh_bits,
                 "tsm_num_submeshes_minus1"));
    for (unsigned j = 0; j <= t.tsm_num_submeshes_minus1; ++j)
      TRY(sei_detail::u_v(v, submesh_bits, Name("tsm_submesh_id", i, j), t.tsm_submesh_id[j]));
    if (!s.tsm_codec_tile_signal_flag) continue;
    const unsigned type = t.tsm_tile_type_flag ? 1 : 0;
    const bool own =
        type == 0 ? !s.tsm_geo_codec_tile_alignment_flag : !s.tsm_attr_codec_tile_alignment_flag;
    if (own) {
      TRY(v.ue(Name("tsm_num_codec_tiles_in_tile_minus1", i),
               t.tsm_num_codec_tiles_in_tile_minus1));
      TRY(v.resize(t.tsm_codec_tile_idx, uint64_t{t.tsm_num_codec_tiles_in_tile_minus1} + 1, 1,
                   "tsm_num_codec_tiles_in_tile_minus1"));
      for (uint32_t j = 0; j <= t.tsm_num_codec_tiles_in_tile_minus1; ++j)
        TRY(v.ue(Name("tsm_codec_tile_idx", i, j), t.tsm_codec_tile_idx[j]));
    }
    if (aligned) {
      if (type == 1 && counted[1] != 0) {
        TRY(v.u(1, Name("tsm_codec_tile_idx_reset_flag", i), t.tsm_codec_tile_idx_reset_flag));
        if (t.tsm_codec_tile_idx_reset_flag) counted[1] = 0;
      }
      ++counted[type];
    }
  }
  return {};
}

template <class V, class S>
Status attribute_extraction_information(V& v, S& s) {
  auto scope = v.scope("attribute_extraction_information", "ISO/IEC 23090-29 F.2.8");
  TRY(v.u(1, "aei_cancel_flag", s.aei_cancel_flag));
  if (s.aei_cancel_flag) return {};
  TRY(v.u(2, "aei_extractable_unit_type_idx", s.aei_extractable_unit_type_idx));
  TRY(v.u(6, "aei_number_of_submesh_minus1", s.aei_number_of_submesh_minus1));
  TRY(v.u(7, "aei_attribute_count", s.aei_attribute_count));
  const unsigned type = s.aei_extractable_unit_type_idx;
  const unsigned attributes = s.aei_attribute_count;
  TRY(v.resize(s.submeshes, s.aei_number_of_submesh_minus1 + 1u, 1 + attributes,
               "aei_number_of_submesh_minus1"));
  for (unsigned m = 0; m <= s.aei_number_of_submesh_minus1; ++m) {
    auto& e = s.submeshes[m];
    TRY(v.ue(Name("aei_submesh_id", m), e.aei_submesh_id));
    TRY(v.resize(e.aei_extraction_info_present_flag, attributes, 0, "aei_attribute_count"));
    TRY(v.resize(e.aei_mcts_idx, type == 0 ? attributes : 0, 0, "aei_attribute_count"));
    TRY(v.resize(e.aei_subpicture_idx, type == 1 ? attributes : 0, 0, "aei_attribute_count"));
    for (unsigned a = 0; a < attributes; ++a) {
      TRY(v.u(1, Name("aei_extraction_info_present_flag", m, a),
              e.aei_extraction_info_present_flag[a]));
      if (!e.aei_extraction_info_present_flag[a]) continue;
      if (type == 0) {
        TRY(v.ue(Name("aei_mcts_idx", m, a), e.aei_mcts_idx[a]));
      } else if (type == 1) {
        TRY(v.ue(Name("aei_subpicture_idx", m, a), e.aei_subpicture_idx[a]));
      }
    }
  }
  return {};
}

template <class V, class S>
Status vdmc_registered_sei_payload(V& v, S& s, uint64_t vdmcPayloadType, uint64_t payloadSize) {
  auto scope = v.scope("vdmc_registered_sei_payload", "ISO/IEC 23090-29 F.2.2");
  using sei_detail::as_alternative;
  auto& p = s.payload;
  switch (vdmcPayloadType) {
    case VDMC_SEI_ZIPPERING:
      return as_alternative<Zippering>(v, p, "zippering", [&](auto& x) { return zippering(v, x); });
    case VDMC_SEI_SUBMESH_SOI_RELATIONSHIP_INDICATION:
      return as_alternative<SubmeshSoiRelationshipIndication>(
          v, p, "submesh_SOI_relationship_indication",
          [&](auto& x) { return submesh_soi_relationship_indication(v, x); });
    case VDMC_SEI_SUBMESH_DISTORTION_INDICATION:
      return as_alternative<SubmeshDistortionIndication>(
          v, p, "submesh_distortion_indication",
          [&](auto& x) { return submesh_distortion_indication(v, x); });
    case VDMC_SEI_LOD_EXTRACTION_INFORMATION:
      return as_alternative<LodExtractionInformation>(
          v, p, "LoD_extraction_information",
          [&](auto& x) { return lod_extraction_information(v, x); });
    case VDMC_SEI_TILE_SUBMESH_MAPPING:
      return as_alternative<TileSubmeshMapping>(
          v, p, "tile_submesh_mapping", [&](auto& x) { return tile_submesh_mapping(v, x); });
    case VDMC_SEI_ATTRIBUTE_EXTRACTION_INFORMATION:
      return as_alternative<AttributeExtractionInformation>(
          v, p, "attribute_extraction_information",
          [&](auto& x) { return attribute_extraction_information(v, x); });
    default:
      v.diagnose(Severity::info, "sei-payload-not-parsed",
                 "V-DMC registered SEI payload type " + std::to_string(vdmcPayloadType) +
                     " is reserved: kept as bytes");
      return as_alternative<ReservedSeiMessage>(
          v, p, "reserved_message", [&](auto& x) { return reserved_message(v, x, payloadSize); });
  }
}

template <class V, class S>
Status vdmc_registered_sei(V& v, S& s, uint64_t payloadSize) {
  auto scope = v.scope("vdmc_registered_sei", "ISO/IEC 23090-29 F.2.1");
  uint64_t type = 0;
  TRY(sei_detail::ff_coded(v, "vdmc_payload_type_byte", s.vdmc_payload_type_byte, type));
  TRY(v.infer("vdmcPayloadType", s.vdmcPayloadType, type));
  v.attribute("vdmc_payload_name",
              names::vdmc_sei_payload_type(type) ? names::vdmc_sei_payload_type(type) : "reserved");
  const uint64_t header = s.vdmc_payload_type_byte.size();
  return vdmc_registered_sei_payload(v, s, type, payloadSize > header ? payloadSize - header : 0);
}

template Status attribute_extraction_information(Measurer&, const AttributeExtractionInformation&);
template Status attribute_extraction_information(Reader&, AttributeExtractionInformation&);
template Status attribute_extraction_information(Writer&, const AttributeExtractionInformation&);
template Status submesh_distortion_indication(Measurer&, const SubmeshDistortionIndication&);
template Status submesh_distortion_indication(Reader&, SubmeshDistortionIndication&);
template Status submesh_distortion_indication(Writer&, const SubmeshDistortionIndication&);
template Status tile_submesh_mapping(Measurer&, const TileSubmeshMapping&);
template Status tile_submesh_mapping(Reader&, TileSubmeshMapping&);
template Status tile_submesh_mapping(Writer&, const TileSubmeshMapping&);
template Status vdmc_registered_sei(Measurer&, const VdmcRegisteredSei&, uint64_t);
template Status vdmc_registered_sei(Reader&, VdmcRegisteredSei&, uint64_t);
template Status vdmc_registered_sei(Writer&, const VdmcRegisteredSei&, uint64_t);
template Status zippering(Measurer&, const Zippering&);
template Status zippering(Reader&, Zippering&);
template Status zippering(Writer&, const Zippering&);

// The members of VdmcSeiPayload, compiled here only (out_of_line_variant.hpp).
template class OutOfLineVariant<Zippering, SubmeshSoiRelationshipIndication,
                                SubmeshDistortionIndication, LodExtractionInformation,
                                TileSubmeshMapping, AttributeExtractionInformation,
                                ReservedSeiMessage>;

}  // namespace v3c
