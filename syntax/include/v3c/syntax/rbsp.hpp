// Emulation prevention (ISO/IEC 23090-5 8.3.5 / ITU-T H.265 7.4.2): NAL unit payload <-> RBSP.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "v3c/syntax/bit_reader.hpp"

namespace v3c {

struct Rbsp {
  std::vector<uint8_t> bytes;
  PositionMap map;  // RBSP bit -> file bit
  // Payload offsets of the 0x03 bytes removed although the byte after them is above 0x03, which
  // an encoder never writes (H.265 7.4.2: 0x000003 is followed by 0x00..0x03 or nothing).
  std::vector<uint64_t> misplaced;
};

// Removes every emulation_prevention_three_byte (0x03 after 0x00 0x00) from a NAL unit payload
// that starts at file byte `file_offset`, keeping where each one stood, as a decoder does.
Rbsp extract_rbsp(std::span<const uint8_t> payload, uint64_t file_offset);
// The same into `out`, whose memory a caller extracting payload after payload keeps.
void extract_rbsp(std::span<const uint8_t> payload, uint64_t file_offset, Rbsp& out);

// The reverse: inserts 0x03 wherever 0x00 0x00 is followed by a byte <= 0x03, and after a
// payload that would end in 0x00 0x00 (H.265 7.4.2: the last byte of a NAL unit is never 0x00).
std::vector<uint8_t> insert_emulation_prevention(std::span<const uint8_t> rbsp);

// Whether a NAL unit payload holds 0x000000, 0x000001 or 0x000002, which emulation prevention
// rules out: the payload was written without it.
bool lacks_emulation_prevention(std::span<const uint8_t> payload);

}  // namespace v3c
