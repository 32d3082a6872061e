// Byte-aligned variable-length integers of the static-mesh codecs, which the common element
// vocabulary (u, ue, se) lacks:
//   - vu(v) and vi(v) of MPEG Edgebreaker (ISO/IEC 23090-29 Annex I): groups of 8 bits, a
//     continuation flag then 7 value bits, most significant group first; vi(v) maps its unsigned
//     code k to k / 2 when k is even and -(k / 2) - 1 when k is odd;
//   - Draco's varint: the same groups, least significant first (LEB128);
//   - Draco's little-endian 16-bit integers.
// Each is one element event (descriptor u with the bit length taken). The reader accepts a
// non-minimal encoding with a warning and records its length (Visitor::LongVarint), which the
// writer gives back; else the writer writes the minimal one.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <type_traits>

#include "v3c/syntax/visitor.hpp"

namespace v3c::varint {

enum class Order : uint8_t { msb_first, lsb_first };

namespace detail {

// At most 5 groups: a 32-bit value.
inline constexpr unsigned kMaxGroups = 5;

inline unsigned groups_needed(uint64_t x) {
  unsigned n = 1;
  while (x >> (7 * n)) ++n;
  return n;
}

// Reads or writes the groups of `x`; `count` is the number of bytes taken.
template <class V>
Status code(V& v, const Name& name, const char* desc, Order order, uint64_t& x, unsigned& count);

template <class V, class T>
Status store(V& v, const Name& name, T& field, uint64_t x, uint64_t bit);

}  // namespace detail

// vu(v), MSB-first groups.
template <class V, class T>
Status vu(V& v, const Name& name, T& field);

// vi(v): vu(v) of the mapped value.
template <class V, class T>
Status vi(V& v, const Name& name, T& field);

// Draco's varint (LEB128), unsigned.
template <class V, class T>
Status leb128(V& v, const Name& name, T& field);

// A little-endian 16-bit integer (Draco's UI16).
template <class V, class T>
Status le16(V& v, const Name& name, T& field);

}  // namespace v3c::varint
