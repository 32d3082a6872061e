// The parameter sets of the NAL sub-bitstreams received so far, per atlas: those of the atlas,
// base-mesh and AC-displacement sub-bitstreams of each vuh_atlas_id.
#pragma once

#include <map>
#include <variant>

#include "v3c/syntax/atlas/atlas_nal_unit.hpp"
#include "v3c/syntax/basemesh/base_mesh_nal_unit.hpp"
#include "v3c/syntax/displacement/displacement_nal_unit.hpp"

namespace v3c {

struct SubBitstreamSets {
  AtlasParameterSets atlas;
  BaseMeshParameterSets base_mesh;
  DisplacementParameterSets displacement;
};

// By vuh_atlas_id.
using ParameterSetStore = std::map<unsigned, SubBitstreamSets>;

// Activation: the parameter set an RBSP variant holds after it was read or written, if it is
// one that `sets` keeps, comes into force for the NAL units after it (by its id: a set sent
// again replaces the earlier one). Descriptors only look sets up.
template <class Sets, class Rbsp>
void receive_parameter_set(Sets& sets, const Rbsp& rbsp) {
  std::visit(
      [&](const auto& s) {
        if constexpr (requires { sets.receive(s); }) sets.receive(s);
      },
      rbsp);
}

}  // namespace v3c
