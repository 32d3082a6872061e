// The header of a Draco bitstream (Draco bitstream specification, "Draco header" and "Metadata";
// as libdraco 1.5.5 reads it: PointCloudDecoder::DecodeHeader, MetadataDecoder), and the
// geometry data after it as one bytes event.
//
// In V-DMC the test model v14.0 puts one byte of decoder options before the Draco bitstream
// (source/wrapper/geometryEncoder/dracoGeometryEncoder.cpp: bit 0 use_position, bit 1 use_uv,
// bit 2 mesh_lossless; its decoder skips it). It is read when the payload starts with one byte
// and then "DRACO".
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_names.hpp"
#include "v3c/syntax/meshcodec/varint.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

inline constexpr uint64_t kDracoString = 0x445241434f;  // "DRACO"
inline constexpr uint16_t kDracoMetadataFlagMask = 0x8000;
inline constexpr unsigned kDracoMaxMetadataDepth = 32;

constexpr uint16_t draco_bitstream_version(unsigned major, unsigned minor) {
  return static_cast<uint16_t>((major << 8) | minor);
}

struct DracoMetadataEntry {
  uint8_t key_size = 0;
  Bytes key;
  uint32_t value_size = 0;
  Bytes value;
};

struct DracoSubMetadata;

struct DracoMetadata {
  uint32_t num_entries = 0;
  std::vector<DracoMetadataEntry> entries;
  uint32_t num_sub_metadata = 0;
  std::vector<DracoSubMetadata> sub_metadata;
};

struct DracoSubMetadata {
  uint8_t sub_metadata_key_size = 0;
  Bytes sub_metadata_key;
  DracoMetadata metadata;
};

struct DracoAttributeMetadata {
  uint32_t att_metadata_id = 0;
  DracoMetadata metadata;
};

struct DracoGeometryMetadata {
  uint32_t num_att_metadata = 0;
  std::vector<DracoAttributeMetadata> att_metadata;
  DracoMetadata file_metadata;
};

struct DracoHeader {
  uint64_t draco_string = kDracoString;
  uint8_t major_version = 0;
  uint8_t minor_version = 0;
  uint8_t encoder_type = 0;
  uint8_t encoder_method = 0;
  uint16_t flags = 0;
};

// The test model's option byte.
struct TmDracoOptions {
  uint8_t tm_draco_reserved_zero_5bits = 0;
  bool tm_draco_mesh_lossless_flag = false;
  bool tm_draco_use_uv_flag = false;
  bool tm_draco_use_position_flag = false;
};

struct DracoPayload {
  bool tm_options_present = false;
  TmDracoOptions tm_options;
  DracoHeader header;
  DracoGeometryMetadata metadata;  // when has_metadata()
  Bytes geometry_data;             // everything after the header and metadata

  bool has_metadata() const {
    return draco_bitstream_version(header.major_version, header.minor_version) >=
               draco_bitstream_version(1, 3) &&
           (header.flags & kDracoMetadataFlagMask) != 0;
  }
};

namespace draco_meta {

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

}  // namespace draco_meta

// Whether the bytes ahead are the test model's option byte and then "DRACO".
template <class V>
bool starts_with_tm_draco_options(const V& v) {
  const auto& br = v.bits();
  if (!br.byte_aligned()) return false;
  const uint64_t left = br.bits_left() / 8;
  const uint8_t* d = br.data() + br.position() / 8;
  const bool plain = left >= 5 && std::memcmp(d, "DRACO", 5) == 0;
  return !plain && left >= 6 && std::memcmp(d + 1, "DRACO", 5) == 0;
}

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

// The Draco bitstream of `bytes` bytes (after the test model's option byte, if there is one):
// header, metadata, then the geometry data as bytes.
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
