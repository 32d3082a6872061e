// The arithmetic-coded displacement decoder (ISO/IEC 23090-29 Annex J) on hand-made data units:
// what coded data of all zero bits decodes to, the inverse quantisation's arithmetic and its
// zone-0 offsets, and bad input. (s2 and s5 check it against the reference decoder:
// stage_dumps_test, conformance_logs_test.)
#include <gtest/gtest.h>

#include <vector>

#include "v3c/decoder/displacement/displacement_decoder.hpp"

namespace v3c::decoder {
namespace {

DisplacementHeader header(std::vector<uint32_t> counts, std::vector<uint8_t> subblocks_minus1) {
  DisplacementHeader h;
  h.dh_type = kIDispl;
  h.dh_subdivision_iteration_count = static_cast<uint8_t>(counts.size() - 1);
  h.dh_vertex_count_lod = std::move(counts);
  h.dh_num_subblock_lod_minus1 = std::move(subblocks_minus1);
  for (uint8_t s : h.dh_num_subblock_lod_minus1) h.dh_lod_split_flag.push_back(s != 0);
  return h;
}

DisplSequenceParameterSet sequence(uint8_t qp, unsigned components) {
  DisplSequenceParameterSet s;
  s.dsps_single_dimension_flag = components == 1;
  s.dsps_geometry_3d_bit_depth_minus1 = 9;
  s.quantization.dqp_quantization_parameters.assign(components, qp);
  s.quantization.dqp_log2_lod_inverse_scale.assign(components, 1);
  return s;
}

// Code bits of zero decode every bin as 0 (the code is below every split): every coded-sub-block
// flag is 0 and every level 0, whatever the counts.
TEST(DisplacementDecoding, ZeroBitsAreNoCodedSubBlocks) {
  const DisplacementHeader h = header({5, 11, 40}, {0, 0, 3});
  DisplacementLevels levels;
  const std::vector<uint8_t> zeros(8, 0);
  ASSERT_TRUE(decode_displacement_levels(zeros, h, 3, 1000, levels).ok());
  ASSERT_EQ(levels.size(), 56u);
  for (const auto& v : levels) EXPECT_EQ(v, (std::array<int64_t, 3>{0, 0, 0}));
}

// The fixed-point inverse quantisation, by the standard's scale table: QP 30 on a 10-bit
// geometry is 2580 << 10 in LoD 0, doubled a LoD (log2 scale 1); a level l in 1/64 units becomes
// round(l * scale / 2^23). A zero gets its zone-0 offset: +(2^29 >> 6) + (2^29 >> 8), which
// rounds to 1/64.
TEST(DisplacementDecoding, InverseQuantisationInFixedPoint) {
  DisplacementHeader h = header({2, 2}, {0, 0});
  const DisplSequenceParameterSet dsps = sequence(30, 1);
  const DisplFrameParameterSet dfps;
  DisplacementLevels levels = {{64, 0, 0}, {-3 * 64, 0, 0}, {5 * 64, 0, 0}, {0, 0, 0}};
  ASSERT_TRUE(dequantize_displacement_levels(levels, h, dsps, dfps).ok());
  auto expected = [](int64_t level, int64_t scale) {
    const int64_t v = level * 64 * scale;
    return v < 0 ? -((-v + (1 << 22)) >> 23) : (v + (1 << 22)) >> 23;
  };
  const int64_t s0 = int64_t{2580} << 10, s1 = s0 << 1;
  EXPECT_EQ(levels[0][0], expected(1, s0));
  EXPECT_EQ(levels[1][0], expected(-3, s0));
  EXPECT_EQ(levels[2][0], expected(5, s1));
  EXPECT_EQ(levels[3][0], 0);

  DisplSequenceParameterSet with_offsets = dsps;
  with_offsets.dsps_inverse_quantization_offset_present_flag = true;
  h.dh_iq_offset_flag = true;
  h.iq_offsets.assign(2, std::vector<std::array<DisplIqOffset, 3>>(1));
  h.iq_offsets[0][0][0] = {false, 6, 8};
  h.iq_offsets[1][0][0] = {false, 0, 0};  // predicted from LoD 0: 6 and 8 again
  DisplacementLevels zeros = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  ASSERT_TRUE(dequantize_displacement_levels(zeros, h, with_offsets, dfps).ok());
  const int64_t offset = ((int64_t{1} << 29) >> 6) + ((int64_t{1} << 29) >> 8);
  for (const auto& v : zeros) EXPECT_EQ(v[0], (offset + (1 << 22)) >> 23);
}

TEST(DisplacementDecoding, BadDataUnitsAreErrors) {
  DisplacementLevels levels;
  // More vertices than allowed: refused before anything is allocated.
  const Status big = decode_displacement_levels({}, header({600, 600}, {0, 0}), 1, 1000, levels);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().message.find("1200 vertices, more than the 1000 allowed"),
            std::string::npos)
      << big.error().message;
  // One bits: coded sub-blocks whose levels go on past the payload's 4 bytes, or whose
  // remainder prefix never ends.
  const std::vector<uint8_t> ones(4, 0xFF);
  const Status past = decode_displacement_levels(ones, header({500}, {0}), 1, 1000, levels);
  ASSERT_FALSE(past.ok());
  const std::string& m = past.error().message;
  EXPECT_TRUE(m.find("bytes more than the 4 of its payload") != std::string::npos ||
              m.find("prefix runs on") != std::string::npos)
      << m;
  // A quantisation parameter outside 4..100.
  DisplacementLevels one = {{64, 0, 0}};
  const Status qp = dequantize_displacement_levels(one, header({1}, {0}), sequence(120, 1), {});
  ASSERT_FALSE(qp.ok());
  EXPECT_NE(qp.error().message.find("is 120, outside 4..100"), std::string::npos)
      << qp.error().message;
}

}  // namespace
}  // namespace v3c::decoder
