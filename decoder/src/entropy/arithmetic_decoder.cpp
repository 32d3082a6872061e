#include "arithmetic_decoder.hpp"

namespace v3c::decoder {

void ArithmeticDecoder::start(std::span<const uint8_t> packet) {
  packet_ = packet;
  position_ = 0;
  overrun_ = 0;
  range_ = 0xFFFF0000u;
  counter_ = 1;
  code_ = next_byte() << 24;
  code_ |= next_byte() << 16;
}

unsigned ArithmeticDecoder::decode_bypass() {
  Context half = kContextStart;
  return decode(half);
}

}  // namespace v3c::decoder
