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
  if (frames_ > 0 && (sequence_set != last_set_ || order <= last_order_)) {
    run_base_ += run_frames_;
    run_frames_ = 0;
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
