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
};

constexpr bool is_atlas_tile_layer(unsigned t) { return is_coded_frame_nal_unit(t); }

// Whether this version parses the RBSP of an atlas NAL unit type; the others stay bytes.
constexpr bool is_parsed_atlas_nal_unit(unsigned t) {
  return is_atlas_tile_layer(t) || (t >= NAL_ASPS && t <= NAL_AAPS);  // the non-ACL types
}

// The access unit delimiter and filler data of every NAL sub-bitstream; `clause` the family's
// (the base mesh's: ISO/IEC 23090-29 Annex H).
template <class V, class R>
Status access_unit_delimiter_rbsp(V& v, R& r, const char* clause = "ISO/IEC 23090-5 8.3.6.6") {
  auto scope = v.scope("access_unit_delimiter_rbsp", clause);
  TRY(v.u(3, "aframe_type", r.aframe_type));
  return v.rbsp_trailing_bits();
}

template <class V, class R>
Status filler_data_rbsp(V& v, R& r, const char* clause = "ISO/IEC 23090-5 8.3.6.9") {
  auto scope = v.scope("filler_data_rbsp", clause);
  if constexpr (V::reading) {
    while (v.bits_left() >= 8 && v.bits().peek(8) == 0xFF) {
      uint8_t ff = 0;
      TRY(v.fixed(8, Name("fd_ff_byte", r.ff_bytes), ff, 0xFF));
      ++r.ff_bytes;
    }
  } else {
    for (uint32_t i = 0; i < r.ff_bytes; ++i) TRY(v.fixed(8, Name("fd_ff_byte", i), 0xFFu, 0xFF));
  }
  return v.rbsp_trailing_bits();
}

// end_of_sequence_rbsp and end_of_atlas_sub_bitstream_rbsp (8.3.6.7, 8.3.6.8), and their
// base-mesh and displacement counterparts: empty.
template <class V>
Status empty_rbsp(V& v) {
  if constexpr (V::reading) {
    if (v.bits_left() != 0)
      v.diagnose(Severity::error, "trailing-data",
                 "an end of sequence or end of sub-bitstream NAL unit has a payload");
  }
  return {};
}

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

// Visits the RBSP of an atlas NAL unit of a type is_parsed_atlas_nal_unit() accepts, and keeps
// the parameter sets it carries in `sets`.
template <class V, class R>
Status atlas_rbsp(V& v, R& rbsp, unsigned nal_unit_type, AtlasParameterSets& sets) {
  const auto mismatch = [&] { return v.fail("the NAL unit's content does not match its type"); };
  if (nal_unit_type == NAL_ASPS) {
    auto* a = rbsp_alternative<AtlasSequenceParameterSet, V>(rbsp);
    if (!a) return mismatch();
    TRY(atlas_sequence_parameter_set_rbsp(v, *a));
    sets.asps[a->asps_atlas_sequence_parameter_set_id & 15] = *a;
    return {};
  }
  if (nal_unit_type == NAL_AFPS) {
    auto* f = rbsp_alternative<AtlasFrameParameterSet, V>(rbsp);
    if (!f) return mismatch();
    TRY(atlas_frame_parameter_set_rbsp(v, *f, [&](uint32_t id) { return sets.find_asps(id); }));
    sets.afps[f->afps_atlas_frame_parameter_set_id & 63] = *f;
    return {};
  }
  if (nal_unit_type == NAL_AUD || nal_unit_type == NAL_V3C_AUD) {
    auto* d = rbsp_alternative<AccessUnitDelimiter, V>(rbsp);
    if (!d) return mismatch();
    return access_unit_delimiter_rbsp(v, *d);
  }
  if (nal_unit_type == NAL_EOS || nal_unit_type == NAL_EOB) {
    if (!rbsp_alternative<EmptyRbsp, V>(rbsp)) return mismatch();
    return empty_rbsp(v);
  }
  if (nal_unit_type == NAL_AAPS) {
    auto* a = rbsp_alternative<AtlasAdaptationParameterSet, V>(rbsp);
    if (!a) return mismatch();
    return atlas_adaptation_parameter_set_rbsp(v, *a);
  }
  if (is_atlas_sei_nal_unit(nal_unit_type)) {
    auto* s = rbsp_alternative<SeiRbsp, V>(rbsp);
    if (!s) return mismatch();
    SeiContext ctx;
    ctx.nal_unit_type = static_cast<uint8_t>(nal_unit_type);
    return sei_rbsp(v, *s, ctx);
  }
  if (nal_unit_type == NAL_FD) {
    auto* f = rbsp_alternative<FillerData, V>(rbsp);
    if (!f) return mismatch();
    return filler_data_rbsp(v, *f);
  }
  auto* l = rbsp_alternative<AtlasTileLayer, V>(rbsp);
  if (!l) return mismatch();
  return atlas_tile_layer_rbsp(
      v, *l, nal_unit_type, [&](uint32_t id) { return sets.find_asps(id); },
      [&](uint32_t id) { return sets.find_afps(id); }, sets.frames);
}

}  // namespace v3c
