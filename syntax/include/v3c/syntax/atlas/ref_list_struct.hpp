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
Status ref_list_struct(V& v, R& r, unsigned rls_idx, bool long_term, unsigned afoc_bits) {
  auto scope = v.scope(Name("ref_list_struct", rls_idx), "ISO/IEC 23090-5 8.3.6.12");
  TRY(v.ue("num_ref_entries", r.num_ref_entries));
  TRY(v.resize(r.st_ref_atlas_frame_flag, r.num_ref_entries, 1, "num_ref_entries"));
  TRY(v.resize(r.abs_delta_afoc_st, r.num_ref_entries, 0, "num_ref_entries"));
  TRY(v.resize(r.straf_entry_sign_flag, r.num_ref_entries, 0, "num_ref_entries"));
  TRY(v.resize(r.afoc_lsb_lt, r.num_ref_entries, 0, "num_ref_entries"));
  for (uint32_t i = 0; i < r.num_ref_entries; ++i) {
    if (long_term) {
      TRY(v.u(1, Name("st_ref_atlas_frame_flag", i), r.st_ref_atlas_frame_flag[i]));
    } else {
      TRY(v.infer(Name("st_ref_atlas_frame_flag", i), r.st_ref_atlas_frame_flag[i], 1));
    }
    if (r.st_ref_atlas_frame_flag[i]) {
      TRY(v.ue(Name("abs_delta_afoc_st", i), r.abs_delta_afoc_st[i]));
      if (r.abs_delta_afoc_st[i] > 0) {
        TRY(v.u(1, Name("straf_entry_sign_flag", i), r.straf_entry_sign_flag[i]));
      } else {
        TRY(v.infer(Name("straf_entry_sign_flag", i), r.straf_entry_sign_flag[i], 1));
      }
    } else {
      TRY(v.u(afoc_bits, Name("afoc_lsb_lt", i), r.afoc_lsb_lt[i]));
    }
  }
  return {};
}

}  // namespace v3c
