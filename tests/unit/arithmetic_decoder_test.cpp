// The binary arithmetic decoder against the test model's procedure as its schroarith states it: a
// 32-bit code register shifted a bit at a time, a byte ORed in every 8 shifts, 0xFF bytes past
// the end of the packet. Random packets, random context choices, decoding far past the end.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "entropy/arithmetic_decoder.hpp"

namespace {

using v3c::decoder::ArithmeticDecoder;
using v3c::decoder::Context;
using v3c::decoder::kContextStart;

class ModelDecoder {
 public:
  explicit ModelDecoder(std::span<const uint8_t> packet) : packet_(packet) {
    code_ = next_byte() << 24;
    code_ |= next_byte() << 16;
  }
  unsigned decode(Context& context) {
    while (range_ <= 0x40000000u) {
      if (--counter_ == 0) {
        code_ |= next_byte() << 8;
        counter_ = 8;
      }
      range_ <<= 1;
      code_ <<= 1;
    }
    const uint32_t split = ((range_ >> 16) * context) & 0xFFFF0000u;
    const unsigned bin = code_ >= split ? 1u : 0u;
    if (bin) {
      code_ -= split;
      range_ -= split;
    } else {
      range_ = split;
    }
    const unsigned k = context >> 8;
    const auto& step = v3c::decoder::detail::kStep;
    context = static_cast<Context>(bin ? context - step[k] : context + step[255 - k]);
    return bin;
  }
  unsigned decode_bypass() {
    Context half = kContextStart;
    return decode(half);
  }
  uint64_t overrun() const { return overrun_; }

 private:
  uint32_t next_byte() {
    if (position_ < packet_.size()) return packet_[position_++];
    ++overrun_;
    return 0xFF;
  }
  std::span<const uint8_t> packet_;
  size_t position_ = 0;
  uint64_t overrun_ = 0;
  uint32_t range_ = 0xFFFF0000u;
  uint32_t code_ = 0;
  int counter_ = 1;
};

TEST(ArithmeticDecoder, DecodesAsTheModelsBitAtATimeProcedure) {
  std::mt19937 random(20261225);
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<uint8_t> packet(random() % 80);
    // Some packets of skewed bytes, so that contexts run to their extremes.
    const bool skewed = trial % 4 == 0;
    for (uint8_t& b : packet)
      b = static_cast<uint8_t>(skewed ? (random() % 8 ? 0 : 0xFF) : random());
    ArithmeticDecoder ours;
    ours.start(packet);
    ModelDecoder model(packet);
    std::vector<Context> ours_contexts(6, kContextStart), model_contexts(6, kContextStart);
    // Far past the end: about 20 bins a byte and then as many again.
    const int bins = 40 * static_cast<int>(packet.size()) + 64;
    for (int i = 0; i < bins; ++i) {
      const auto choice = static_cast<size_t>(random() % 7);
      if (choice == 6) {
        ASSERT_EQ(ours.decode_bypass(), model.decode_bypass()) << "trial " << trial << " bin " << i;
      } else {
        ASSERT_EQ(ours.decode(ours_contexts[choice]), model.decode(model_contexts[choice]))
            << "trial " << trial << " bin " << i;
        ASSERT_EQ(ours_contexts[choice], model_contexts[choice]);
      }
      ASSERT_EQ(ours.overrun(), model.overrun()) << "trial " << trial << " bin " << i;
    }
    EXPECT_GT(model.overrun(), 0u);
  }
}

TEST(ArithmeticDecoder, StartsAgainOnEachPacket) {
  const std::vector<uint8_t> a = {0x12, 0x34, 0x56, 0x78, 0x9A}, b = {0xFE, 0xDC};
  ArithmeticDecoder ours;
  ours.start(a);
  Context c = kContextStart;
  for (int i = 0; i < 100; ++i) ours.decode(c);
  ours.start(b);
  ModelDecoder model(b);
  Context ours_context = kContextStart, model_context = kContextStart;
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(ours.decode(ours_context), model.decode(model_context)) << "bin " << i;
    ASSERT_EQ(ours.overrun(), model.overrun());
  }
}

}  // namespace
