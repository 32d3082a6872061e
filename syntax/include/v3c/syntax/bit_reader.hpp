// BitReader: MSB-first reads over a byte range with a sticky error flag. Positions are in bits
// from the start of the range; PositionMap turns them into absolute file positions.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace v3c {

// Maps a bit position inside a buffer to an absolute bit position in the file. A buffer taken
// straight from the file has only a base; an RBSP with emulation-prevention bytes removed also
// lists, in RBSP byte positions, where each removed byte stood.
struct PositionMap {
  uint64_t base_bit = 0;
  std::vector<uint64_t> removed_before;  // RBSP byte index before which one 0x03 was removed

  uint64_t file_bit(uint64_t bit) const;
};

class BitReader {
 public:
  BitReader() = default;
  explicit BitReader(std::span<const uint8_t> data)
      : data_(data.data()), size_bits_(static_cast<uint64_t>(data.size()) * 8), end_(size_bits_) {}

  // Reads n bits (0..64) MSB first. Past the end: returns 0, sets the error flag and leaves the
  // position at the end.
  uint64_t read(unsigned n) {
    // Fast path: 8 bytes at the current byte hold any field of up to 57 bits.
    if (n - 1 < 57 && n <= end_ - pos_ && (pos_ >> 3) + 8 <= (size_bits_ >> 3)) {
      const uint64_t value = (word() << (pos_ & 7)) >> (64 - n);
      pos_ += n;
      return value;
    }
    return read_slow(n);
  }
  // Reads an Exp-Golomb ue(v). More than 32 leading zeros or a truncated code set the error.
  uint64_t read_ue() {
    if ((pos_ >> 3) + 8 <= (size_bits_ >> 3)) {
      const uint64_t w = word() << (pos_ & 7);
      const auto zeros = static_cast<unsigned>(std::countl_zero(w));
      const unsigned len = 2 * zeros + 1;
      if (zeros <= 28 && len <= end_ - pos_) {
        pos_ += len;
        return (w >> (64 - len)) - 1;
      }
    }
    return read_ue_slow();
  }
  // True when a bit equal to 1 follows the next bit, i.e. the rest is not just rbsp_trailing_bits.
  bool more_rbsp_data() const;
  uint64_t peek(unsigned n) const;

  uint64_t position() const { return pos_; }
  uint64_t end() const { return end_; }
  uint64_t bits_left() const { return end_ - pos_; }
  bool byte_aligned() const { return (pos_ & 7) == 0; }
  bool error() const { return error_; }
  const uint8_t* data() const { return data_; }
  void seek(uint64_t bit) { pos_ = bit <= end_ ? bit : end_; }

  // Narrows the readable end to pos + n_bits (never beyond the current end); returns the old end.
  uint64_t push_end(uint64_t n_bits);
  void pop_end(uint64_t old_end) { end_ = old_end; }

 private:
  // The 8 bytes from the current byte on, big-endian; the caller checks they are in the buffer.
  uint64_t word() const {
    uint64_t w;
    std::memcpy(&w, data_ + (pos_ >> 3), 8);
    if constexpr (std::endian::native == std::endian::little) w = __builtin_bswap64(w);
    return w;
  }
  uint64_t read_slow(unsigned n);
  uint64_t read_ue_slow();

  const uint8_t* data_ = nullptr;
  uint64_t size_bits_ = 0;
  uint64_t end_ = 0;
  uint64_t pos_ = 0;
  bool error_ = false;
};

}  // namespace v3c
