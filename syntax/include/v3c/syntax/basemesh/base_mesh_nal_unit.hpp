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
#include "v3c/syntax/out_of_line_variant.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

using BaseMeshRbsp = OutOfLineVariant<std::monostate, BaseMeshSequenceParameterSet,
                                      BaseMeshFrameParameterSet, BaseMeshSubmeshLayer,
                                      AccessUnitDelimiter, FillerData, EmptyRbsp, BaseMeshSeiRbsp>;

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
  // A set read or written, in force for the NAL units after it (receive_parameter_set()).
  void receive(const BaseMeshSequenceParameterSet& s) {
    sps[s.bmsps_sequence_parameter_set_id & 15] = s;
  }
  void receive(const BaseMeshFrameParameterSet& f) {
    fps[f.bfps_mesh_frame_parameter_set_id & 63] = f;
  }
};

// TRAIL_N .. SKIP_R, BLA_W_LP .. CRA: the submesh layers.
constexpr bool is_base_mesh_submesh_layer(unsigned t) { return is_mesh_coded_frame_nal_unit(t); }

// Whether this version parses the RBSP of a base-mesh NAL unit type; the others stay bytes.
constexpr bool is_parsed_base_mesh_nal_unit(unsigned t) {
  return is_base_mesh_submesh_layer(t) || (t >= MESH_NAL_SPS && t <= MESH_NAL_SUFFIX_ESEI);
}

inline constexpr const char* kBaseMeshNalClause = "ISO/IEC 23090-29 Annex H";

// Visits the RBSP of a base-mesh NAL unit of a type is_parsed_base_mesh_nal_unit() accepts,
// looking up in `sets` the parameter sets it refers to; a set it carries is not stored
// (receive_parameter_set() does that).
template <class V, class R>
Status base_mesh_rbsp(V& v, R& rbsp, unsigned nal_unit_type, BaseMeshParameterSets& sets);

}  // namespace v3c
