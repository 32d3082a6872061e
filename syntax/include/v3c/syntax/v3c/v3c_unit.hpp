// A V3C unit in a V3C sample stream (ISO/IEC 23090-5 8.3.2, C.2.2) with its payload: the VPS,
// a NAL sample stream (D.2.2) for the atlas, common-atlas, base-mesh and AC-displacement
// sub-bitstreams, or the NAL units of a video sub-bitstream, each with a 4-byte length.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/out_of_line_variant.hpp"
#include "v3c/syntax/rbsp.hpp"
#include "v3c/syntax/v3c/nal_unit_header.hpp"
#include "v3c/syntax/v3c/parameter_set_store.hpp"
#include "v3c/syntax/v3c/sample_stream.hpp"
#include "v3c/syntax/v3c/v3c_parameter_set.hpp"
#include "v3c/syntax/v3c/v3c_unit_header.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

class HevcStreamParameterSets;  // video/hevc_parameter_sets.hpp

// How far below the V3C unit header a reader expands.
enum class Depth : uint8_t {
  units,  // unit headers; payloads are one bytes event
  nal,    // the VPS, and NAL unit headers of every sub-bitstream; NAL payloads are bytes
  full,   // everything the project can parse
};

// The parsed RBSP of a NAL unit of any of the NAL sub-bitstreams: the structures of the atlas
// (AtlasRbsp), base-mesh (BaseMeshRbsp) and AC-displacement (DisplacementRbsp) ones, which
// share AccessUnitDelimiter, FillerData and EmptyRbsp; the unit type tells which syntax it is.
using NalUnitRbsp =
    OutOfLineVariant<std::monostate, AtlasSequenceParameterSet, AtlasFrameParameterSet,
                     AtlasTileLayer, AccessUnitDelimiter, FillerData, EmptyRbsp, SeiRbsp,
                     AtlasAdaptationParameterSet, BaseMeshSequenceParameterSet,
                     BaseMeshFrameParameterSet, BaseMeshSubmeshLayer, BaseMeshSeiRbsp,
                     DisplSequenceParameterSet, DisplFrameParameterSet, DisplacementLayer>;

struct NalUnit {
  uint64_t ssnu_nal_unit_size = 0;
  uint64_t file_offset = 0;  // reading: the byte of the file where its header begins
  NalUnitHeader header;
  bool rbsp_parsed = false;   // the RBSP was parsed (into `structure`)
  Bytes payload;              // the bytes after the header, emulation prevention included
  std::vector<uint8_t> rbsp;  // reading: the RBSP the parsed structures point into
  NalUnitRbsp structure;      // V3C_AD, V3C_BMD and V3C_ADD units
  TrailingBits trailing_bits = TrailingBits::normal;  // as found in the input
  // False when the payload was written without emulation prevention (as the V-DMC test model
  // writes its NAL sub-bitstreams): its RBSP is the payload itself, read and written as is.
  bool emulation_prevention = true;
  // Reading: a failure inside the NAL unit, after which the next NAL unit was read (its size
  // field delimits this one).
  Status status;
};

// The payload of a NAL unit written from `rbsp`: emulation prevention inserted, unless the unit
// was read without it (then the RBSP is written as is, as it was found).
inline std::vector<uint8_t> nal_unit_payload(const NalUnit& n, std::span<const uint8_t> rbsp) {
  if (!n.emulation_prevention) return {rbsp.begin(), rbsp.end()};
  return insert_emulation_prevention(rbsp);
}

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
  // Reading with UnitContext::salvage_cut_unit: the file ends inside this unit, whose bytes up
  // to the end were read as its payload (what is whole in `unit`, the failure in
  // payload_status); the bytes present of its ssvu_v3c_unit_size.
  bool cut_by_end_of_file = false;
  uint64_t present_bytes = 0;
};

