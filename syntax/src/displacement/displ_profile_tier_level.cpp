// The descriptors of displ_profile_tier_level.hpp and their instantiations.
#include "v3c/syntax/displacement/displ_profile_tier_level.hpp"

namespace v3c {

template <class V, class C>
Status displ_profile_toolset_constraints_information(V& v, C& c) {
  auto scope = v.scope("displ_profile_toolset_constraints_information", "ISO/IEC 23090-29 J.7.1.2");
  TRY(v.u(1, "dptc_one_displacement_frame_only_flag", c.dptc_one_displacement_frame_only_flag));
  TRY(v.u(1, "dptc_intra_frames_only_flag", c.dptc_intra_frames_only_flag));
  TRY(v.reserved(6, "dptc_reserved_zero_6bits", c.dptc_reserved_zero_6bits));
  TRY(v.u(8, "dptc_num_reserved_constraint_bytes", c.dptc_num_reserved_constraint_bytes));
  TRY(v.resize(c.dptc_reserved_constraint_byte, c.dptc_num_reserved_constraint_bytes, 8,
               "dptc_num_reserved_constraint_bytes"));
  for (size_t i = 0; i < c.dptc_reserved_constraint_byte.size(); ++i)
    TRY(v.u(8, Name("dptc_reserved_constraint_byte", i), c.dptc_reserved_constraint_byte[i]));
  return {};
}

template <class V, class P>
Status displ_profile_tier_level(V& v, P& p) {
  auto scope = v.scope("displ_profile_tier_level", "ISO/IEC 23090-29 J.7.1.2");
  TRY(v.u(1, "dptl_tier_flag", p.dptl_tier_flag));
  TRY(v.u(8, "dptl_profile_toolset_idc", p.dptl_profile_toolset_idc));
  TRY(v.reserved(32, "dptl_reserved_zero_32bits", p.dptl_reserved_zero_32bits));
  TRY(v.u(8, "dptl_level_idc", p.dptl_level_idc));
  TRY(v.u(6, "dptl_num_sub_profiles", p.dptl_num_sub_profiles));
  TRY(v.u(1, "dptl_extended_sub_profile_flag", p.dptl_extended_sub_profile_flag));
  const unsigned bits = p.dptl_extended_sub_profile_flag ? 64 : 32;
  TRY(v.resize(p.dptl_sub_profile_idc, p.dptl_num_sub_profiles, bits, "dptl_num_sub_profiles"));
  for (size_t i = 0; i < p.dptl_sub_profile_idc.size(); ++i)
    TRY(v.u(bits, Name("dptl_sub_profile_idc", i), p.dptl_sub_profile_idc[i]));
  TRY(v.u(1, "dptl_toolset_constraints_present_flag", p.dptl_toolset_constraints_present_flag));
  if (p.dptl_toolset_constraints_present_flag)
    TRY(displ_profile_toolset_constraints_information(v, p.constraints));
  return {};
}

template Status displ_profile_tier_level(Measurer&, const DisplProfileTierLevel&);
template Status displ_profile_tier_level(Reader&, DisplProfileTierLevel&);
template Status displ_profile_tier_level(Writer&, DisplProfileTierLevel&);
template Status displ_profile_tier_level(Writer&, const DisplProfileTierLevel&);

}  // namespace v3c
