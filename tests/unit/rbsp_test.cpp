// Emulation prevention: extraction with a position map, and insertion, per H.265 7.4.2.
#include <gtest/gtest.h>

#include <random>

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

// The extraction as H.265 7.3.1.1 writes it, one byte at a time, and the check of
// lacks_emulation_prevention as its definition says it: the fast scans must agree with both.
struct ByteByByte {
  std::vector<uint8_t> rbsp;
  std::vector<uint64_t> removed_before, misplaced;
  bool forbidden = false;  // 0x000000, 0x000001 or 0x000002
};
ByteByByte byte_by_byte(const std::vector<uint8_t>& payload) {
  ByteByByte out;
  for (size_t i = 0; i < payload.size(); ++i) {
    if (i + 2 < payload.size() && payload[i] == 0 && payload[i + 1] == 0 && payload[i + 2] <= 2)
      out.forbidden = true;
    if (i + 2 < payload.size() && payload[i] == 0 && payload[i + 1] == 0 && payload[i + 2] == 3) {
      out.rbsp.push_back(0);
      out.rbsp.push_back(0);
      out.removed_before.push_back(out.rbsp.size());
      if (i + 3 < payload.size() && payload[i + 3] > 3) out.misplaced.push_back(i + 2);
      i += 2;  // the 0x03 is skipped
    } else {
      out.rbsp.push_back(payload[i]);
    }
  }
  return out;
}

TEST(Rbsp, FastScansAgreeWithTheByteByByteProcess) {
  std::mt19937 random(20261221);
  Rbsp reused;  // the out-parameter version, its memory kept from round to round
  for (unsigned round = 0; round < 20000; ++round) {
    // 0x00 in 1/16 to 8/16 of the bytes, 0x01..0x03 in 3/16: every pattern, near every edge.
    std::vector<uint8_t> payload(random() % 40);
    const unsigned zero_share = 1 + round % 8;
    for (uint8_t& b : payload) {
      const unsigned r = random() % 16;
      b = r < zero_share       ? 0
          : r < zero_share + 3 ? static_cast<uint8_t>(r - zero_share + 1)
                               : static_cast<uint8_t>(random());
    }
    const ByteByByte want = byte_by_byte(payload);
    const Rbsp got = extract_rbsp(payload, 0);
    ASSERT_EQ(got.bytes, want.rbsp) << "round " << round;
    ASSERT_EQ(got.map.removed_before, want.removed_before) << "round " << round;
    ASSERT_EQ(got.misplaced, want.misplaced) << "round " << round;
    ASSERT_EQ(lacks_emulation_prevention(payload), want.forbidden) << "round " << round;
    extract_rbsp(payload, round, reused);
    ASSERT_EQ(reused.bytes, want.rbsp) << "round " << round;
    ASSERT_EQ(reused.map.removed_before, want.removed_before) << "round " << round;
    ASSERT_EQ(reused.misplaced, want.misplaced) << "round " << round;
    ASSERT_EQ(reused.map.base_bit, 8 * uint64_t{round}) << "round " << round;
  }
}

}  // namespace
}  // namespace v3c
