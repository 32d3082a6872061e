// Emulation prevention: extraction with a position map, and insertion, per H.265 7.4.2.
#include <gtest/gtest.h>

#include "v3c/syntax/rbsp.hpp"

namespace v3c {
namespace {

TEST(Rbsp, RemovesEmulationPreventionBytesAndMapsPositions) {
  // payload: 00 00 03 01 | 25 | 00 00 03 00 | 00 00 03 03
  const std::vector<uint8_t> payload{0x00, 0x00, 0x03, 0x01, 0x25, 0x00, 0x00,
                                     0x03, 0x00, 0x00, 0x00, 0x03, 0x03};
  const Rbsp r = extract_rbsp(payload, 100);
  EXPECT_EQ(r.bytes,
            (std::vector<uint8_t>{0x00, 0x00, 0x01, 0x25, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03}));
  EXPECT_EQ(r.map.removed_before, (std::vector<uint64_t>{2, 6, 9}));
  // RBSP byte 0 is file byte 100; RBSP byte 2 (after the first 0x03) is file byte 103.
  EXPECT_EQ(r.map.file_bit(0), 800u);
  EXPECT_EQ(r.map.file_bit(2 * 8 + 3), (103u * 8) + 3);
  EXPECT_EQ(r.map.file_bit(3 * 8), 104u * 8);
  EXPECT_EQ(r.map.file_bit(6 * 8), 108u * 8);
  EXPECT_EQ(r.map.file_bit(9 * 8), 112u * 8);
}

// 00 00 03 followed by a byte above 0x03 is never written by emulation prevention: the 0x03 is
// removed as a decoder removes it, and its place is reported. At the end of the payload, and
// before 0x00..0x03, it is an ordinary emulation_prevention_three_byte.
TEST(Rbsp, ReportsAThreeByteFollowedByAByteAboveThree) {
  const std::vector<uint8_t> payload{0x00, 0x00, 0x03, 0x20, 0x00, 0x00, 0x03, 0x03,
                                     0x00, 0x00, 0x03, 0x04, 0x00, 0x00, 0x03};
  const Rbsp r = extract_rbsp(payload, 0);
  EXPECT_EQ(r.bytes, (std::vector<uint8_t>{0x00, 0x00, 0x20, 0x00, 0x00, 0x03, 0x00, 0x00, 0x04,
                                           0x00, 0x00}));
  EXPECT_EQ(r.map.removed_before, (std::vector<uint64_t>{2, 5, 8, 11}));
  EXPECT_EQ(r.misplaced, (std::vector<uint64_t>{2, 10}));
  EXPECT_TRUE(extract_rbsp(std::vector<uint8_t>{0x00, 0x00, 0x03, 0x01}, 0).misplaced.empty());
}

TEST(Rbsp, InsertionIsTheInverseOfExtraction) {
  const std::vector<std::vector<uint8_t>> cases{{},
                                                {0x00},
                                                {0x00, 0x00},
                                                {0x00, 0x00, 0x00},
                                                {0x00, 0x00, 0x01},
                                                {0x00, 0x00, 0x02, 0x00, 0x00, 0x03},
                                                {0x00, 0x00, 0x04},
                                                {0x12, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80}};
  for (const auto& rbsp : cases) {
    const auto nal = insert_emulation_prevention(rbsp);
    // No 00 00 00, 00 00 01 or 00 00 02 remains; 00 00 03 only as an inserted byte.
    for (size_t i = 2; i < nal.size(); ++i) {
      if (nal[i - 2] == 0 && nal[i - 1] == 0) {
        EXPECT_GE(nal[i], 0x03) << "at " << i;
      }
    }
    EXPECT_EQ(extract_rbsp(nal, 0).bytes, rbsp);
  }
}

TEST(Rbsp, AppendsEmulationPreventionAfterTrailingZeros) {
  const std::vector<uint8_t> rbsp{0x80, 0x00, 0x00};
  EXPECT_EQ(insert_emulation_prevention(rbsp), (std::vector<uint8_t>{0x80, 0x00, 0x00, 0x03}));
}

}  // namespace
}  // namespace v3c
