// A V3C unit in a V3C sample stream (ISO/IEC 23090-5 8.3.2, C.2.2) with its payload: the VPS,
// a NAL sample stream (D.2.2) for the atlas, common-atlas, base-mesh and AC-displacement
// sub-bitstreams, or the NAL units of a video sub-bitstream, each with a 4-byte length.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/v3c/nal_unit_header.hpp"
#include "v3c/syntax/v3c/sample_stream.hpp"
#include "v3c/syntax/v3c/v3c_parameter_set.hpp"
#include "v3c/syntax/v3c/v3c_unit_header.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// How far below the V3C unit header a reader expands.
enum class Depth : uint8_t {
  units,  // unit headers; payloads are one bytes event
  nal,    // the VPS, and NAL unit headers of every sub-bitstream; NAL payloads are bytes
  full,   // everything the project can parse
};

struct NalUnit {
  uint64_t ssnu_nal_unit_size = 0;
  NalUnitHeader header;
  Bytes payload;  // the bytes after the header, emulation prevention included
};

struct NalSampleStream {
  SampleStreamNalHeader header;
  std::vector<NalUnit> nal_units;
};

struct VideoNalUnit {
  uint32_t nal_unit_length = 0;
  VideoNalUnitHeader header;
  Bytes payload;  // the bytes after the header
};

struct VideoSubBitstream {
  VideoCodec codec = VideoCodec::hevc;
  std::vector<VideoNalUnit> nal_units;
};

struct V3cUnit {
  V3cUnitHeader header;
  bool opaque_payload = false;  // the payload was kept as bytes (depth units, reserved type)
  Bytes payload;                // opaque_payload only
  V3cParameterSet vps;          // V3C_VPS
  NalSampleStream nal_stream;   // V3C_AD, V3C_CAD, V3C_BMD, V3C_ADD
  VideoSubBitstream video;      // V3C_OVD, V3C_GVD, V3C_AVD, V3C_PVD
};

struct SampleStreamV3cUnit {
  uint64_t ssvu_v3c_unit_size = 0;
  V3cUnit unit;
  Status payload_status;  // reading: a failure inside the unit; the framing went on past it
};

// What a unit's payload needs to know from outside it.
struct UnitContext {
  Depth depth = Depth::full;
  // The VPS with a given id, or nullptr if none was received.
  std::function<const V3cParameterSet*(unsigned)> vps_by_id;
};

NameFn nal_unit_type_names(uint64_t v3c_unit_type);
// The video codec of a unit from the codec group of its VPS; HEVC when unknown.
VideoCodec video_codec_of(const V3cParameterSet* vps);

template <class V, class N>
Status sample_stream_nal_unit(V& v, N& n, unsigned size_bytes, NameFn type_names, Depth depth) {
  TRY(v.u(8 * size_bytes, "ssnu_nal_unit_size", n.ssnu_nal_unit_size));
  v.attribute("offset", v.file_bit() / 8);
  v.attribute("size", n.ssnu_nal_unit_size);
  Range r;
  TRY(v.enter(n.ssnu_nal_unit_size, "the NAL unit", r));
  if (n.ssnu_nal_unit_size < 2) {
    v.diagnose(Severity::error, "nal-unit-too-short",
               "a NAL unit of " + std::to_string(n.ssnu_nal_unit_size) +
                   " bytes has no room for its 2-byte header");
    TRY(v.bytes("nal_unit_payload", n.payload, n.ssnu_nal_unit_size));
    return v.leave(r);
  }
  TRY(nal_unit_header(v, n.header, type_names));
  (void)depth;  // the RBSP descriptors come with the atlas and V-DMC sub-bitstreams
  TRY(v.bytes("nal_unit_payload", n.payload, n.ssnu_nal_unit_size - 2));
  return v.leave(r);
}

// The payload of V3C_AD, V3C_CAD, V3C_BMD and V3C_ADD units (ISO/IEC 23090-5 D.2).
template <class V, class S>
Status nal_sub_bitstream(V& v, S& s, uint64_t unit_type, Depth depth) {
  TRY(sample_stream_nal_header(v, s.header));
  const NameFn type_names = nal_unit_type_names(unit_type);
  const unsigned size_bytes = s.header.size_bytes();
  if constexpr (V::reading) {
    while (v.bits_left() > 0) {
      auto scope = v.scope(Name("nal_units", s.nal_units.size()), "ISO/IEC 23090-5 D.2.2");
      // Each NAL unit takes at least its size field and a 2-byte header.
      if (v.bits_left() < 8 * (size_bytes + 2u))
        return v.fail("a NAL unit size field needs " + std::to_string(size_bytes) +
                      " bytes, only " + std::to_string(v.bits_left() / 8) + " are left");
      s.nal_units.emplace_back();
      TRY(sample_stream_nal_unit(v, s.nal_units.back(), size_bytes, type_names, depth));
    }
  } else {
    for (size_t k = 0; k < s.nal_units.size(); ++k) {
      auto scope = v.scope(Name("nal_units", k), "ISO/IEC 23090-5 D.2.2");
      TRY(sample_stream_nal_unit(v, s.nal_units[k], size_bytes, type_names, depth));
    }
  }
  return {};
}

