// The descriptors of edgebreaker.hpp and their instantiations.
#include "v3c/syntax/meshcodec/edgebreaker.hpp"

namespace v3c::meb {

// I.8.3.16: zero bits up to a byte boundary of the mesh coding bitstream, which starts on one.
template <class V>
Status padding_to_byte_alignment(V& v) {
  auto scope = v.scope("padding_to_byte_alignment", "ISO/IEC 23090-29 I.8.3.16");
  const auto k = static_cast<unsigned>((8 - (v.position() & 7)) & 7);
  uint64_t zero = 0;
  if (k) TRY(v.fixed(k, "padding_zero_bit", zero, 0));
  return {};
}

template <class V, class P>
Status mesh_position_encoding_parameters(V& v, P& p) {
  auto scope = v.scope("mesh_position_encoding_parameters", "ISO/IEC 23090-29 I.8.3.3");
  TRY(v.u(5, "mesh_position_bit_depth_minus1", p.mesh_position_bit_depth_minus1));
  TRY(v.ue("mesh_position_prediction_method", p.mesh_position_prediction_method,
           names::meb_position_prediction_method));
  TRY(v.u(1, "mesh_position_reverse_unification_flag", p.mesh_position_reverse_unification_flag));
  return {};
}

template <class V, class P>
Status mesh_position_dequantize_parameters(V& v, P& p) {
  auto scope = v.scope("mesh_position_dequantize_parameters", "ISO/IEC 23090-29 I.8.3.4");
  for (unsigned i = 0; i < 3; ++i) {
    TRY(v.u(32, Name("mesh_position_min", i), p.mesh_position_min[i]));
    TRY(v.u(32, Name("mesh_position_max", i), p.mesh_position_max[i]));
  }
  return {};
}

template <class V, class P>
Status mesh_attributes_encoding_parameters(V& v, P& p, uint32_t i) {
  auto scope = v.scope(Name("mesh_attributes_encoding_parameters", i), "ISO/IEC 23090-29 I.8.3.5");
  TRY(v.u(5, Name("mesh_attribute_bit_depth_minus1", i), p.mesh_attribute_bit_depth_minus1));
  TRY(v.u(1, Name("mesh_attribute_per_face_flag", i), p.mesh_attribute_per_face_flag));
  if (!p.mesh_attribute_per_face_flag) {
    TRY(v.u(1, Name("mesh_attribute_separate_index_flag", i),
            p.mesh_attribute_separate_index_flag));
  } else {
    TRY(v.infer(Name("mesh_attribute_separate_index_flag", i), p.mesh_attribute_separate_index_flag,
                0));
  }
  if (!p.mesh_attribute_per_face_flag && !p.mesh_attribute_separate_index_flag) {
    TRY(v.ue(Name("mesh_attribute_reference_index_plus1", i),
             p.mesh_attribute_reference_index_plus1));
  } else {
    TRY(v.infer(Name("mesh_attribute_reference_index_plus1", i),
                p.mesh_attribute_reference_index_plus1, 0));
  }
  TRY(v.ue(Name("mesh_attribute_prediction_method", i), p.mesh_attribute_prediction_method));
  return {};
}

template <class V, class A>
Status mesh_attributes_dequantize_parameters(V& v, A& a, uint32_t i) {
  auto scope =
      v.scope(Name("mesh_attributes_dequantize_parameters", i), "ISO/IEC 23090-29 I.8.3.6");
  const uint32_t n = meb_num_components(a);
  TRY(v.resize(a.dequantize.mesh_attribute_min, n, 64, "NumComponents"));
  TRY(v.resize(a.dequantize.mesh_attribute_max, n, 0, "NumComponents"));
  for (uint32_t j = 0; j < n; ++j) {
    TRY(v.u(32, Name("mesh_attribute_min", i, j), a.dequantize.mesh_attribute_min[j]));
    TRY(v.u(32, Name("mesh_attribute_max", i, j), a.dequantize.mesh_attribute_max[j]));
  }
  return {};
}

template <class V, class H>
Status mesh_coding_header(V& v, H& h) {
  auto scope = v.scope("mesh_coding_header", "ISO/IEC 23090-29 I.8.3.2");
  TRY(v.u(2, "mesh_codec_type", h.mesh_codec_type, names::meb_codec_type));
  TRY(v.u(2, "mesh_vertex_traversal_method", h.mesh_vertex_traversal_method,
          names::meb_vertex_traversal_method));
  TRY(mesh_position_encoding_parameters(v, h.position_encoding));
  TRY(v.u(1, "mesh_position_dequantize_flag", h.mesh_position_dequantize_flag));
  if (h.mesh_position_dequantize_flag)
    TRY(mesh_position_dequantize_parameters(v, h.position_dequantize));
  TRY(v.u(1, "mesh_entropy_packet_flag", h.mesh_entropy_packet_flag));
  TRY(v.u(5, "mesh_attribute_count", h.mesh_attribute_count));
  TRY(v.resize(h.attributes, h.mesh_attribute_count, 10, "mesh_attribute_count"));
  for (uint32_t i = 0; i < h.mesh_attribute_count; ++i) {
    auto& a = h.attributes[i];
    TRY(v.u(3, Name("mesh_attribute_type", i), a.mesh_attribute_type, names::meb_attribute_type));
    if (a.mesh_attribute_type > MEB_ATTR_GENERIC)
      v.diagnose(Severity::warning, "reserved-value",
                 "mesh_attribute_type[" + std::to_string(i) +
                     "] = " + std::to_string(a.mesh_attribute_type) + " is reserved");
    if (a.mesh_attribute_type == MEB_ATTR_NORMAL)
      TRY(v.u(1, Name("mesh_normal_octahedral_flag", i), a.mesh_normal_octahedral_flag));
    if (a.mesh_attribute_type == MEB_ATTR_GENERIC)
      TRY(v.u(2, Name("mesh_attribute_num_components_minus1", i),
              a.mesh_attribute_num_components_minus1));
    TRY(mesh_attributes_encoding_parameters(v, a.encoding, i));
    TRY(v.u(1, Name("mesh_attribute_dequantize_flag", i), a.mesh_attribute_dequantize_flag));
    if (a.mesh_attribute_dequantize_flag) TRY(mesh_attributes_dequantize_parameters(v, a, i));
  }
  TRY(v.ue("mesh_deduplicate_method", h.mesh_deduplicate_method, names::meb_deduplicate_method));
  // u(2) in the model's reader and writer (its comment says u(1)).
  TRY(v.u(2, "mesh_reindex_output", h.mesh_reindex_output, names::meb_vertex_traversal_method));
  TRY(padding_to_byte_alignment(v));
  return {};
}

template <class V, class D, class H>
Status mesh_position_deduplicate_information(V& v, D& d, const H& h) {
  auto scope = v.scope("mesh_position_deduplicate_information", "ISO/IEC 23090-29 I.8.3.8");
  if (h.mesh_deduplicate_method != MEB_DEDUP_DEFAULT) return {};
  TRY(varint::vu(v, "mesh_position_deduplicate_count", d.mesh_position_deduplicate_count));
  TRY(v.resize(d.mesh_position_deduplicate_idx, d.mesh_position_deduplicate_count, 8,
               "mesh_position_deduplicate_count"));
  for (uint32_t i = 0; i < d.mesh_position_deduplicate_count; ++i)
    TRY(varint::vu(v, Name("mesh_position_deduplicate_idx", i),
                   d.mesh_position_deduplicate_idx[i]));
  return {};
}

template <class V, class D>
Status mesh_difference_information(V& v, D& d) {
  auto scope = v.scope("mesh_difference_information", "ISO/IEC 23090-29 I.8.3.9");
  TRY(varint::vu(v, "mesh_add_point_count", d.mesh_add_point_count));
  TRY(v.resize(d.mesh_add_point_idx_delta, d.mesh_add_point_count, 8, "mesh_add_point_count"));
  for (uint32_t i = 0; i < d.mesh_add_point_count; ++i)
    TRY(varint::vi(v, Name("mesh_add_point_idx_delta", i), d.mesh_add_point_idx_delta[i]));
  TRY(varint::vu(v, "mesh_delete_point_count", d.mesh_delete_point_count));
  TRY(v.resize(d.mesh_delete_point_idx_delta, d.mesh_delete_point_count, 8,
               "mesh_delete_point_count"));
  for (uint32_t i = 0; i < d.mesh_delete_point_count; ++i)
    TRY(varint::vi(v, Name("mesh_delete_point_idx_delta", i), d.mesh_delete_point_idx_delta[i]));
  TRY(varint::vu(v, "mesh_modify_point_count", d.mesh_modify_point_count));
  const uint32_t n = d.mesh_modify_point_count;
  TRY(v.resize(d.mesh_modify_triangle_idx_delta, n, 24, "mesh_modify_point_count"));
  TRY(v.resize(d.mesh_modify_idx, n, 0, "mesh_modify_point_count"));
  TRY(v.resize(d.mesh_modify_point_idx_delta, n, 0, "mesh_modify_point_count"));
  for (uint32_t i = 0; i < n; ++i)
    TRY(varint::vi(v, Name("mesh_modify_triangle_idx_delta", i),
                   d.mesh_modify_triangle_idx_delta[i]));
  for (uint32_t i = 0; i < n; ++i)
    TRY(varint::vu(v, Name("mesh_modify_idx", i), d.mesh_modify_idx[i]));
  for (uint32_t i = 0; i < n; ++i)
    TRY(varint::vi(v, Name("mesh_modify_point_idx_delta", i), d.mesh_modify_point_idx_delta[i]));
  return {};
}

template <class V, class P, class H>
Status mesh_position_coding_payload(V& v, P& p, const H& h) {
  auto scope = v.scope("mesh_position_coding_payload", "ISO/IEC 23090-29 I.8.3.7");
  TRY(varint::vu(v, "mesh_triangle_count", p.mesh_triangle_count));
  TRY(varint::vu(v, "mesh_position_start_count", p.mesh_position_start_count));
  TRY(varint::vu(v, "mesh_position_fine_residuals_count", p.mesh_position_fine_residuals_count));
  TRY(varint::vu(v, "mesh_position_coarse_residuals_count",
                 p.mesh_position_coarse_residuals_count));
  TRY(varint::vu(v, "mesh_clers_count", p.mesh_clers_count));
  TRY(varint::vu(v, "mesh_cc_with_boundary_count", p.mesh_cc_with_boundary_count));
  TRY(varint::vu(v, "mesh_handles_count", p.mesh_handles_count));
  TRY(varint::vu(v, "mesh_geo_entropy_packet_size", p.mesh_geo_entropy_packet_size));
  if (p.mesh_geo_entropy_packet_size == 0)
    v.diagnose(Severity::error, "meb-empty-entropy-packet",
               "mesh_geo_entropy_packet_size shall be greater than 0");
  TRY(v.bytes("mesh_geo_entropy_packet", p.mesh_geo_entropy_packet,
              p.mesh_geo_entropy_packet_size));
  const uint32_t handles = p.mesh_handles_count < kMebMinHandles ? p.mesh_handles_count : 0;
  TRY(v.resize(p.mesh_handle_first_delta, handles, 16, "mesh_handles_count"));
  TRY(v.resize(p.mesh_handle_second_delta, handles, 0, "mesh_handles_count"));
  for (uint32_t i = 0; i < handles; ++i) {
    TRY(varint::vi(v, Name("mesh_handle_first_delta", i), p.mesh_handle_first_delta[i]));
    TRY(varint::vi(v, Name("mesh_handle_second_delta", i), p.mesh_handle_second_delta[i]));
  }
  const unsigned depth = h.position_encoding.mesh_position_bit_depth_minus1 + 1u;
  TRY(v.resize(p.mesh_position_start, uint64_t{p.mesh_position_start_count} * 3, depth,
               "mesh_position_start_count"));
  for (uint32_t i = 0; i < p.mesh_position_start_count; ++i)
    for (uint32_t j = 0; j < 3; ++j)
      TRY(v.u(depth, Name("mesh_position_start", i, j), p.mesh_position_start[i * 3 + j]));
  TRY(padding_to_byte_alignment(v));
  TRY(mesh_position_deduplicate_information(v, p.deduplicate, h));
  if (h.position_encoding.mesh_position_reverse_unification_flag)
    TRY(mesh_difference_information(v, p.difference));
  return {};
}

template <class V, class E, class A>
Status mesh_attribute_extra_data(V& v, E& e, const A& a, uint32_t i) {
  auto scope = v.scope(Name("mesh_attribute_extra_data", i), "ISO/IEC 23090-29 I.8.3.11");
  if (a.mesh_attribute_type == MEB_ATTR_TEXCOORD) {
    if (a.encoding.mesh_attribute_prediction_method == 0) {  // stretch
      auto s = v.scope(Name("mesh_texcoord_stretch_extra_data", i), "ISO/IEC 23090-29 I.8.3.12");
      TRY(varint::vu(v, Name("mesh_texcoord_stretch_orientations_count", i),
                     e.mesh_texcoord_stretch_orientations_count));
    }
  } else if (a.mesh_attribute_type == MEB_ATTR_NORMAL) {
    if (a.mesh_normal_octahedral_flag) {
      auto s = v.scope(Name("mesh_normal_octahedral_extra_data", i), "ISO/IEC 23090-29 I.8.3.14");
      auto& n = e.normal_octahedral;
      TRY(v.u(5, Name("mesh_normal_octahedral_bit_depth_minus1", i),
              n.mesh_normal_octahedral_bit_depth_minus1));
      TRY(v.u(1, Name("mesh_normal_octahedral_second_residual_flag", i),
              n.mesh_normal_octahedral_second_residual_flag));
      TRY(padding_to_byte_alignment(v));
      if (n.mesh_normal_octahedral_second_residual_flag)
        TRY(varint::vu(v, Name("mesh_normal_octahedral_second_residual_count", i),
                       n.mesh_normal_octahedral_second_residual_count));
    }
  } else if (a.mesh_attribute_type == MEB_ATTR_MATERIAL_ID) {
    if (a.encoding.mesh_attribute_prediction_method == 0) {  // default
      auto s = v.scope(Name("mesh_materialid_extra_data", i), "ISO/IEC 23090-29 I.8.3.13");
      auto& m = e.material_id;
      TRY(varint::vu(v, Name("mesh_materialid_d_count", i), m.mesh_materialid_d_count));
      TRY(varint::vu(v, Name("mesh_materialid_l_count", i), m.mesh_materialid_l_count));
      TRY(varint::vu(v, Name("mesh_materialid_r_count", i), m.mesh_materialid_r_count));
      TRY(varint::vu(v, Name("mesh_materialid_f_count", i), m.mesh_materialid_f_count));
    }
  }
  return {};
}

template <class V, class D, class H>
Status mesh_attribute_deduplicate_information(V& v, D& d, const H& h, uint32_t i) {
  auto scope =
      v.scope(Name("mesh_attribute_deduplicate_information", i), "ISO/IEC 23090-29 I.8.3.15");
  if (h.mesh_deduplicate_method != MEB_DEDUP_DEFAULT) return {};
  TRY(varint::vu(v, Name("mesh_attribute_deduplicate_count", i),
                 d.mesh_attribute_deduplicate_count));
  TRY(v.resize(d.mesh_attribute_deduplicate_idx, d.mesh_attribute_deduplicate_count, 8,
               "mesh_attribute_deduplicate_count"));
  for (uint32_t j = 0; j < d.mesh_attribute_deduplicate_count; ++j)
    TRY(varint::vu(v, Name("mesh_attribute_deduplicate_idx", i, j),
                   d.mesh_attribute_deduplicate_idx[j]));
  return {};
}

template <class V, class M>
Status mesh_attribute_coding_payload(V& v, M& m) {
  auto scope = v.scope("mesh_attribute_coding_payload", "ISO/IEC 23090-29 I.8.3.10");
  const auto& h = m.header;
  TRY(v.resize(m.attributes, h.mesh_attribute_count, 24, "mesh_attribute_count"));
  for (uint32_t i = 0; i < h.mesh_attribute_count; ++i) {
    const auto& a = h.attributes[i];
    auto& p = m.attributes[i];
    TRY(varint::vu(v, Name("mesh_attribute_start_count", i), p.mesh_attribute_start_count));
    TRY(varint::vu(v, Name("mesh_attribute_fine_residuals_count", i),
                   p.mesh_attribute_fine_residuals_count));
    TRY(varint::vu(v, Name("mesh_attribute_coarse_residuals_count", i),
                   p.mesh_attribute_coarse_residuals_count));
    if (h.mesh_entropy_packet_flag) {
      TRY(varint::vu(v, Name("mesh_attribute_entropy_packet_size", i),
                     p.mesh_attribute_entropy_packet_size));
      TRY(v.bytes(Name("mesh_attribute_entropy_packet", i), p.mesh_attribute_entropy_packet,
                  p.mesh_attribute_entropy_packet_size));
    }
    const uint32_t n = meb_num_components(a);
    const unsigned depth = a.encoding.mesh_attribute_bit_depth_minus1 + 1u;
    TRY(v.resize(p.mesh_attribute_start, uint64_t{p.mesh_attribute_start_count} * n, depth,
                 "mesh_attribute_start_count"));
    // A type without components (reserved) codes no start values, however large the count:
    // the count is not looped over then.
    for (uint32_t j = 0; n > 0 && j < p.mesh_attribute_start_count; ++j)
      for (uint32_t k = 0; k < n; ++k)
        TRY(v.u(depth, Name("mesh_attribute_start", i, j, k), p.mesh_attribute_start[j * n + k]));
    TRY(padding_to_byte_alignment(v));
    TRY(mesh_attribute_extra_data(v, p.extra, a, i));
    if (a.encoding.mesh_attribute_separate_index_flag) {
      TRY(varint::vu(v, Name("mesh_attribute_seams_count", i), p.mesh_attribute_seams_count));
      TRY(mesh_attribute_deduplicate_information(v, p.deduplicate, h, i));
    }
  }
  return {};
}

}  // namespace v3c::meb

