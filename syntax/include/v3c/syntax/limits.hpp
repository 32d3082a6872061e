// Resource limits: how much memory a stream may make v3c allocate, how many entries a count read
// from the stream may ask for, and how long one picture may take to decode, whatever the stream
// says. Exceeding one is an error naming the limit and the option that raises it
// (docs/limits.md gives the defaults and why).
#pragma once

#include <cstdint>
#include <string>

namespace v3c {

struct Limits {
  // Memory allocated for one stream beyond the input itself: the structures of the unit being
  // parsed (containers sized from counts, payload copies) and the decoder's picture buffers.
  uint64_t max_memory = uint64_t{2} << 30;
  // One decoded picture: width * height * planes * bytes per sample (above every HEVC level's
  // largest picture, 8192x4320, in 4:4:4 at 16 bits).
  uint64_t max_frame_memory = uint64_t{256} << 20;
  // Entries in any one list whose length the stream gives (patches in a tile, NAL units in a
  // unit, entries of a counted loop), on top of the bound by the bits left.
  uint64_t max_count = uint64_t{1} << 20;
  // Decoding time of one picture, in seconds.
  double max_frame_time = 60.0;
};

// The command-line options that raise each limit, for error messages.
inline constexpr const char* kMaxMemoryOption = "--max-memory";
inline constexpr const char* kMaxFrameMemoryOption = "--max-frame-memory";
inline constexpr const char* kMaxCountOption = "--max-count";
inline constexpr const char* kMaxFrameTimeOption = "--max-frame-time";

// The memory charged against Limits::max_memory by everything parsing one stream. Nested
// readers (of an RBSP) share their parent's.
struct MemoryBudget {
  Limits limits;
  uint64_t used = 0;
};

// "2147483648 bytes (2G)": a byte count, with its shortest form in the options' units.
inline std::string describe_bytes(uint64_t bytes) {
  std::string s = std::to_string(bytes) + " bytes";
  uint64_t n = bytes;
  int unit = -1;
  while (unit < 3 && n >= 1024 && n % 1024 == 0) {
    n /= 1024;
    ++unit;
  }
  if (unit >= 0) s += " (" + std::to_string(n) + "KMGT"[unit] + ")";
  return s;
}

}  // namespace v3c
