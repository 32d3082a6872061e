// The RBSPs of the base-mesh sub-bitstream (ISO/IEC 23090-29 Annex H) by NAL unit type, the
// simple ones (access unit delimiter, end of sequence, end of bitstream, filler data) included,
// and the parameter sets they activate.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <variant>

#include "v3c/syntax/atlas/atlas_nal_unit.hpp"
#include "v3c/syntax/basemesh/base_mesh_frame_parameter_set.hpp"
#include "v3c/syntax/basemesh/base_mesh_sei.hpp"
#include "v3c/syntax/basemesh/base_mesh_sequence_parameter_set.hpp"
#include "v3c/syntax/basemesh/base_mesh_submesh_layer.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

using BaseMeshRbsp =
    std::variant<std::monostate, BaseMeshSequenceParameterSet, BaseMeshFrameParameterSet,
                 BaseMeshSubmeshLayer, AccessUnitDelimiter, FillerData, EmptyRbsp, BaseMeshSeiRbsp>;

// The BMSPS and BMFPS received so far in one atlas, by id; a set re-sent replaces the earlier
// one. `frames` counts base-mesh frames in decoding order.
struct BaseMeshParameterSets {
  std::array<std::optional<BaseMeshSequenceParameterSet>, 16> sps;
  std::array<std::optional<BaseMeshFrameParameterSet>, 64> fps;
  FrameOrderCounter frames;

  const BaseMeshSequenceParameterSet* find_sps(uint32_t id) const {
    return id < sps.size() && sps[id] ? &*sps[id] : nullptr;
  }
  const BaseMeshFrameParameterSet* find_fps(uint32_t id) const {
    return id < fps.size() && fps[id] ? &*fps[id] : nullptr;
  }
};

// TRAIL_N .. SKIP_R, BLA_W_LP .. CRA: the submesh layers.
constexpr bool is_base_mesh_submesh_layer(unsigned t) { return is_mesh_coded_frame_nal_unit(t); }

// Whether this version parses the RBSP of a base-mesh NAL unit type; the others stay bytes.
constexpr bool is_parsed_base_mesh_nal_unit(unsigned t) {
  return is_base_mesh_submesh_layer(t) || (t >= MESH_NAL_SPS && t <= MESH_NAL_SUFFIX_ESEI);
}

inline constexpr const char* kBaseMeshNalClause = "ISO/IEC 23090-29 Annex H";

// Visits the RBSP of a base-mesh NAL unit of a type is_parsed_base_mesh_nal_unit() accepts, and
// keeps the parameter sets it carries in `sets`.
template <class V, class R>
Status base_mesh_rbsp(V& v, R& rbsp, unsigned nal_unit_type, BaseMeshParameterSets& sets) {
  const auto mismatch = [&] { return v.fail("the NAL unit's content does not match its type"); };
  switch (nal_unit_type) {
    case MESH_NAL_SPS: {
      auto* s = rbsp_alternative<BaseMeshSequenceParameterSet, V>(rbsp);
      if (!s) return mismatch();
      TRY(base_mesh_sequence_parameter_set_rbsp(v, *s));
      sets.sps[s->bmsps_sequence_parameter_set_id & 15] = *s;
      return {};
    }
    case MESH_NAL_FPS: {
      auto* f = rbsp_alternative<BaseMeshFrameParameterSet, V>(rbsp);
      if (!f) return mismatch();
      TRY(base_mesh_frame_parameter_set_rbsp(v, *f,
                                             [&](uint32_t id) { return sets.find_sps(id); }));
      sets.fps[f->bfps_mesh_frame_parameter_set_id & 63] = *f;
      return {};
    }
    case MESH_NAL_AUD: {
      auto* d = rbsp_alternative<AccessUnitDelimiter, V>(rbsp);
      if (!d) return mismatch();
      return access_unit_delimiter_rbsp(v, *d, kBaseMeshNalClause);
    }
    case MESH_NAL_EOS:
    case MESH_NAL_EOB: {
      if (!rbsp_alternative<EmptyRbsp, V>(rbsp)) return mismatch();
      auto scope =
          v.scope(nal_unit_type == MESH_NAL_EOS ? "end_of_sequence_rbsp" : "end_of_bitstream_rbsp",
                  "ISO/IEC 23090-29 Annex H");
      if constexpr (V::reading) {
        if (v.bits_left() != 0)
          v.diagnose(Severity::error, "trailing-data",
                     "an end of sequence or end of bitstream NAL unit has a payload");
      }
      return {};
    }
    case MESH_NAL_FD: {
      auto* f = rbsp_alternative<FillerData, V>(rbsp);
      if (!f) return mismatch();
      return filler_data_rbsp(v, *f, kBaseMeshNalClause);
    }
    case MESH_NAL_PREFIX_NSEI:
    case MESH_NAL_SUFFIX_NSEI:
    case MESH_NAL_PREFIX_ESEI:
    case MESH_NAL_SUFFIX_ESEI: {
      auto* s = rbsp_alternative<BaseMeshSeiRbsp, V>(rbsp);
      if (!s) return mismatch();
      return base_mesh_sei_rbsp(v, *s, nal_unit_type);
    }
    default:
      break;
  }
  if (!is_base_mesh_submesh_layer(nal_unit_type))
    return v.fail("internal: base-mesh NAL unit type " + std::to_string(nal_unit_type) +
                  " is not parsed");
  auto* l = rbsp_alternative<BaseMeshSubmeshLayer, V>(rbsp);
  if (!l) return mismatch();
  return base_mesh_submesh_layer_rbsp(
      v, *l, nal_unit_type, [&](uint32_t id) { return sets.find_sps(id); },
      [&](uint32_t id) { return sets.find_fps(id); }, sets.frames);
}

}  // namespace v3c
