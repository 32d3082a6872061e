// displ_profile_tier_level and displ_profile_toolset_constraints_information of the
// AC-displacement sequence parameter set (ISO/IEC 23090-29 J.7.1.2).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct DisplProfileToolsetConstraintsInformation {
  bool dptc_one_displacement_frame_only_flag = false;
  bool dptc_intra_frames_only_flag = false;
  uint8_t dptc_reserved_zero_6bits = 0;
  uint8_t dptc_num_reserved_constraint_bytes = 0;
  std::vector<uint8_t> dptc_reserved_constraint_byte;
};

struct DisplProfileTierLevel {
  bool dptl_tier_flag = false;
  uint8_t dptl_profile_toolset_idc = 0;
  uint32_t dptl_reserved_zero_32bits = 0;
  uint8_t dptl_level_idc = 0;
  uint8_t dptl_num_sub_profiles = 0;
  bool dptl_extended_sub_profile_flag = false;
  std::vector<uint64_t> dptl_sub_profile_idc;
  bool dptl_toolset_constraints_present_flag = false;
  DisplProfileToolsetConstraintsInformation constraints;
};

template <class V, class P>
Status displ_profile_tier_level(V& v, P& p);

}  // namespace v3c
