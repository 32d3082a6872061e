#include "normal_arithmetic.hpp"

#include <bit>
#include <cmath>

#include "integer_sqrt.hpp"

namespace v3c::decoder::edgebreaker {
namespace {

constexpr int kNormalUnitShift = 40;  // the fixed point of a unit vector

// 64-bit arithmetic that wraps (the model's signed products and shifts, on inputs no coder
// makes, overflow; two's complement gives what its build computes).
int64_t wrap_mul(int64_t a, int64_t b) {
  return static_cast<int64_t>(static_cast<uint64_t>(a) * static_cast<uint64_t>(b));
}
int64_t wrap_add(int64_t a, int64_t b) {
  return static_cast<int64_t>(static_cast<uint64_t>(a) + static_cast<uint64_t>(b));
}
int64_t wrap_sub(int64_t a, int64_t b) {
  return static_cast<int64_t>(static_cast<uint64_t>(a) - static_cast<uint64_t>(b));
}
int64_t wrap_shl(int64_t a, int s) { return static_cast<int64_t>(static_cast<uint64_t>(a) << s); }
uint64_t unsigned_magnitude(int64_t a) {
  return a < 0 ? uint64_t{0} - static_cast<uint64_t>(a) : static_cast<uint64_t>(a);
}

// A float or double to int64, truncating as a conversion does; outside int64 (a corrupt stream
// only) 0, where the conversion would be undefined.
template <class F>
int64_t truncated(F f) {
  constexpr F kLimit = F(9.2e18);
  return f > -kLimit && f < kLimit ? static_cast<int64_t>(f) : 0;
}

// The model's sign of an integer: std::copysign(1.f, n) of an int64 n is the double overload.
double integer_sign(int64_t n) { return std::copysign(1.0, static_cast<double>(n)); }

// The integer vector v made a unit vector at bit depth qn, offset to unsigned: v / |v| in 40-bit
// fixed point by the model's inverse square root, then 2^(qn-1) (1 + u) - 1/2, rounded.
Normal unit_normal(const std::array<int64_t, 3>& v, int qn) {
  const uint64_t dot = static_cast<uint64_t>(
      wrap_add(wrap_add(wrap_mul(v[0], v[0]), wrap_mul(v[1], v[1])), wrap_mul(v[2], v[2])));
  const auto r = static_cast<int64_t>(inverse_sqrt(dot));
  Normal out{};
  for (size_t k = 0; k < 3; ++k) {
    const int64_t unit = wrap_add(wrap_mul(v[k], r), int64_t{1} << kNormalUnitShift);
    const int64_t scaled = wrap_sub(wrap_shl(unit, qn - 1), wrap_add(unit, 1) >> 1);
    out[k] = static_cast<float>(wrap_add(scaled, int64_t{1} << (kNormalUnitShift - 1)) >>
                                kNormalUnitShift);
  }
  return out;
}

}  // namespace

int64_t approximate_reciprocal(int64_t b, int32_t& log2_scale) {
  int offset = 0;
  // The model takes the logarithm through a 32-bit parameter.
  const int log2_plus_one = static_cast<int>(std::bit_width(static_cast<uint32_t>(b)));
  if (log2_plus_one > 31) {
    b >>= log2_plus_one - 31;
    offset -= log2_plus_one - 31;
  }
  if (log2_plus_one < 31) {
    b = wrap_shl(b, 31 - log2_plus_one);
    offset += 31 - log2_plus_one;
  }
  int64_t r = wrap_sub(int64_t{0x2d2d2d2d} << 31, wrap_mul(0x1e1e1e1e, b)) >> 28;
  for (int i = 0; i < 3; ++i)
    r = wrap_add(r, wrap_mul(r, wrap_sub(int64_t{1} << 31, wrap_mul(b, r) >> 31)) >> 31);
  log2_scale = 62 - offset;
  return r;
}

Normal scale_prediction(const Normal& sum, int qn) {
  return unit_normal({truncated(sum[0]), truncated(sum[1]), truncated(sum[2])}, qn);
}

Octahedral to_octahedral(const Normal& n, int qn, int qp_octa) {
  const auto center = static_cast<float>(int32_t{1} << (qn - 1));
  const Normal c{n[0] - center, n[1] - center, n[2] - center};
  const float l1 = std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]);
  int32_t shift = 0;
  const int64_t reciprocal = approximate_reciprocal(truncated(l1), shift);
  const int64_t x = wrap_mul(truncated(c[0]), reciprocal),
                y = wrap_mul(truncated(c[1]), reciprocal),
                z = wrap_mul(truncated(c[2]), reciprocal);
  const uint64_t one = uint64_t{1} << shift;
  int64_t o[2] = {x, y};
  if (z < 0) {
    // The model folds the lower half in double (a 64-bit integer times std::copysign's double).
    o[0] = truncated(static_cast<double>(one - unsigned_magnitude(y)) * integer_sign(x));
    o[1] = truncated(static_cast<double>(one - unsigned_magnitude(x)) * integer_sign(y));
  }
  Octahedral out{};
  for (size_t k = 0; k < 2; ++k) {
    const int64_t offset = wrap_add(o[k], static_cast<int64_t>(one));
    const int64_t scaled =
        wrap_add(wrap_sub(wrap_shl(offset, qp_octa - 1), wrap_add(offset, 1) >> 1),
                 static_cast<int64_t>(one >> 1));
    out[k] = static_cast<float>(scaled >> shift);
  }
  return out;
}

Normal from_octahedral(const Octahedral& o, int qn, int qp_octa) {
  const int64_t full = (int64_t{1} << qp_octa) - 1;
  int64_t v[3];
  v[0] = wrap_sub(wrap_shl(truncated(o[0]), 1), full);
  v[1] = wrap_sub(wrap_shl(truncated(o[1]), 1), full);
  v[2] = wrap_sub(wrap_sub(full, static_cast<int64_t>(unsigned_magnitude(v[0]))),
                  static_cast<int64_t>(unsigned_magnitude(v[1])));
  if (v[2] < 0) {
    const auto x = static_cast<float>(v[0]);
    v[0] = truncated(
        static_cast<float>(wrap_sub(full, static_cast<int64_t>(unsigned_magnitude(v[1])))) *
        std::copysign(1.f, x));
    v[1] = truncated((static_cast<float>(full) - std::abs(x)) * integer_sign(v[1]));
  }
  return unit_normal({v[0], v[1], v[2]}, qn);
}

Normal octahedral_reconstruction(const Normal& prediction, const int32_t* residual, int qn,
                                 int qp_octa) {
  const Octahedral p = to_octahedral(prediction, qn, qp_octa);
  const int32_t center = int32_t{1} << (qp_octa - 1);
  const int32_t range = int32_t{1} << qp_octa;
  Octahedral r{};
  for (size_t k = 0; k < 2; ++k) {
    r[k] = (p[k] - static_cast<float>(center)) + static_cast<float>(residual ? residual[k] : 0);
    if (r[k] < static_cast<float>(-center))
      r[k] = r[k] + static_cast<float>(range);
    else if (r[k] > static_cast<float>(center - 1))
      r[k] = r[k] - static_cast<float>(range);
    r[k] = r[k] + static_cast<float>(center);
  }
  return from_octahedral(r, qn, qp_octa);
}

}  // namespace v3c::decoder::edgebreaker
