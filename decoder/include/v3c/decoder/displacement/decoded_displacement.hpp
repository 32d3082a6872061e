// A decoded displacement frame of the arithmetic-coded displacement sub-bitstream (ISO/IEC
// 23090-29 Annex J): its layers' values as the displacement decoder leaves them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

// A value per vertex and component (components a 1-D stream does not code stay 0).
using DisplacementLevels = std::vector<std::array<int64_t, 3>>;

// The fixed-point precision of the decoded values: 1/64 units.
inline constexpr unsigned kDisplacementFractionBits = 6;

struct DecodedDisplacement {
  uint32_t displ_id = 0;  // dh_displ_id
  uint32_t type = 0;      // dh_type
  // The reconstructed values in 1/64 units, by vertex in level-of-detail order: what later frames
  // predict from. Empty for a layer without data (or one that could not be decoded).
  DisplacementLevels fixed;
  Status status;  // why it could not be decoded
  // The values as the reconstruction takes them: fixed / 64.
  std::vector<std::array<double, 3>> values() const;
};

struct DecodedDisplacementFrame {
  int64_t order = 0;  // the displacement frame order count
  uint64_t frame_index = 0;
  // The displacement count of the frame's DFPS (NumDispls) and its signalled ids (empty where
  // the ids are the indices).
  uint64_t displacement_count = 1;
  std::vector<uint32_t> signalled_ids;
  std::vector<DecodedDisplacement> displacements;  // in decoding order
  const DecodedDisplacement* find(uint32_t displ_id) const;
};

}  // namespace v3c::decoder
