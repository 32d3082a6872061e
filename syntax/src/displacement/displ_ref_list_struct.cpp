// The descriptors of displ_ref_list_struct.hpp and their instantiations.
#include "v3c/syntax/displacement/displ_ref_list_struct.hpp"

namespace v3c {

template <class V, class R>
Status displ_ref_list_struct(V& v, R& r, size_t rls_idx, bool long_term, unsigned dfoc_bits) {
  auto scope = v.scope(Name("displ_ref_list_struct", rls_idx), "ISO/IEC 23090-29 J.7.1.2");
  TRY(v.ue("num_ref_entries", r.num_ref_entries));
  TRY(v.resize(r.st_ref_displ_frame_flag, r.num_ref_entries, 1, "num_ref_entries"));
  TRY(v.resize(r.abs_delta_dfoc_st, r.num_ref_entries, 0, "num_ref_entries"));
  TRY(v.resize(r.strdf_entry_sign_flag, r.num_ref_entries, 0, "num_ref_entries"));
  TRY(v.resize(r.dfoc_lsb_lt, r.num_ref_entries, 0, "num_ref_entries"));
  for (uint32_t i = 0; i < r.num_ref_entries; ++i) {
    if (long_term) {
      TRY(v.u(1, Name("st_ref_displ_frame_flag", i), r.st_ref_displ_frame_flag[i]));
    } else {
      TRY(v.infer(Name("st_ref_displ_frame_flag", i), r.st_ref_displ_frame_flag[i], 1));
    }
    if (r.st_ref_displ_frame_flag[i]) {
      TRY(v.ue(Name("abs_delta_dfoc_st", i), r.abs_delta_dfoc_st[i]));
      if (r.abs_delta_dfoc_st[i] > 0) {
        TRY(v.u(1, Name("strdf_entry_sign_flag", i), r.strdf_entry_sign_flag[i]));
      } else {
        TRY(v.infer(Name("strdf_entry_sign_flag", i), r.strdf_entry_sign_flag[i], 1));
      }
    } else {
      TRY(v.u(dfoc_bits, Name("dfoc_lsb_lt", i), r.dfoc_lsb_lt[i]));
    }
  }
  return {};
}

template Status displ_ref_list_struct(Measurer&, const DisplRefListStruct&, uint64_t, bool,
                                      unsigned int);
template Status displ_ref_list_struct(Reader&, DisplRefListStruct&, uint64_t, bool, unsigned int);
template Status displ_ref_list_struct(Writer&, DisplRefListStruct&, uint64_t, bool, unsigned int);
template Status displ_ref_list_struct(Writer&, const DisplRefListStruct&, uint64_t, bool,
                                      unsigned int);

}  // namespace v3c
