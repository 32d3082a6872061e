#include "v3c/syntax/bit_writer.hpp"

#include <bit>

namespace v3c {

void BitWriter::write(uint64_t value, unsigned n) {
  while (n > 0) {
    const unsigned used = static_cast<unsigned>(bits_ & 7);
    if (used == 0) buf_.push_back(0);
    const unsigned room = 8 - used;
    const unsigned take = n < room ? n : room;
    const auto chunk = static_cast<uint8_t>((value >> (n - take)) & ((1u << take) - 1));
    buf_.back() = static_cast<uint8_t>(buf_.back() | (chunk << (room - take)));
    bits_ += take;
    n -= take;
  }
}

void BitWriter::write_ue(uint64_t value) {
  const uint64_t code = value + 1;
  const auto len = static_cast<unsigned>(std::bit_width(code));
  write(0, len - 1);
  write(code, len);
}

void BitWriter::write_bytes(std::span<const uint8_t> bytes) {
  if (byte_aligned()) {
    buf_.insert(buf_.end(), bytes.begin(), bytes.end());
    bits_ += 8 * static_cast<uint64_t>(bytes.size());
    return;
  }
  for (uint8_t b : bytes) write(b, 8);
}

unsigned ue_bits(uint64_t value) {
  return 2 * static_cast<unsigned>(std::bit_width(value + 1)) - 1;
}

}  // namespace v3c
