// st_ref_pic_set of HEVC (ITU-T H.265 7.3.7), with the derivation of DeltaPocS0/S1 and
// UsedByCurrPicS0/S1 (7.4.8) that later sets predicted from this one need for their element
// counts, and a slice header for NumPicTotalCurr.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct HevcStRefPicSet {
  bool inter_ref_pic_set_prediction_flag = false;
  uint32_t delta_idx_minus1 = 0;
  bool delta_rps_sign = false;
  uint32_t abs_delta_rps_minus1 = 0;
  std::vector<uint8_t> used_by_curr_pic_flag;  // [j], NumDeltaPocs[RefRpsIdx] + 1 of them
  std::vector<uint8_t> use_delta_flag;
  uint32_t num_negative_pics = 0;
  uint32_t num_positive_pics = 0;
  std::vector<uint32_t> delta_poc_s0_minus1;
  std::vector<uint8_t> used_by_curr_pic_s0_flag;
  std::vector<uint32_t> delta_poc_s1_minus1;
  std::vector<uint8_t> used_by_curr_pic_s1_flag;
};

// DeltaPocS0 and DeltaPocS1 of one set (their sizes are NumNegativePics and NumPositivePics),
// with UsedByCurrPicS0 and UsedByCurrPicS1.
struct HevcRpsDeltas {
  std::vector<int32_t> s0;
  std::vector<int32_t> s1;
  std::vector<uint8_t> used_s0;
  std::vector<uint8_t> used_s1;
  size_t num_delta_pocs() const { return s0.size() + s1.size(); }
  // The pictures of the set the current picture may reference (its part of NumPicTotalCurr).
  unsigned num_used() const {
    unsigned n = 0;
    for (uint8_t u : used_s0) n += u;
    for (uint8_t u : used_s1) n += u;
    return n;
  }
};

// More pictures than a DPB can hold (MaxDpbSize is at most 16) is an error of the stream.
constexpr uint32_t kHevcMaxRpsPictures = 16;

// `deltas` holds the sets 0..stRpsIdx-1 of the SPS; the derived one is appended.
template <class V, class R>
Status hevc_st_ref_pic_set(V& v, R& r, unsigned st_rps_idx, unsigned num_short_term_ref_pic_sets,
                           std::vector<HevcRpsDeltas>& deltas);

}  // namespace v3c
