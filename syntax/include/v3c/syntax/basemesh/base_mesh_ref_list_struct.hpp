// base_mesh_ref_list_struct (ISO/IEC 23090-29 Annex H): the reference mesh frame list of the
// BMSPS and of a submesh header.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct BaseMeshRefListStruct {
  uint32_t num_ref_entries = 0;
  std::vector<uint8_t> st_ref_mesh_frame_flag;
  std::vector<uint32_t> abs_delta_mfoc_st;
  std::vector<uint8_t> strmf_entry_sign_flag;
  std::vector<uint32_t> mfoc_lsb_lt;

  size_t long_term_entries() const {
    size_t n = 0;
    for (uint32_t i = 0; i < num_ref_entries && i < st_ref_mesh_frame_flag.size(); ++i)
      n += st_ref_mesh_frame_flag[i] ? 0u : 1u;
    return n;
  }
};

// `rls_idx` indexes the list in the BMSPS; a submesh header's own list has rls_idx = the count
// of BMSPS lists. `long_term` is bmsps_long_term_ref_mesh_frames_flag; `mfoc_bits` is
// bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4 + 4.
template <class V, class R>
Status base_mesh_ref_list_struct(V& v, R& r, unsigned rls_idx, bool long_term, unsigned mfoc_bits);

}  // namespace v3c
