// The descriptors of base_mesh_ref_list_struct.hpp and their instantiations.
#include "v3c/syntax/basemesh/base_mesh_ref_list_struct.hpp"

namespace v3c {

template <class V, class R>
Status base_mesh_ref_list_struct(V& v, R& r, unsigned rls_idx, bool long_term, unsigned mfoc_bits) {
  auto scope = v.scope(Name("base_mesh_ref_list_struct", rls_idx), "ISO/IEC 23090-29 Annex H");
  TRY(v.ue("num_ref_entries", r.num_ref_entries));
  TRY(v.resize(r.st_ref_mesh_frame_flag, r.num_ref_entries, 1, "num_ref_entries"));
  TRY(v.resize(r.abs_delta_mfoc_st, r.num_ref_entries, 0, "num_ref_entries"));
  TRY(v.resize(r.strmf_entry_sign_flag, r.num_ref_entries, 0, "num_ref_entries"));
  TRY(v.resize(r.mfoc_lsb_lt, r.num_ref_entries, 0, "num_ref_entries"));
  for (uint32_t i = 0; i < r.num_ref_entries; ++i) {
    if (long_term) {
      TRY(v.u(1, Name("st_ref_mesh_frame_flag", i), r.st_ref_mesh_frame_flag[i]));
    } else {
      TRY(v.infer(Name("st_ref_mesh_frame_flag", i), r.st_ref_mesh_frame_flag[i], 1));
    }
    if (r.st_ref_mesh_frame_flag[i]) {
      TRY(v.ue(Name("abs_delta_mfoc_st", i), r.abs_delta_mfoc_st[i]));
      if (r.abs_delta_mfoc_st[i] > 0) {
        TRY(v.u(1, Name("strmf_entry_sign_flag", i), r.strmf_entry_sign_flag[i]));
      } else {
        TRY(v.infer(Name("strmf_entry_sign_flag", i), r.strmf_entry_sign_flag[i], 1));
      }
    } else {
      TRY(v.u(mfoc_bits, Name("mfoc_lsb_lt", i), r.mfoc_lsb_lt[i]));
    }
  }
  return {};
}

template Status base_mesh_ref_list_struct(Reader&, BaseMeshRefListStruct&, unsigned int, bool,
                                          unsigned int);
template Status base_mesh_ref_list_struct(Writer&, BaseMeshRefListStruct&, unsigned int, bool,
                                          unsigned int);
template Status base_mesh_ref_list_struct(Writer&, const BaseMeshRefListStruct&, unsigned int, bool,
                                          unsigned int);

}  // namespace v3c
