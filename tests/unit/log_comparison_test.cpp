// Conformance logs compared as the reference decoder's checker compares them: key by key, spaces
// and header lines ignored, the first difference named with its frame.
#include <gtest/gtest.h>

#include "v3c/conformance/log_comparison.hpp"

namespace v3c::conformance {
namespace {

constexpr const char* kLog =
    "**********BASEMESH BITSTREAM**********\n"
    "IdxOutOrderCntVal = 0, NumSubmeshes = 1,\n"
    "SubmeshID = 0, NumVertices = 215, MD5checkSumSubmesh = aa,\n"
    "IdxOutOrderCntVal = 1, NumSubmeshes = 1,\n"
    "SubmeshID = 0, NumVertices = 215, MD5checkSumSubmesh = bb,\n";

TEST(LogComparison, SpacesAndHeadersAreIgnored) {
  const std::string respaced =
      "*****other header*****\n"
      "IdxOutOrderCntVal=0,NumSubmeshes=1,\n"
      "  SubmeshID =  0, NumVertices = 215,   MD5checkSumSubmesh = aa,\n"
      "\n"
      "IdxOutOrderCntVal = 1, NumSubmeshes = 1,\n"
      "SubmeshID = 0, NumVertices = 215, MD5checkSumSubmesh = bb,";
  const LogComparison c = compare_logs(kLog, respaced);
  EXPECT_TRUE(c.equal());
  EXPECT_EQ(c.expected_records, 4u);
  EXPECT_EQ(c.actual_records, 4u);
  EXPECT_EQ(c.equal_records, 4u);
}

TEST(LogComparison, TheFirstDifferenceIsNamedWithItsFrame) {
  std::string changed = kLog;
  changed.replace(changed.rfind("bb"), 2, "cc");
  const LogComparison c = compare_logs(kLog, changed);
  ASSERT_FALSE(c.equal());
  EXPECT_EQ(c.equal_records, 3u);
  EXPECT_EQ(c.first->frame, "1");
  EXPECT_EQ(c.first->key, "MD5checkSumSubmesh");
  EXPECT_EQ(c.first->expected, "bb");
  EXPECT_EQ(c.first->actual, "cc");
  EXPECT_EQ(c.first->expected_line, 5u);
}

TEST(LogComparison, AMissingLineIsADifference) {
  std::string shorter = kLog;
  shorter.erase(shorter.find("IdxOutOrderCntVal = 1"));
  const LogComparison c = compare_logs(kLog, shorter);
  ASSERT_FALSE(c.equal());
  EXPECT_EQ(c.first->key, "IdxOutOrderCntVal");
  EXPECT_EQ(c.first->expected, "1");
  EXPECT_EQ(c.first->actual, "");
  EXPECT_EQ(c.first->actual_line, 0u);
}

}  // namespace
}  // namespace v3c::conformance
