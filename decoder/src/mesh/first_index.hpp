// The first index of each distinct position among those given, by hash: what deduplication,
// reverse unification and the representative vertices of motion decoding look up. Positions
// compare as values (for doubles -0.0 equals 0.0, as with operator==).
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

namespace v3c::decoder {

template <class T>
class FirstIndex {
 public:
  explicit FirstIndex(size_t expected) { map_.reserve(expected); }
  // The index of the first position equal to `p` given so far, `index` when there is none.
  int32_t add(const std::array<T, 3>& p, int32_t index) {
    return map_.try_emplace(normalised(p), index).first->second;
  }

 private:
  static std::array<T, 3> normalised(std::array<T, 3> p) {
    if constexpr (std::is_floating_point_v<T>)
      for (T& x : p) x = x + T(0);  // -0.0 becomes 0.0
    return p;
  }
  struct Hash {
    size_t operator()(const std::array<T, 3>& p) const {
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
  };
  std::unordered_map<std::array<T, 3>, int32_t, Hash> map_;
};

}  // namespace v3c::decoder
