// Vectors of three doubles, and their dot product summed in the reference decoder's order (its
// bits depend on it).
#pragma once

#include <array>

namespace v3c::decoder {

using Vec3 = std::array<double, 3>;

inline double dot(const Vec3& a, const Vec3& b) {
  return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2];
}

}  // namespace v3c::decoder
