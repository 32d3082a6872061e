// The bytes the conformance logs hash: the `bytes` low bytes of a value, least significant
// first (as the reference decoder masks every byte).
#pragma once

#include <cstdint>
#include <vector>

namespace v3c::decoder {

inline void put(std::vector<uint8_t>& out, uint64_t value, unsigned bytes = 1) {
  for (unsigned i = 0; i < bytes; ++i) out.push_back(static_cast<uint8_t>(value >> (8 * i)));
}

}  // namespace v3c::decoder
