// The descriptors of ref_list_struct.hpp and their instantiations.
#include "v3c/syntax/atlas/ref_list_struct.hpp"

namespace v3c {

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

template Status ref_list_struct(Measurer&, const RefListStruct&, unsigned int, bool, unsigned int);
template Status ref_list_struct(Reader&, RefListStruct&, unsigned int, bool, unsigned int);
template Status ref_list_struct(Writer&, RefListStruct&, unsigned int, bool, unsigned int);
template Status ref_list_struct(Writer&, const RefListStruct&, unsigned int, bool, unsigned int);

}  // namespace v3c
