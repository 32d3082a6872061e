// The binary arithmetic decoder of ISO/IEC 23090-29's entropy-coded payloads (MPEG Edgebreaker,
// Annex I; base-mesh motion; the arithmetic-coded displacements, Annex J), the Dirac-style coder
// of the test model's schroarith: 32-bit range and code, adaptive contexts of one 16-bit
// probability of a 0 bin, starting at one half. Reading past the end of the packet reads 0xFF
// bytes, as the model does.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

using Context = uint16_t;
inline constexpr Context kContextStart = 0x8000;

namespace detail {

// The probability steps, by the probability's high byte: a 0 bin adds kStep[255 - k], a 1 bin
// subtracts kStep[k] (the model's interleaved table holds the same numbers).
inline constexpr std::array<uint16_t, 256> kStep = {
    0,    2,    5,    8,    11,   15,   20,   24,   29,   35,   41,   47,   53,   60,   67,   74,
    82,   89,   97,   106,  114,  123,  132,  141,  150,  160,  170,  180,  190,  201,  211,  222,
    233,  244,  256,  267,  279,  291,  303,  315,  327,  340,  353,  366,  379,  392,  405,  419,
    433,  447,  461,  475,  489,  504,  518,  533,  548,  563,  578,  593,  609,  624,  640,  656,
    672,  688,  705,  721,  738,  754,  771,  788,  805,  822,  840,  857,  875,  892,  910,  928,
    946,  964,  983,  1001, 1020, 1038, 1057, 1076, 1095, 1114, 1133, 1153, 1172, 1192, 1211, 1231,
    1251, 1271, 1291, 1311, 1332, 1352, 1373, 1393, 1414, 1435, 1456, 1477, 1498, 1520, 1541, 1562,
    1584, 1606, 1628, 1649, 1671, 1694, 1716, 1738, 1760, 1783, 1806, 1828, 1851, 1874, 1897, 1920,
    1935, 1942, 1949, 1955, 1961, 1968, 1974, 1980, 1985, 1991, 1996, 2001, 2006, 2011, 2016, 2021,
    2025, 2029, 2033, 2037, 2040, 2044, 2047, 2050, 2053, 2056, 2058, 2061, 2063, 2065, 2066, 2068,
    2069, 2070, 2071, 2072, 2072, 2072, 2072, 2072, 2072, 2071, 2070, 2069, 2068, 2066, 2065, 2063,
    2060, 2058, 2055, 2052, 2049, 2045, 2042, 2038, 2033, 2029, 2024, 2019, 2013, 2008, 2002, 1996,
    1989, 1982, 1975, 1968, 1960, 1952, 1943, 1934, 1925, 1916, 1906, 1896, 1885, 1874, 1863, 1851,
    1839, 1827, 1814, 1800, 1786, 1772, 1757, 1742, 1727, 1710, 1694, 1676, 1659, 1640, 1622, 1602,
    1582, 1561, 1540, 1518, 1495, 1471, 1447, 1422, 1396, 1369, 1341, 1312, 1282, 1251, 1219, 1186,
    1151, 1114, 1077, 1037, 995,  952,  906,  857,  805,  750,  690,  625,  553,  471,  376,  255};

}  // namespace detail

// The model keeps a 32-bit code register fed a byte at a time; only its top 16 bits take part in
// a decision (every split has its low 16 bits clear), and those are always the stream's next bits.
// This decoder holds the same bits in a 64-bit window filled ahead, so that renormalisation is one
// shift, and counts the model's byte reads to report its overrun.
class ArithmeticDecoder {
 public:
  void start(std::span<const uint8_t> packet);
  unsigned decode(Context& context) {  // an adaptive bin (inline: it is the decoder's inner loop)
    const unsigned bin = decide(context);
    const unsigned k = context >> 8;
    context =
        static_cast<Context>(bin ? context - detail::kStep[k] : context + detail::kStep[255 - k]);
    return bin;
  }
  // An equiprobable bin: the steps of a context of one half, the state discarded.
  unsigned decode_bypass() { return decide(kContextStart); }
  // Bytes the model takes past the end of the packet (0xFF each).
  uint64_t overrun() const {
    const uint64_t read = 2 + (shifts_ + 7) / 8;
    return read > packet_.size() ? read - packet_.size() : 0;
  }

 private:
  unsigned decide(Context context) {
    // Shift until the range exceeds 2^30, as the model's bit-at-a-time loop.
    const int shift = std::max(0, std::countl_zero(range_ - 1) - 1);
    range_ <<= shift;
    window_ <<= shift;
    shifts_ += static_cast<unsigned>(shift);
    valid_ -= shift;
    if (valid_ < 32) refill();
    const uint32_t split = ((range_ >> 16) * context) & 0xFFFF0000u;
    const unsigned bin = static_cast<uint32_t>(window_ >> 32) >= split ? 1u : 0u;
    if (bin) {
      window_ -= uint64_t{split} << 32;
      range_ -= split;
    } else {
      range_ = split;
    }
    return bin;
  }
  void refill();
  std::span<const uint8_t> packet_;
  size_t position_ = 0;
  uint64_t window_ = 0;  // the code register's bits from bit 63 down, valid_ of them read
  int valid_ = 0;
  uint64_t shifts_ = 0;
  uint32_t range_ = 0;
};

// Exp-Golomb of order 0 on the decoder: a unary prefix of 1 bins ended by a 0, `prefix(j)` decoding
// prefix bin j, then as many bypass bins as the prefix has ones, high first. A prefix longer than
// 31 bins is refused (`what` names the value in the error).
template <class Prefix>
[[nodiscard]] Status exp_golomb0(ArithmeticDecoder& ad, Prefix prefix, const char* what,
                                 uint64_t& out) {
  uint64_t value = 0;
  unsigned k = 0;
  while (prefix(k)) {
    value += uint64_t{1} << k;
    if (++k > 31) return Status(Error{std::string(what) + ": an exp-Golomb prefix runs on", "", 0});
  }
  uint64_t suffix = 0;
  for (unsigned b = 0; b < k; ++b) suffix = (suffix << 1) | ad.decode_bypass();
  out = value + suffix;
  return {};
}

}  // namespace v3c::decoder
