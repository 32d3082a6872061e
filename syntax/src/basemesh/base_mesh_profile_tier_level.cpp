// The descriptors of base_mesh_profile_tier_level.hpp and their instantiations.
#include "v3c/syntax/basemesh/base_mesh_profile_tier_level.hpp"

namespace v3c {

template <class V, class P>
Status base_mesh_profile_toolset_constraints_information(V& v, P& p) {
  auto scope =
      v.scope("base_mesh_profile_toolset_constraints_information", "ISO/IEC 23090-29 H.8.1.3.1.3");
  TRY(v.u(1, "bmptc_one_mesh_frame_only_flag", p.bmptc_one_mesh_frame_only_flag));
  TRY(v.u(1, "bmptc_intra_frames_only_flag", p.bmptc_intra_frames_only_flag));
  TRY(v.u(1, "bmptc_motion_vector_derivation_disable_flag",
          p.bmptc_motion_vector_derivation_disable_flag));
  TRY(v.u(1, "bmptc_no_cra_bla_flag", p.bmptc_no_cra_bla_flag));
  TRY(v.u(1, "bmptc_no_rasl_flag", p.bmptc_no_rasl_flag));
  TRY(v.u(1, "bmptc_no_radl_flag", p.bmptc_no_radl_flag));
  TRY(v.u(1, "bmptc_one_submesh_per_frame_flag", p.bmptc_one_submesh_per_frame_flag));
  TRY(v.u(1, "bmptc_no_temporal_scalability_flag", p.bmptc_no_temporal_scalability_flag));
  TRY(v.u(8, "bmptc_num_reserved_constraint_bytes", p.bmptc_num_reserved_constraint_bytes));
  TRY(v.resize(p.bmptc_reserved_constraint_byte, p.bmptc_num_reserved_constraint_bytes, 8,
               "bmptc_num_reserved_constraint_bytes"));
  for (unsigned i = 0; i < p.bmptc_num_reserved_constraint_bytes; ++i)
    TRY(v.u(8, Name("bmptc_reserved_constraint_byte", i), p.bmptc_reserved_constraint_byte[i]));
  return {};
}

template <class V, class P>
Status base_mesh_profile_tier_level(V& v, P& p, unsigned max_sub_layers_minus1) {
  auto scope = v.scope("base_mesh_profile_tier_level", "ISO/IEC 23090-29 H.8.1.3.1.2");
  TRY(v.u(1, "bmptl_tier_flag", p.bmptl_tier_flag));
  TRY(v.u(7, "bmptl_profile_idc", p.bmptl_profile_idc));
  TRY(v.reserved(32, "bmptl_reserved_zero_32bits", p.bmptl_reserved_zero_32bits));
  TRY(v.u(8, "bmptl_level_idc", p.bmptl_level_idc));
  TRY(v.resize(p.sub_layers, max_sub_layers_minus1 + 1u, 2, "bmsps_max_sub_layers_minus1"));
  for (unsigned i = 0; i <= max_sub_layers_minus1; ++i) {
    auto& s = p.sub_layers[i];
    TRY(v.u(1, Name("bmptl_sub_layer_profile_present_flag", i),
            s.bmptl_sub_layer_profile_present_flag));
    TRY(v.u(1, Name("bmptl_sub_layer_level_present_flag", i),
            s.bmptl_sub_layer_level_present_flag));
    if (s.bmptl_sub_layer_profile_present_flag) {
      TRY(v.u(1, Name("bmptl_sub_layer_tier_flag", i), s.bmptl_sub_layer_tier_flag));
      TRY(v.u(7, Name("bmptl_sub_layer_profile_idc", i), s.bmptl_sub_layer_profile_idc));
    }
    if (s.bmptl_sub_layer_level_present_flag)
      TRY(v.u(8, Name("bmptl_sub_layer_level_idc", i), s.bmptl_sub_layer_level_idc));
  }
  TRY(v.u(6, "bmptl_num_sub_profiles", p.bmptl_num_sub_profiles));
  TRY(v.u(1, "bmptl_extended_sub_profile_flag", p.bmptl_extended_sub_profile_flag));
  const unsigned width = p.bmptl_extended_sub_profile_flag ? 64 : 32;
  TRY(v.resize(p.bmptl_sub_profile_idc, p.bmptl_num_sub_profiles, width, "bmptl_num_sub_profiles"));
  for (unsigned i = 0; i < p.bmptl_num_sub_profiles; ++i)
    TRY(v.u(width, Name("bmptl_sub_profile_idc", i), p.bmptl_sub_profile_idc[i]));
  TRY(v.u(1, "bmptl_toolset_constraints_present_flag", p.bmptl_toolset_constraints_present_flag));
  if (p.bmptl_toolset_constraints_present_flag)
    TRY(base_mesh_profile_toolset_constraints_information(v, p.bmptc));
  return {};
}

template Status base_mesh_profile_tier_level(Reader&, BaseMeshProfileTierLevel&, unsigned int);
template Status base_mesh_profile_tier_level(Writer&, BaseMeshProfileTierLevel&, unsigned int);
template Status base_mesh_profile_tier_level(Writer&, const BaseMeshProfileTierLevel&,
                                             unsigned int);

}  // namespace v3c
