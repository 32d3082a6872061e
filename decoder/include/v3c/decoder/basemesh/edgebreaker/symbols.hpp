// The entropy-coded data of an MPEG Edgebreaker mesh coding (ISO/IEC 23090-29 Annex I), decoded
// from its entropy packets in the order the decoder reads it: handles, CLERS symbols, position
// residuals and duplicate flags, then each attribute's residuals and flags.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "v3c/syntax/meshcodec/edgebreaker.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder::edgebreaker {

// (decode_symbols reuses the lists of its output: a list added here goes in its clear() too.)
struct AttributeSymbols {
  uint32_t components = 0;    // of each fine and coarse value
  std::vector<int32_t> fine;  // [i * components + k]
  std::vector<int32_t> coarse;
  std::vector<int32_t> octahedral_second;  // normals: [i * 3 + k]
  std::vector<uint8_t> stretch_orientations;
  std::vector<uint8_t> seams;
  std::vector<uint8_t> is_duplicate;
  // Material ids predicted by default: the values not predicted, and the four flag lists.
  std::vector<uint32_t> material_values;
  std::vector<uint8_t> material_not_equal, material_left, material_right, material_facing;
};

struct Symbols {
  std::vector<int32_t> handles;        // two corners a handle
  std::string clers;                   // 'C', 'L', 'E', 'R', 'S' in decoding order
  std::vector<int32_t> position_fine;  // [i * 3 + k]
  std::vector<int32_t> position_coarse;
  std::vector<uint8_t> position_is_duplicate;
  std::vector<AttributeSymbols> attributes;  // [mesh_attribute_count]
};

// `max_values` bounds every list (a count beyond it is an error): the counts come from the
// stream, and the packets read past their end as 0xFF bytes without an end.
[[nodiscard]] Status decode_symbols(const MeshCoding& coding, uint64_t max_values, Symbols& out);

}  // namespace v3c::decoder::edgebreaker
