// Frame order counts of the NAL sub-bitstreams (ISO/IEC 23090-5 8.2.3.1 for the atlas; ISO/IEC
// 23090-29 derives the base-mesh and displacement counts the same way): a coded frame starts
// where a layer's order count LSBs differ from the previous layer's, its MSBs follow the LSBs'
// wrap, and a BLA or IDR frame starts the count again. Each frame also gets an index over the
// whole stream that orders the frames for output: its order count plus the frames of the
// sequences before it.
#pragma once

#include <cstdint>
#include <vector>

namespace v3c {

struct FrameOrder {
  uint64_t decode_index = 0;  // in decoding order
  int64_t order = 0;          // the order count (AtlasFrmOrderCntVal and its likes)
  uint64_t frame_index = 0;   // output position over the stream (the test model's frame index)
};

class FrameOrderCounter {
 public:
  // Whether a layer with these LSBs starts a frame.
  bool starts_frame(uint32_t lsb) const { return frames_ == 0 || lsb != last_lsb_; }

  // Starts a frame: `lsb_bits` is the active sequence parameter set's count of LSB bits,
  // `restarts` whether the frame is a BLA or IDR frame, `sequence_set` the active sequence
  // parameter set's id. A new run of frame indices starts where the sequence parameter set
  // changes (as the test model counts) or an order count comes again that the run already had
  // (a count that starts again without a restarting frame); counts that go down without
  // repeating are frames coded ahead of their output (random access), in the same run.
  FrameOrder start(uint32_t lsb, unsigned lsb_bits, bool restarts, uint32_t sequence_set);

  // The frame a layer with these LSBs belongs to, started here when the layer starts one.
  const FrameOrder& frame_of(uint32_t lsb, unsigned lsb_bits, bool restarts,
                             uint32_t sequence_set) {
    if (starts_frame(lsb)) start(lsb, lsb_bits, restarts, sequence_set);
    return current_;
  }
  const FrameOrder& current() const { return current_; }  // the frame started last

  uint64_t frames() const { return frames_; }

 private:
  FrameOrder current_;
  uint64_t frames_ = 0;
  uint32_t last_lsb_ = 0;
  int64_t last_msb_ = 0;
  int64_t last_order_ = 0;
  uint32_t last_set_ = 0;
  uint64_t run_base_ = 0;       // frame index of the current run's order count 0
  uint64_t run_frames_ = 0;     // frames the current run spans (largest order count + 1)
  std::vector<bool> run_seen_;  // the order counts the current run has had
};

}  // namespace v3c
