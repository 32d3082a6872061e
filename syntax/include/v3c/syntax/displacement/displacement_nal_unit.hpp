// The RBSPs of the AC-displacement sub-bitstream (ISO/IEC 23090-29 Annex J) by NAL unit type,
// and the parameter sets they activate.
#pragma once

#include <variant>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

using DisplacementRbsp = std::variant<std::monostate>;

// The displacement parameter sets received so far in one atlas, by id.
struct DisplacementParameterSets {};

// Whether this version parses the RBSP of a displacement NAL unit type; the others stay bytes.
constexpr bool is_parsed_displacement_nal_unit(unsigned) { return false; }

// Visits the RBSP of a displacement NAL unit of a type is_parsed_displacement_nal_unit()
// accepts, and keeps the parameter sets it carries in `sets`.
template <class V, class R>
Status displacement_rbsp(V& v, R&, unsigned, DisplacementParameterSets&) {
  return v.fail("internal: displacement RBSPs are not parsed");
}

}  // namespace v3c
