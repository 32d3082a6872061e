// ref_list_struct (ISO/IEC 23090-5 8.3.6.12).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct RefListStruct {
  uint32_t num_ref_entries = 0;
  std::vector<uint8_t> st_ref_atlas_frame_flag;
  std::vector<uint32_t> abs_delta_afoc_st;
  std::vector<uint8_t> straf_entry_sign_flag;
  std::vector<uint32_t> afoc_lsb_lt;

  size_t long_term_entries() const {
    size_t n = 0;
    for (uint32_t i = 0; i < num_ref_entries && i < st_ref_atlas_frame_flag.size(); ++i)
      n += st_ref_atlas_frame_flag[i] ? 0u : 1u;
    return n;
  }
};

// `rls_idx` indexes the list in the ASPS; the tile header's own list has rls_idx = the count of
// ASPS lists. `long_term` is asps_long_term_ref_atlas_frames_flag; `afoc_bits` is
// asps_log2_max_atlas_frame_order_cnt_lsb_minus4 + 4.
template <class V, class R>
Status ref_list_struct(V& v, R& r, unsigned rls_idx, bool long_term, unsigned afoc_bits);

}  // namespace v3c
