// The RBSPs of the base-mesh sub-bitstream (ISO/IEC 23090-29 Annex H) by NAL unit type, and the
// parameter sets they activate.
#pragma once

#include <variant>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

using BaseMeshRbsp = std::variant<std::monostate>;

// The base-mesh parameter sets received so far in one atlas, by id.
struct BaseMeshParameterSets {};

// Whether this version parses the RBSP of a base-mesh NAL unit type; the others stay bytes.
constexpr bool is_parsed_base_mesh_nal_unit(unsigned) { return false; }

// Visits the RBSP of a base-mesh NAL unit of a type is_parsed_base_mesh_nal_unit() accepts, and
// keeps the parameter sets it carries in `sets`.
template <class V, class R>
Status base_mesh_rbsp(V& v, R&, unsigned, BaseMeshParameterSets&) {
  return v.fail("internal: base-mesh RBSPs are not parsed");
}

}  // namespace v3c