// What a unit's payload needs to know from outside it.
struct UnitContext {
  Depth depth = Depth::full;
  // The VPS with a given id, or nullptr if none was received.
  std::function<const V3cParameterSet*(unsigned)> vps_by_id;
  // The parameter sets of the NAL sub-bitstreams received so far; the atlas, base-mesh and
  // displacement units update it, reading and writing alike. Without it (nullptr) their RBSPs
  // are not parsed.
  ParameterSetStore* parameter_sets = nullptr;
  // Reading at Depth::full: the HEVC parameter sets of the video sub-bitstreams. With it, video
  // NAL units show their VPS, SPS, PPS and slice segment headers (show_hevc_nal_unit_payload);
  // without it (nullptr) their payloads are bytes.
  HevcStreamParameterSets* video_parameter_sets = nullptr;
  // Reading: a unit that the end of the file cuts is still read as far as it goes (its framing
  // failure is returned all the same), for the commands that keep what survives of it.
  bool salvage_cut_unit = false;
};

NameFn nal_unit_type_names(uint64_t v3c_unit_type);
// The video codec of a unit from the codec group of its VPS; HEVC when unknown.
VideoCodec video_codec_of(const V3cParameterSet* vps);

// Whether this version parses the RBSP of a NAL unit of this type in a unit of this type.
constexpr bool is_parsed_nal_unit(uint64_t unit_type, unsigned nal_unit_type) {
  switch (unit_type) {
    case V3C_AD:
      return is_parsed_atlas_nal_unit(nal_unit_type);
    case V3C_BMD:
      return is_parsed_base_mesh_nal_unit(nal_unit_type);
    case V3C_ADD:
      return is_parsed_displacement_nal_unit(nal_unit_type);
    default:
      return false;
  }
}

// The RBSP of a NAL unit is_parsed_nal_unit() accepts, with the parameter sets of its atlas.
template <class V, class N>
Status sub_bitstream_rbsp(V& v, N& n, uint64_t unit_type, SubBitstreamSets& sets);

template <class V, class N>
Status sample_stream_nal_unit(V& v, N& n, unsigned size_bytes, NameFn type_names, Depth depth,
                              uint64_t unit_type, SubBitstreamSets* sets);

// How many NAL units nal_sub_bitstream() appends from here, by their size fields alone (at most
// `cap`): a unit of thousands of tiny NAL units then allocates its list once.
inline uint64_t count_sample_stream_nal_units(BitReader bits, unsigned size_bytes, uint64_t cap) {
  uint64_t count = 0;
  while (count < cap && bits.bits_left() >= 8 * (size_bytes + 2u)) {
    ++count;
    const uint64_t size = bits.read(8 * size_bytes);
    if (size > bits.bits_left() / 8) break;  // the last one: it runs past the unit
    bits.seek(bits.position() + 8 * size);
  }
  return count;
}

// The payload of V3C_AD, V3C_CAD, V3C_BMD and V3C_ADD units (ISO/IEC 23090-5 D.2).
template <class V, class S>
Status nal_sub_bitstream(V& v, S& s, uint64_t unit_type, Depth depth, SubBitstreamSets* sets);

// The payload of V3C_OVD, V3C_GVD, V3C_AVD and V3C_PVD units: NAL units with 4-byte lengths.
template <class V, class S>
Status video_sub_bitstream(V& v, S& s);

// v3c_unit(numBytesInV3CUnit), ISO/IEC 23090-5 8.3.2.1, inside a range of `size` bytes.
template <class V, class U>
Status v3c_unit(V& v, U& u, uint64_t size, const UnitContext& ctx);

// sample_stream_v3c_unit (ISO/IEC 23090-5 C.2.2). When reading, a failure inside the unit is
// kept in payload_status and the reader moves to the next unit; only a framing failure (a size
// field past the end) is returned.
template <class V, class S>
Status sample_stream_v3c_unit(V& v, S& s, const SampleStreamV3cHeader& h, const UnitContext& ctx);

}  // namespace v3c
