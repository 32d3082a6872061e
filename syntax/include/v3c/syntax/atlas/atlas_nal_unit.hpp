// The RBSPs of the atlas sub-bitstream (ISO/IEC 23090-5 8.3.6) by NAL unit type, the simple
// ones (access unit delimiter, end of sequence, end of sub-bitstream, filler data) included, and
// the parameter sets they activate.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <variant>

#include "v3c/syntax/atlas/aaps.hpp"
#include "v3c/syntax/atlas/afps.hpp"
#include "v3c/syntax/atlas/asps.hpp"
#include "v3c/syntax/atlas/atlas_tile_layer.hpp"
#include "v3c/syntax/sei/sei.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct AccessUnitDelimiter {
  uint8_t aframe_type = 0;
};
struct FillerData {
  uint32_t ff_bytes = 0;
};
struct EmptyRbsp {};  // end of sequence, end of atlas sub-bitstream

using AtlasRbsp =
    std::variant<std::monostate, AtlasSequenceParameterSet, AtlasFrameParameterSet, AtlasTileLayer,
                 AccessUnitDelimiter, FillerData, EmptyRbsp, SeiRbsp, AtlasAdaptationParameterSet>;

// The ASPS and AFPS received so far in one atlas, by id; a set re-sent replaces the earlier one.
struct AtlasParameterSets {
  std::array<std::optional<AtlasSequenceParameterSet>, 16> asps;
  std::array<std::optional<AtlasFrameParameterSet>, 64> afps;
  AtlasFrameCounter frames;

  const AtlasSequenceParameterSet* find_asps(uint32_t id) const {
    return id < asps.size() && asps[id] ? &*asps[id] : nullptr;
  }
  const AtlasFrameParameterSet* find_afps(uint32_t id) const {
    return id < afps.size() && afps[id] ? &*afps[id] : nullptr;
  }
  // A set read or written, in force for the NAL units after it (receive_parameter_set()).
  void receive(const AtlasSequenceParameterSet& s) {
    asps[s.asps_atlas_sequence_parameter_set_id & 15] = s;
  }
  void receive(const AtlasFrameParameterSet& f) {
    afps[f.afps_atlas_frame_parameter_set_id & 63] = f;
  }
};

constexpr bool is_atlas_tile_layer(unsigned t) { return is_coded_frame_nal_unit(t); }

// Whether this version parses the RBSP of an atlas NAL unit type; the others stay bytes.
constexpr bool is_parsed_atlas_nal_unit(unsigned t) {
  return is_atlas_tile_layer(t) || (t >= NAL_ASPS && t <= NAL_AAPS);  // the non-ACL types
}

// The access unit delimiter and filler data of every NAL sub-bitstream; `clause` the family's
// (the base mesh's: ISO/IEC 23090-29 Annex H).
template <class V, class R>
Status access_unit_delimiter_rbsp(V& v, R& r, const char* clause = "ISO/IEC 23090-5 8.3.6.6");

template <class V, class R>
Status filler_data_rbsp(V& v, R& r, const char* clause = "ISO/IEC 23090-5 8.3.6.9");

// end_of_sequence_rbsp and end_of_atlas_sub_bitstream_rbsp (8.3.6.7, 8.3.6.8), and their
// base-mesh and displacement counterparts: empty.
template <class V>
Status empty_rbsp(V& v);

// The alternative T of an RBSP variant: made when reading, looked up when writing (nullptr when
// the structure holds another one).
template <class T, class V, class R>
auto* rbsp_alternative(R& r) {
  if constexpr (V::reading) {
    return &r.template emplace<T>();
  } else {
    return std::get_if<T>(&r);
  }
}

// Visits the RBSP of an atlas NAL unit of a type is_parsed_atlas_nal_unit() accepts, looking up
// in `sets` the parameter sets it refers to; a set it carries is not stored
// (receive_parameter_set() does that).
template <class V, class R>
Status atlas_rbsp(V& v, R& rbsp, unsigned nal_unit_type, AtlasParameterSets& sets);

}  // namespace v3c
