// BitReader and BitWriter: exact bits, Exp-Golomb edge values, the sticky error flag.
#include <gtest/gtest.h>

#include <limits>

#include "v3c/syntax/bit_reader.hpp"
#include "v3c/syntax/bit_writer.hpp"

namespace v3c {
namespace {

TEST(BitWriter, WritesMsbFirst) {
  BitWriter w;
  w.write(0b101, 3);
  w.write(0b00001, 5);
  w.write(0xABCD, 16);
  EXPECT_EQ(w.buffer(), (std::vector<uint8_t>{0xA1, 0xAB, 0xCD}));
  EXPECT_EQ(w.position(), 24u);
}

TEST(BitReader, ReadsEveryWidthAtEveryOffset) {
  // For each offset 0..7 and width 1..64: write a pattern, read it back.
  for (unsigned off = 0; off < 8; ++off) {
    for (unsigned n = 1; n <= 64; ++n) {
      const uint64_t value =
          n == 64 ? 0xF0E1D2C3B4A59687ull : (0x5A5A5A5A5A5A5A5Aull & ((uint64_t{1} << n) - 1));
      BitWriter w;
      w.write(1, off);
      w.write(value, n);
      w.write(0x3, 2);
      BitReader r(w.buffer());
      EXPECT_EQ(r.read(off), off ? 1u : 0u);
      EXPECT_EQ(r.read(n), value) << "offset " << off << " width " << n;
      EXPECT_EQ(r.read(2), 3u);
      EXPECT_FALSE(r.error());
    }
  }
}

TEST(BitReader, PastTheEndSetsStickyError) {
  const std::vector<uint8_t> data{0xFF};
  BitReader r(data);
  EXPECT_EQ(r.read(5), 31u);
  EXPECT_EQ(r.read(4), 0u);
  EXPECT_TRUE(r.error());
  EXPECT_EQ(r.bits_left(), 0u);
  EXPECT_EQ(r.read(1), 0u);
  EXPECT_TRUE(r.error());
}

TEST(ExpGolomb, RoundTripsEdgeValues) {
  const std::vector<uint64_t> values{
      0, 1, 2, 3, 6, 7, 254, 255, 256, 65535, (uint64_t{1} << 31), (uint64_t{1} << 32) - 2};
  BitWriter w;
  for (uint64_t v : values) w.write_ue(v);
  uint64_t bits = 0;
  for (uint64_t v : values) bits += ue_bits(v);
  EXPECT_EQ(w.position(), bits);
  BitReader r(w.buffer());
  for (uint64_t v : values) EXPECT_EQ(r.read_ue(), v);
  EXPECT_FALSE(r.error());
}

TEST(ExpGolomb, KnownCodes) {
  EXPECT_EQ(ue_bits(0), 1u);  // 1
  EXPECT_EQ(ue_bits(1), 3u);  // 010
  EXPECT_EQ(ue_bits(256), 17u);
  BitWriter w;
  w.write_ue(3);  // 00100
  w.write(0, 3);
  EXPECT_EQ(w.buffer(), std::vector<uint8_t>{0x20});
}

TEST(ExpGolomb, MoreThan32LeadingZerosIsAnError) {
  std::vector<uint8_t> data(6, 0);
  data[5] = 0xFF;  // 40 zeros then ones
  BitReader r(data);
  r.read_ue();
  EXPECT_TRUE(r.error());
}

TEST(ExpGolomb, TruncatedCodeIsAnError) {
  const std::vector<uint8_t> data{0x00, 0x01};  // 15 zeros, a one, no suffix bits
  BitReader r(data);
  r.read_ue();
  EXPECT_TRUE(r.error());
}

TEST(BitReader, MoreRbspData) {
  const std::vector<uint8_t> only_trailing{0x80};
  BitReader a(only_trailing);
  EXPECT_FALSE(a.more_rbsp_data());
  const std::vector<uint8_t> data_then_trailing{0xA0};  // 1 0 1 0...: one data bit... then stop bit
  BitReader b(data_then_trailing);
  EXPECT_TRUE(b.more_rbsp_data());
  b.read(1);
  EXPECT_TRUE(b.more_rbsp_data());  // "0" remains before the stop bit
  b.read(1);
  EXPECT_FALSE(b.more_rbsp_data());
}

TEST(BitReader, PushEndNarrowsAndRestores) {
  const std::vector<uint8_t> data{0x12, 0x34, 0x56};
  BitReader r(data);
  r.read(4);
  const uint64_t saved = r.push_end(8);
  EXPECT_EQ(r.bits_left(), 8u);
  EXPECT_EQ(r.read(8), 0x23u);
  EXPECT_EQ(r.read(1), 0u);
  EXPECT_TRUE(r.error());
  r.pop_end(saved);
  EXPECT_EQ(r.end(), 24u);
}

}  // namespace
}  // namespace v3c
