// Arithmetic-coded displacement decoding (ISO/IEC 23090-29 Annex J, the V3C_ADD sub-bitstream):
// each displacement layer of a displacement frame decoded to the displacements the reference
// decoder hands to the reconstruction, frames given in decoding order.
//
// A data unit's arithmetic-coded data holds one quantised level per vertex and component, in the
// order dimension, level of detail (dh_vertex_count_lod vertices each), sub-block (the level's
// vertices in dh_num_subblock_lod_minus1 + 1 runs of the smallest power of two that covers them,
// each behind a coded-sub-block flag), vertex; a level is a greater-than-0 flag, a bypass sign,
// greater-than-1..3 flags and an exp-Golomb remainder, on contexts fresh for every data unit.
// Levels are inverse quantised in fixed point, in 1/64 units (the QP chain DSPS, DFPS, header,
// the standard's scale table, inverse-quantisation offsets); an inter layer then adds, per level
// of detail it predicts, its reference frame's reconstructed values.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <vector>

#include "v3c/decoder/displacement/decoded_displacement.hpp"
#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/syntax/displacement/displacement_layer.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

// The entropy decoding of a data unit's coded data: every vertex's quantised level in 1/64 units
// (level << 6), in level-of-detail order. `components` is 1 with dsps_single_dimension_flag, else
// 3. More than `max_vertices` vertices in the header, a remainder that does not end, or data that
// needs more bytes than the payload has are errors.
[[nodiscard]] Status decode_displacement_levels(std::span<const uint8_t> payload,
                                                const DisplacementHeader& header,
                                                unsigned components, uint64_t max_vertices,
                                                DisplacementLevels& out);

// Inverse quantisation of decoded levels in place, with the header's parameter sets: each value
// scaled by its level of detail's and component's inverse scale, moved by its zone's
// inverse-quantisation offset, and rounded (half away from zero) to 1/64 units.
[[nodiscard]] Status dequantize_displacement_levels(DisplacementLevels& levels,
                                                    const DisplacementHeader& header,
                                                    const DisplSequenceParameterSet& dsps,
                                                    const DisplFrameParameterSet& dfps);

class DisplacementDecoder {
 public:
  // Frames kept for reference: the largest decoded frame buffer, and the current frame.
  static constexpr size_t kKeptFrames = 17;
  // The memory a layer's values take, per vertex (its levels and its reconstruction).
  static constexpr uint64_t kBytesPerVertex = 48;

  // `limits`: max_memory bounds one layer's values.
  explicit DisplacementDecoder(Limits limits = {}) : limits_(limits) {}

  // Decodes a frame, given in decoding order. A layer that fails keeps its failure in its
  // DecodedDisplacement and the others are still decoded; the first failure is returned.
  [[nodiscard]] Status decode(const MeshFrame& frame,
                              std::shared_ptr<const DecodedDisplacementFrame>& out);

 private:
  [[nodiscard]] Status decode_layer(const FrameLayer& layer, int64_t order,
                                    DecodedDisplacement& out) const;
  // The kept layer of displacement `displ_id` of the most recent frame of order count `order`.
  const DecodedDisplacement* reference(int64_t order, uint32_t displ_id) const;
  Limits limits_;
  std::deque<std::shared_ptr<const DecodedDisplacementFrame>> kept_;
};

}  // namespace v3c::decoder
