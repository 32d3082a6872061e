#include "arithmetic_decoder.hpp"

namespace v3c::decoder {

void ArithmeticDecoder::start(std::span<const uint8_t> packet) {
  packet_ = packet;
  position_ = 0;
  window_ = 0;
  valid_ = 0;
  shifts_ = 0;
  range_ = 0xFFFF0000u;
  refill();
}

void ArithmeticDecoder::refill() {
  while (valid_ <= 56) {
    const uint64_t byte = position_ < packet_.size() ? packet_[position_++] : 0xFF;
    window_ |= byte << (56 - valid_);
    valid_ += 8;
  }
}

}  // namespace v3c::decoder
