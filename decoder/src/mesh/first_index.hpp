// The first index of each distinct position in a list, by hash: what reverse unification and the
// representative vertices of motion decoding look up. Positions compare as values (for doubles
// -0.0 equals 0.0, as with operator==; a NaN equals nothing). One table of indices, open
// addressing.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

namespace v3c::decoder {

namespace detail {

template <class T, size_t N>
std::array<T, N> normalised(std::array<T, N> p) {
  if constexpr (std::is_floating_point_v<T>)
    for (T& x : p) x = x + T(0);  // -0.0 becomes 0.0
  return p;
}

template <class T, size_t N>
size_t position_hash(const std::array<T, N>& p) {
  uint64_t h = 0x9e3779b97f4a7c15u;
  for (T x : p) {
    uint64_t v = std::bit_cast<uint64_t>(
        static_cast<std::conditional_t<std::is_floating_point_v<T>, double, int64_t>>(x));
    v ^= v >> 33;
    v *= 0xff51afd7ed558ccdu;
    v ^= v >> 33;
    h = (h ^ v) * 0x100000001b3u;
  }
  return static_cast<size_t>(h ^ (h >> 29));
}

}  // namespace detail

// [i]: the smallest j with positions[j] == positions[i] (positions, or any fixed-size tuples).
template <class T, size_t N>
std::vector<int32_t> first_indices(std::span<const std::array<T, N>> positions) {
  std::vector<int32_t> out(positions.size());
  std::vector<int32_t> slots(std::bit_ceil(2 * positions.size() + 2), -1);
  const size_t mask = slots.size() - 1;
  for (size_t i = 0; i < positions.size(); ++i) {
    const std::array<T, N> key = detail::normalised(positions[i]);
    size_t at = detail::position_hash(key) & mask;
    while (slots[at] >= 0 && !(detail::normalised(positions[size_t(slots[at])]) == key))
      at = (at + 1) & mask;
    if (slots[at] < 0) slots[at] = static_cast<int32_t>(i);
    out[i] = slots[at];
  }
  return out;
}

}  // namespace v3c::decoder