namespace v3c {

template <class V, class M>
Status mesh_coding(V& v, M& m) {
  auto scope = v.scope("mesh_coding", "ISO/IEC 23090-29 I.8.3.1");
  if (!v.byte_aligned()) return v.fail("internal: mesh_coding must start on a byte boundary");
  TRY(meb::mesh_coding_header(v, m.header));
  TRY(meb::mesh_position_coding_payload(v, m.position, m.header));
  TRY(meb::mesh_attribute_coding_payload(v, m));
  return {};
}

}  // namespace v3c

namespace v3c::meb {

template Status mesh_coding_header(Measurer&, MeshCodingHeader&);
template Status mesh_coding_header(Measurer&, const MeshCodingHeader&);
template Status mesh_coding_header(Reader&, MeshCodingHeader&);
template Status mesh_coding_header(Writer&, MeshCodingHeader&);
template Status mesh_coding_header(Writer&, const MeshCodingHeader&);

}  // namespace v3c::meb

namespace v3c {

template Status mesh_coding(Measurer&, MeshCoding&);
template Status mesh_coding(Measurer&, const MeshCoding&);
template Status mesh_coding(Reader&, MeshCoding&);
template Status mesh_coding(Writer&, MeshCoding&);
template Status mesh_coding(Writer&, const MeshCoding&);

}  // namespace v3c