template <class V, class N>
Status video_nal_unit(V& v, N& n, VideoCodec codec) {
  TRY(v.u(32, "nal_unit_length", n.nal_unit_length));
  v.attribute("offset", v.file_bit() / 8);
  v.attribute("size", n.nal_unit_length);
  Range r;
  TRY(v.enter(n.nal_unit_length, "the video NAL unit", r));
  const unsigned header = nal_header_bytes(codec);
  if (n.nal_unit_length < header) {
    v.diagnose(Severity::error, "nal-unit-too-short",
               "a video NAL unit of " + std::to_string(n.nal_unit_length) + " bytes has no header");
    TRY(v.bytes("nal_unit_payload", n.payload, n.nal_unit_length));
    return v.leave(r);
  }
  TRY(video_nal_unit_header(v, n.header, codec));
  TRY(v.bytes("nal_unit_payload", n.payload, n.nal_unit_length - header));
  return v.leave(r);
}

// The payload of V3C_OVD, V3C_GVD, V3C_AVD and V3C_PVD units: NAL units with 4-byte lengths.
template <class V, class S>
Status video_sub_bitstream(V& v, S& s) {
  v.attribute("codec", to_string(s.codec));
  if constexpr (V::reading) {
    while (v.bits_left() > 0) {
      auto scope = v.scope(Name("nal_units", s.nal_units.size()));
      if (v.bits_left() < 32)
        return v.fail("a video NAL unit length needs 4 bytes, only " +
                      std::to_string(v.bits_left() / 8) + " are left");
      s.nal_units.emplace_back();
      TRY(video_nal_unit(v, s.nal_units.back(), s.codec));
    }
  } else {
    for (size_t k = 0; k < s.nal_units.size(); ++k) {
      auto scope = v.scope(Name("nal_units", k));
      TRY(video_nal_unit(v, s.nal_units[k], s.codec));
    }
  }
  return {};
}

// v3c_unit(numBytesInV3CUnit), ISO/IEC 23090-5 8.3.2.1, inside a range of `size` bytes.
template <class V, class U>
Status v3c_unit(V& v, U& u, uint64_t size, const UnitContext& ctx) {
  TRY(v3c_unit_header(v, u.header));
  const uint64_t type = u.header.vuh_unit_type;
  const uint64_t payload_bytes = size - 4;
  if constexpr (V::reading)
    u.opaque_payload = ctx.depth == Depth::units || is_reserved_unit_type(type);
  if (is_reserved_unit_type(type))
    v.diagnose(
        Severity::error, "reserved-unit-type",
        "vuh_unit_type " + std::to_string(type) + " is reserved; its payload is kept as bytes");
  if (u.opaque_payload) return v.bytes("v3c_unit_payload", u.payload, payload_bytes);
  if (type == V3C_VPS) return v3c_parameter_set(v, u.vps);
  if (is_nal_sample_stream_unit(type)) return nal_sub_bitstream(v, u.nal_stream, type, ctx.depth);
  if constexpr (V::reading) {
    const V3cParameterSet* vps =
        ctx.vps_by_id ? ctx.vps_by_id(u.header.vuh_v3c_parameter_set_id) : nullptr;
    if (!vps)
      v.diagnose(Severity::error, "missing-vps",
                 "vuh_v3c_parameter_set_id " + std::to_string(u.header.vuh_v3c_parameter_set_id) +
                     " names no V3C parameter set received before; assuming HEVC video");
    u.video.codec = video_codec_of(vps);
  }
  return video_sub_bitstream(v, u.video);
}

// sample_stream_v3c_unit (ISO/IEC 23090-5 C.2.2). When reading, a failure inside the unit is
// kept in payload_status and the reader moves to the next unit; only a framing failure (a size
// field past the end) is returned.
template <class V, class S>
Status sample_stream_v3c_unit(V& v, S& s, const SampleStreamV3cHeader& h, const UnitContext& ctx) {
  TRY(v.u(8 * h.size_bytes(), "ssvu_v3c_unit_size", s.ssvu_v3c_unit_size));
  Range r;
  TRY(v.enter(s.ssvu_v3c_unit_size, "the V3C unit", r));
  if (s.ssvu_v3c_unit_size < 4) {
    Status st = v.fail("a V3C unit of " + std::to_string(s.ssvu_v3c_unit_size) +
                       " bytes has no room for its 4-byte header");
    if constexpr (V::reading) {
      v.abandon(r);
      s.payload_status = st;
      return {};
    }
    return st;
  }
  Status st = v3c_unit(v, s.unit, s.ssvu_v3c_unit_size, ctx);
  if constexpr (V::reading) {
    if (!st.ok()) {
      v.abandon(r);
      s.payload_status = st;
      return {};
    }
  }
  TRY(st);
  return v.leave(r);
}

}  // namespace v3c
