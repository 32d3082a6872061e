// The fixed-point square roots of MPEG Edgebreaker's texture-coordinate prediction, as the test
// model computes them (table-driven approximations, not floor(sqrt): isqrt(0) is 1).
#pragma once

#include <cstdint>

namespace v3c::decoder::edgebreaker {

// About 2^40 / sqrt(a); 0 for 0.
uint64_t inverse_sqrt(uint64_t a);
// About sqrt(x), from inverse_sqrt.
uint32_t integer_sqrt(uint64_t x);

}  // namespace v3c::decoder::edgebreaker
