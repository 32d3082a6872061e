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
Status metadata_entry(V& v, E& e, uint32_t j);

template <class V, class M>
Status metadata(V& v, M& m, unsigned depth);

template <class V, class G>
Status geometry_metadata(V& v, G& g);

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

template <class V, class H>
Status draco_header(V& v, H& h);

// The Draco bitstream of `bytes` bytes (after the test model's option byte, if there is one):
// header, metadata, then the geometry data as bytes.
template <class V, class P>
Status draco_payload(V& v, P& p, uint64_t bytes);

}  // namespace v3c
