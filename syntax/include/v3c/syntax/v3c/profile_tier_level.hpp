// profile_tier_level (ISO/IEC 23090-5 8.3.4.2) and profile_toolset_constraints_information
// (8.3.4.6), with the V-DMC uses of their reserved bits (ISO/IEC 23090-29, test model v14).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "v3c/syntax/v3c/names.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct ProfileToolsetConstraintsInformation {
  bool ptc_one_v3c_frame_only_flag = false;
  bool ptc_eom_constraint_flag = false;
  uint8_t ptc_max_map_count_minus1 = 0;
  uint8_t ptc_max_atlas_count_minus1 = 0;
  bool ptc_multiple_map_streams_constraint_flag = false;
  bool ptc_plr_constraint_flag = false;
  uint8_t ptc_attribute_max_dimension_minus1 = 0;
  uint8_t ptc_attribute_max_dimension_partitions_minus1 = 0;
  bool ptc_no_eight_orientations_constraint_flag = false;
  bool ptc_no_45degree_projection_patch_constraint_flag = false;
  bool ptc_restricted_geometry_flag = false;
  uint8_t ptc_reserved_zero_5bits = 0;
  uint8_t ptc_num_reserved_constraint_bytes = 0;
  // V-DMC: the first constraint byte carries these flags.
  bool ptc_no_subdivision_flag = false;
  bool ptc_no_displacement_flag = false;
  bool ptc_displacement_ascending_flag = false;
  bool ptc_displacement_dimension_constraint_flag = false;
  bool ptc_displacement_video_flag = false;
  bool ptc_no_packed_video_flag = false;
  uint8_t ptc_reserved_zero_2bits = 0;
  std::vector<uint8_t> ptc_reserved_constraint_byte;  // the bytes not given a meaning above
};

struct ProfileTierLevel {
  bool ptl_tier_flag = false;
  uint8_t ptl_profile_codec_group_idc = 0;
  uint8_t ptl_profile_toolset_idc = 0;
  uint8_t ptl_profile_reconstruction_idc = 0;
  uint16_t ptl_reserved_zero_16bits = 0;  // V-PCC and MIV toolsets
  bool ptl_attribute_tier_flag = false;   // V-DMC toolsets, in place of the 16 reserved bits
  uint8_t ptl_attribute_level_idc = 0;
  uint8_t ptl_reserved_zero_7bits = 0;
  uint8_t ptl_max_decodes_idc = 0;
  uint16_t ptl_reserved_0xfff_12bits = 0xfff;
  uint8_t ptl_level_idc = 0;
  uint8_t ptl_num_sub_profiles = 0;
  bool ptl_extended_sub_profile_flag = false;
  std::vector<uint64_t> ptl_sub_profile_idc;
  bool ptl_toolset_constraints_present_flag = false;
  ProfileToolsetConstraintsInformation ptci;
};

template <class V, class P>
Status profile_tier_level(V& v, P& p);

}  // namespace v3c
