// The descriptors of profile_tier_level.hpp and their instantiations.
#include "v3c/syntax/v3c/profile_tier_level.hpp"

#include <fmt/format.h>

namespace v3c {

template <class V, class P>
Status profile_toolset_constraints_information(V& v, P& p, bool vdmc) {
  auto scope = v.scope("profile_toolset_constraints_information", "ISO/IEC 23090-5 8.3.4.6");
  TRY(v.u(1, "ptc_one_v3c_frame_only_flag", p.ptc_one_v3c_frame_only_flag));
  TRY(v.u(1, "ptc_eom_constraint_flag", p.ptc_eom_constraint_flag));
  TRY(v.u(4, "ptc_max_map_count_minus1", p.ptc_max_map_count_minus1));
  TRY(v.u(4, "ptc_max_atlas_count_minus1", p.ptc_max_atlas_count_minus1));
  TRY(v.u(1, "ptc_multiple_map_streams_constraint_flag",
          p.ptc_multiple_map_streams_constraint_flag));
  TRY(v.u(1, "ptc_plr_constraint_flag", p.ptc_plr_constraint_flag));
  TRY(v.u(6, "ptc_attribute_max_dimension_minus1", p.ptc_attribute_max_dimension_minus1));
  TRY(v.u(6, "ptc_attribute_max_dimension_partitions_minus1",
          p.ptc_attribute_max_dimension_partitions_minus1));
  TRY(v.u(1, "ptc_no_eight_orientations_constraint_flag",
          p.ptc_no_eight_orientations_constraint_flag));
  TRY(v.u(1, "ptc_no_45degree_projection_patch_constraint_flag",
          p.ptc_no_45degree_projection_patch_constraint_flag));
  TRY(v.u(1, "ptc_restricted_geometry_flag", p.ptc_restricted_geometry_flag));
  TRY(v.reserved(5, "ptc_reserved_zero_5bits", p.ptc_reserved_zero_5bits));
  TRY(v.u(8, "ptc_num_reserved_constraint_bytes", p.ptc_num_reserved_constraint_bytes));
  const unsigned n = p.ptc_num_reserved_constraint_bytes;
  const unsigned first_raw = vdmc && n > 0 ? 1 : 0;
  if (first_raw == 1) {
    TRY(v.u(1, "ptc_no_subdivision_flag", p.ptc_no_subdivision_flag));
    TRY(v.u(1, "ptc_no_displacement_flag", p.ptc_no_displacement_flag));
    TRY(v.u(1, "ptc_displacement_ascending_flag", p.ptc_displacement_ascending_flag));
    TRY(v.u(1, "ptc_displacement_dimension_constraint_flag",
            p.ptc_displacement_dimension_constraint_flag));
    TRY(v.u(1, "ptc_displacement_video_flag", p.ptc_displacement_video_flag));
    TRY(v.u(1, "ptc_no_packed_video_flag", p.ptc_no_packed_video_flag));
    TRY(v.reserved(2, "ptc_reserved_zero_2bits", p.ptc_reserved_zero_2bits));
  }
  TRY(v.resize(p.ptc_reserved_constraint_byte, n - first_raw, 8, "ptc_reserved_constraint_byte"));
  for (unsigned i = first_raw; i < n; ++i)
    TRY(v.u(8, Name("ptc_reserved_constraint_byte", i),
            p.ptc_reserved_constraint_byte[i - first_raw]));
  return {};
}

template <class V, class P>
Status profile_tier_level(V& v, P& p) {
  auto scope = v.scope("profile_tier_level", "ISO/IEC 23090-5 8.3.4.2");
  TRY(v.u(1, "ptl_tier_flag", p.ptl_tier_flag));
  TRY(v.u(7, "ptl_profile_codec_group_idc", p.ptl_profile_codec_group_idc, names::codec_group));
  const uint64_t after_codec_group = v.file_bit();
  TRY(v.u(8, "ptl_profile_toolset_idc", p.ptl_profile_toolset_idc, names::toolset));
  TRY(v.u(8, "ptl_profile_reconstruction_idc", p.ptl_profile_reconstruction_idc,
          names::reconstruction));
  const bool vdmc = names::is_vdmc_toolset(p.ptl_profile_toolset_idc);
  if (!names::is_specified_codec_group(p.ptl_profile_codec_group_idc, vdmc)) {
    const unsigned idc = p.ptl_profile_codec_group_idc;
    const std::string parts =
        vdmc ? fmt::format(" (video {}, non-video {})", names::vdmc_video_codec_group(idc),
                           names::vdmc_non_video_codec_group(idc))
             : std::string();
    v.diagnose_at_file_bit(
        after_codec_group, Severity::error, "value-range",
        fmt::format("ptl_profile_codec_group_idc {}{} is reserved: the video sub-bitstreams are "
                    "read as HEVC",
                    idc, parts));
  }
  if (vdmc) {
    TRY(v.u(1, "ptl_attribute_tier_flag", p.ptl_attribute_tier_flag));
    TRY(v.u(8, "ptl_attribute_level_idc", p.ptl_attribute_level_idc));
    TRY(v.reserved(7, "ptl_reserved_zero_7bits", p.ptl_reserved_zero_7bits));
  } else {
    TRY(v.reserved(16, "ptl_reserved_zero_16bits", p.ptl_reserved_zero_16bits));
  }
  TRY(v.u(4, "ptl_max_decodes_idc", p.ptl_max_decodes_idc));
  TRY(v.reserved(12, "ptl_reserved_0xfff_12bits", p.ptl_reserved_0xfff_12bits, 0xfff));
  TRY(v.u(8, "ptl_level_idc", p.ptl_level_idc));
  TRY(v.u(6, "ptl_num_sub_profiles", p.ptl_num_sub_profiles));
  TRY(v.u(1, "ptl_extended_sub_profile_flag", p.ptl_extended_sub_profile_flag));
  const unsigned width = p.ptl_extended_sub_profile_flag ? 64 : 32;
  TRY(v.resize(p.ptl_sub_profile_idc, p.ptl_num_sub_profiles, width, "ptl_sub_profile_idc"));
  for (unsigned i = 0; i < p.ptl_num_sub_profiles; ++i)
    TRY(v.u(width, Name("ptl_sub_profile_idc", i), p.ptl_sub_profile_idc[i]));
  TRY(v.u(1, "ptl_toolset_constraints_present_flag", p.ptl_toolset_constraints_present_flag));
  if (p.ptl_toolset_constraints_present_flag)
    TRY(profile_toolset_constraints_information(v, p.ptci, vdmc));
  return {};
}

template Status profile_tier_level(Measurer&, ProfileTierLevel&);
template Status profile_tier_level(Measurer&, const ProfileTierLevel&);
template Status profile_tier_level(Reader&, ProfileTierLevel&);
template Status profile_tier_level(Writer&, ProfileTierLevel&);
template Status profile_tier_level(Writer&, const ProfileTierLevel&);

}  // namespace v3c
