// The descriptors of draco_header.hpp and their instantiations.
#include "v3c/syntax/meshcodec/draco_header.hpp"

namespace v3c::draco_meta {

template <class V, class M>
Status metadata(V& v, M& m, unsigned depth);
template <class V, class E>
Status metadata_entry(V& v, E& e, uint32_t j) {
  auto scope = v.scope(Name("metadata_entry", j));
  TRY(v.u(8, "key_size", e.key_size));
  TRY(v.bytes("key", e.key, e.key_size));
  TRY(varint::leb128(v, "value_size", e.value_size));
  if (e.value_size == 0)
    v.diagnose(Severity::error, "draco-empty-metadata-value",
               "value_size is 0 (libdraco rejects an empty metadata value)");
  TRY(v.bytes("value", e.value, e.value_size));
  return {};
}

template <class V, class M>
Status metadata(V& v, M& m, unsigned depth) {
  if (depth > kDracoMaxMetadataDepth)
    return v.fail("Draco metadata nested deeper than " + std::to_string(kDracoMaxMetadataDepth) +
                  " levels");
  TRY(varint::leb128(v, "num_entries", m.num_entries));
  TRY(v.resize(m.entries, m.num_entries, 24, "num_entries"));
  for (uint32_t j = 0; j < m.num_entries; ++j) TRY(metadata_entry(v, m.entries[j], j));
  TRY(varint::leb128(v, "num_sub_metadata", m.num_sub_metadata));
  TRY(v.resize(m.sub_metadata, m.num_sub_metadata, 24, "num_sub_metadata"));
  for (uint32_t j = 0; j < m.num_sub_metadata; ++j) {
    auto scope = v.scope(Name("sub_metadata", j));
    auto& s = m.sub_metadata[j];
    TRY(v.u(8, "sub_metadata_key_size", s.sub_metadata_key_size));
    TRY(v.bytes("sub_metadata_key", s.sub_metadata_key, s.sub_metadata_key_size));
    TRY(metadata(v, s.metadata, depth + 1));
  }
  return {};
}

template <class V, class G>
Status geometry_metadata(V& v, G& g) {
  auto scope = v.scope("draco_metadata");
  TRY(varint::leb128(v, "num_att_metadata", g.num_att_metadata));
  TRY(v.resize(g.att_metadata, g.num_att_metadata, 24, "num_att_metadata"));
  for (uint32_t i = 0; i < g.num_att_metadata; ++i) {
    auto s = v.scope(Name("att_metadata", i));
    TRY(varint::leb128(v, "att_metadata_id", g.att_metadata[i].att_metadata_id));
    TRY(metadata(v, g.att_metadata[i].metadata, 0));
  }
  auto s = v.scope("file_metadata");
  TRY(metadata(v, g.file_metadata, 0));
  return {};
}

}  // namespace v3c::draco_meta

namespace v3c {

template <class V, class O>
Status tm_draco_options(V& v, O& o) {
  auto scope = v.scope("tm_draco_options");
  TRY(v.reserved(5, "tm_draco_reserved_zero_5bits", o.tm_draco_reserved_zero_5bits));
  TRY(v.u(1, "tm_draco_mesh_lossless_flag", o.tm_draco_mesh_lossless_flag));
  TRY(v.u(1, "tm_draco_use_uv_flag", o.tm_draco_use_uv_flag));
  TRY(v.u(1, "tm_draco_use_position_flag", o.tm_draco_use_position_flag));
  return {};
}

template <class V, class H>
Status draco_header(V& v, H& h) {
  auto scope = v.scope("draco_header");
  if (!v.byte_aligned()) return v.fail("internal: draco_header must start on a byte boundary");
  TRY(v.fixed(40, "draco_string", h.draco_string, kDracoString));
  TRY(v.u(8, "major_version", h.major_version));
  TRY(v.u(8, "minor_version", h.minor_version));
  TRY(v.u(8, "encoder_type", h.encoder_type, names::draco_encoder_type));
  TRY(v.u(8, "encoder_method", h.encoder_method,
          h.encoder_type == 0 ? names::draco_point_cloud_encoder_method
                              : names::draco_mesh_encoder_method));
  TRY(varint::le16(v, "flags", h.flags));
  return {};
}

template <class V, class P>
Status draco_payload(V& v, P& p, uint64_t bytes) {
  auto scope = v.scope("draco");
  const uint64_t start = v.position();
  if constexpr (V::reading) p.tm_options_present = starts_with_tm_draco_options(v);
  if (p.tm_options_present) TRY(tm_draco_options(v, p.tm_options));
  TRY(draco_header(v, p.header));
  if (p.has_metadata()) TRY(draco_meta::geometry_metadata(v, p.metadata));
  const uint64_t used = (v.position() - start) / 8;
  if (used > bytes) return v.fail("internal: the Draco header runs past its payload");
  TRY(v.bytes("draco_geometry_data", p.geometry_data, bytes - used));
  return {};
}

}  // namespace v3c

namespace v3c::draco_meta {

template Status geometry_metadata(Measurer&, DracoGeometryMetadata&);
template Status geometry_metadata(Measurer&, const DracoGeometryMetadata&);
template Status geometry_metadata(Reader&, DracoGeometryMetadata&);
template Status geometry_metadata(Writer&, DracoGeometryMetadata&);
template Status geometry_metadata(Writer&, const DracoGeometryMetadata&);
template Status metadata(Measurer&, DracoMetadata&, unsigned int);
template Status metadata(Measurer&, const DracoMetadata&, unsigned int);
template Status metadata(Reader&, DracoMetadata&, unsigned int);
template Status metadata(Writer&, DracoMetadata&, unsigned int);
template Status metadata(Writer&, const DracoMetadata&, unsigned int);

}  // namespace v3c::draco_meta

namespace v3c {

template Status draco_header(Measurer&, DracoHeader&);
template Status draco_header(Measurer&, const DracoHeader&);
template Status draco_header(Reader&, DracoHeader&);
template Status draco_header(Writer&, DracoHeader&);
template Status draco_header(Writer&, const DracoHeader&);
template Status draco_payload(Measurer&, DracoPayload&, uint64_t);
template Status draco_payload(Measurer&, const DracoPayload&, uint64_t);
template Status draco_payload(Reader&, DracoPayload&, uint64_t);
template Status draco_payload(Writer&, DracoPayload&, uint64_t);
template Status draco_payload(Writer&, const DracoPayload&, uint64_t);

}  // namespace v3c
