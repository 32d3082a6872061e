#include "v3c/syntax/bit_reader.hpp"

#include <algorithm>

namespace v3c {

uint64_t PositionMap::file_bit(uint64_t bit) const {
  if (removed_before.empty()) return base_bit + bit;
  const uint64_t byte = bit / 8;
  const auto n =
      static_cast<uint64_t>(std::upper_bound(removed_before.begin(), removed_before.end(), byte) -
                            removed_before.begin());
  return base_bit + bit + 8 * n;
}

uint64_t BitReader::read_slow(unsigned n) {
  if (n == 0) return 0;
  if (n > 64 || n > end_ - pos_) {
    error_ = true;
    pos_ = end_;
    return 0;
  }
  uint64_t value = 0;
  uint64_t pos = pos_;
  unsigned left = n;
  while (left > 0) {
    const unsigned in_byte = 8 - static_cast<unsigned>(pos & 7);
    const unsigned take = std::min(in_byte, left);
    const unsigned shift = in_byte - take;
    const uint64_t bits = (static_cast<uint64_t>(data_[pos >> 3]) >> shift) & ((1u << take) - 1);
    value = (value << take) | bits;
    pos += take;
    left -= take;
  }
  pos_ = pos;
  return value;
}

uint64_t BitReader::peek(unsigned n) const {
  BitReader copy = *this;
  const uint64_t v = copy.read(n);
  return copy.error_ ? 0 : v;
}

uint64_t BitReader::read_ue_slow() {
  unsigned zeros = 0;
  while (true) {
    if (pos_ >= end_) {
      error_ = true;
      return 0;
    }
    const bool bit = (data_[pos_ >> 3] >> (7 - (pos_ & 7))) & 1;
    ++pos_;
    if (bit) break;
    if (++zeros > 32) {
      error_ = true;
      return 0;
    }
  }
  if (zeros == 0) return 0;
  const uint64_t suffix = read(zeros);
  if (error_) return 0;
  return (uint64_t{1} << zeros) - 1 + suffix;
}

bool BitReader::more_rbsp_data() const {
  if (pos_ >= end_) return false;
  // Find the last bit equal to 1 in the range: that is the rbsp_stop_one_bit.
  uint64_t last = end_;
  while (last > pos_) {
    --last;
    if ((data_[last >> 3] >> (7 - (last & 7))) & 1) return last > pos_;
  }
  return false;
}

uint64_t BitReader::push_end(uint64_t n_bits) {
  const uint64_t old = end_;
  end_ = n_bits <= end_ - pos_ ? pos_ + n_bits : end_;
  return old;
}

}  // namespace v3c
