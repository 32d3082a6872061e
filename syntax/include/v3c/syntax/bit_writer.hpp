// BitWriter: MSB-first writes into a growing byte buffer.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace v3c {

class BitWriter {
 public:
  void write(uint64_t value, unsigned n);  // the n low bits of value, MSB first; n <= 64
  void write_ue(uint64_t value);
  void write_bytes(std::span<const uint8_t> bytes);

  uint64_t position() const { return bits_; }
  bool byte_aligned() const { return (bits_ & 7) == 0; }
  // The bytes written so far; a partial last byte is padded with zero bits.
  const std::vector<uint8_t>& buffer() const { return buf_; }
  std::vector<uint8_t> take() {
    bits_ = 0;
    return std::move(buf_);
  }

 private:
  std::vector<uint8_t> buf_;
  uint64_t bits_ = 0;
};

// Number of bits of the ue(v) code of value.
unsigned ue_bits(uint64_t value);

}  // namespace v3c
