// The parameter sets of the NAL sub-bitstreams received so far, per atlas: those of the atlas,
// base-mesh and AC-displacement sub-bitstreams of each vuh_atlas_id.
#pragma once

#include <map>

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

}  // namespace v3c
