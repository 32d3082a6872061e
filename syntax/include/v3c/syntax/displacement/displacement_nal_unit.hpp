// The RBSPs of the AC-displacement sub-bitstream (ISO/IEC 23090-29 Annex J) by NAL unit type,
// and the parameter sets they activate.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <variant>

#include "v3c/syntax/atlas/atlas_nal_unit.hpp"
#include "v3c/syntax/displacement/dfps.hpp"
#include "v3c/syntax/displacement/displacement_layer.hpp"
#include "v3c/syntax/displacement/dsps.hpp"
#include "v3c/syntax/out_of_line_variant.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

using DisplacementRbsp =
    OutOfLineVariant<std::monostate, DisplSequenceParameterSet, DisplFrameParameterSet,
                     DisplacementLayer, FillerData, EmptyRbsp>;

// The displacement parameter sets received so far in one atlas, by id; a set re-sent replaces
// the earlier one.
struct DisplacementParameterSets {
  std::array<std::optional<DisplSequenceParameterSet>, 16> dsps;
  std::array<std::optional<DisplFrameParameterSet>, 64> dfps;
  FrameOrderCounter frames;

  const DisplSequenceParameterSet* find_dsps(uint32_t id) const {
    return id < dsps.size() && dsps[id] ? &*dsps[id] : nullptr;
  }
  const DisplFrameParameterSet* find_dfps(uint32_t id) const {
    return id < dfps.size() && dfps[id] ? &*dfps[id] : nullptr;
  }
  // A set read or written, in force for the NAL units after it (receive_parameter_set()).
  void receive(const DisplSequenceParameterSet& s) {
    dsps[s.dsps_sequence_parameter_set_id & 15] = s;
  }
  void receive(const DisplFrameParameterSet& f) {
    dfps[f.dfps_displ_frame_parameter_set_id & 63] = f;
  }
};

// The NAL unit types carrying a displacement_layer_rbsp: the VCL types (TRAIL_N .. SKIP_R and
// BLA_W_LP .. CRA).
constexpr bool is_displacement_layer(unsigned t) { return is_mesh_coded_frame_nal_unit(t); }

// Whether this version parses the RBSP of a displacement NAL unit type; the others (AUD, SEI,
// reserved and unspecified types) stay bytes.
constexpr bool is_parsed_displacement_nal_unit(unsigned t) {
  return is_displacement_layer(t) || t == MESH_NAL_SPS || t == MESH_NAL_FPS ||
         (t >= MESH_NAL_EOS && t <= MESH_NAL_FD);
}

// Visits the RBSP of a displacement NAL unit of a type is_parsed_displacement_nal_unit()
// accepts, looking up in `sets` the parameter sets it refers to; a set it carries is not stored
// (receive_parameter_set() does that).
template <class V, class R>
Status displacement_rbsp(V& v, R& rbsp, unsigned nal_unit_type, DisplacementParameterSets& sets);

}  // namespace v3c
