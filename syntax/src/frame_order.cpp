#include "v3c/syntax/v3c/frame_order.hpp"

#include <algorithm>

namespace v3c {

FrameOrder FrameOrderCounter::start(uint32_t lsb, unsigned lsb_bits, bool restarts,
                                    uint32_t sequence_set) {
  const int64_t max_lsb = int64_t{1} << std::min(lsb_bits, 32u);
  int64_t msb = 0;
  if (frames_ > 0 && !restarts) {
    const int64_t l = lsb, prev = last_lsb_;
    msb = last_msb_;
    if (l < prev && prev - l >= max_lsb / 2) msb += max_lsb;
    if (l > prev && l - prev > max_lsb / 2) msb -= max_lsb;
  }
  const int64_t order = msb + lsb;
  const auto slot = static_cast<uint64_t>(std::max<int64_t>(0, order));
  const bool repeated = slot < run_seen_.size() && run_seen_[slot];
  if (frames_ > 0 && (sequence_set != last_set_ || repeated)) {
    run_base_ += run_frames_;
    run_frames_ = 0;
    run_seen_.clear();
  }
  // A count far beyond the run is not remembered (its repetition then goes unseen): the table
  // stays within a bit a frame of the run.
  if (slot < run_seen_.size() + (uint64_t{1} << 20)) {
    if (slot >= run_seen_.size()) run_seen_.resize(slot + 1, false);
    run_seen_[slot] = true;
  }
  FrameOrder f;
  f.decode_index = frames_++;
  f.order = order;
  f.frame_index = run_base_ + static_cast<uint64_t>(std::max<int64_t>(0, order));
  run_frames_ = std::max<uint64_t>(run_frames_, f.frame_index - run_base_ + 1);
  last_set_ = sequence_set;
  last_order_ = order;
  last_msb_ = msb;
  last_lsb_ = lsb;
  current_ = f;
  return f;
}

}  // namespace v3c
