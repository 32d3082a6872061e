// Code-point names of the AC-displacement sub-bitstream (ISO/IEC 23090-29 Annex J).
#include "v3c/syntax/displacement/displacement_header.hpp"

namespace v3c::names {

const char* displacement_type(uint64_t v) {
  switch (v) {
    case 0:
      return "P_DISPL";
    case 1:
      return "I_DISPL";
    default:
      return nullptr;
  }
}

}  // namespace v3c::names
