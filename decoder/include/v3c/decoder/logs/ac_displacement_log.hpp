// The reference decoder's arithmetic-coded displacement log (V-DMC test model v14,
// *_conformance_dec_ac_displacement_log.txt): per displacement frame of a coded sequence, by
// frame order count, its displacement count and, per displacement slot, the number of values and
// the MD5 of the values as 3 little-endian doubles each (docs/hashes.md). A stream without
// arithmetic-coded displacements logs the header alone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "v3c/decoder/displacement/decoded_displacement.hpp"

namespace v3c::decoder {

// (sic)
inline constexpr const char* kAcDisplacementLogHeader = "**********DISPLACEMENT BISTREAM**********";

// What the log keeps of a frame: the counts and MD5s of its decoded displacements.
struct AcDisplacementLogFrame {
  struct Displacement {
    uint32_t displ_id = 0;
    size_t values = 0;
    std::string md5;
  };
  int64_t order = 0;
  uint64_t displacement_count = 1;
  std::vector<uint32_t> signalled_ids;
  std::vector<Displacement> displacements;  // the decoded ones
};
AcDisplacementLogFrame ac_displacement_log_frame(const DecodedDisplacementFrame& frame);

// The lines after the header, in any order of frames: one slot per order count from 0 to the
// largest, in each one a line per displacement index up to the largest count of any frame's DFPS;
// a slot without decoded values logs 0 of them and the MD5 of nothing.
std::vector<std::string> ac_displacement_log_lines(
    const std::vector<AcDisplacementLogFrame>& frames);

}  // namespace v3c::decoder
