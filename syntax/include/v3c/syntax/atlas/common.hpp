// Small syntax helpers shared by the atlas structures.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

// Ceil(Log2(x)) of the spec, 0 for x <= 1.
constexpr unsigned ceil_log2(uint64_t x) {
  return x <= 1 ? 0 : static_cast<unsigned>(std::bit_width(x - 1));
}
constexpr unsigned floor_log2(uint64_t x) {
  return x == 0 ? 0 : static_cast<unsigned>(std::bit_width(x) - 1);
}

// `*_extension_data_flag` bits up to rbsp_trailing_bits: while (more_rbsp_data()) u(1).
template <class V, class Bits>
Status extension_data_flags(V& v, const char* name, Bits& bits);

}  // namespace v3c
