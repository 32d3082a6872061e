// The reference list structure of the AC-displacement sub-bitstream (ISO/IEC 23090-29 J.7.1.2).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct DisplRefListStruct {
  uint32_t num_ref_entries = 0;
  std::vector<uint8_t> st_ref_displ_frame_flag;
  std::vector<uint32_t> abs_delta_dfoc_st;
  std::vector<uint8_t> strdf_entry_sign_flag;
  std::vector<uint32_t> dfoc_lsb_lt;

  size_t long_term_entries() const {
    size_t n = 0;
    for (size_t i = 0; i < st_ref_displ_frame_flag.size(); ++i)
      n += st_ref_displ_frame_flag[i] ? 0u : 1u;
    return n;
  }
};

// `rls_idx` indexes the list in the DSPS; the header's own list has rls_idx = the count of DSPS
// lists. `long_term` is dsps_long_term_ref_displ_frames_flag; `dfoc_bits` is
// dsps_log2_max_displ_frame_order_cnt_lsb_minus4 + 4.
template <class V, class R>
Status displ_ref_list_struct(V& v, R& r, size_t rls_idx, bool long_term, unsigned dfoc_bits);

}  // namespace v3c
