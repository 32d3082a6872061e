// profile_tier_level of HEVC (ITU-T H.265 7.3.3), the general and the sub-layer ones.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

namespace names {
// The profile a general_profile_idc or sub_layer_profile_idc value indicates (H.265 A.3), e.g.
// "Main 10", "Screen Content Coding Extensions" for 9.
const char* hevc_profile(uint64_t profile_idc);
}  // namespace names

// The profile part, the same for general_ and sub_layer_ elements.
struct HevcProfileInfo {
  uint8_t profile_space = 0;
  bool tier_flag = false;
  uint8_t profile_idc = 0;
  std::array<bool, 32> profile_compatibility_flag{};
  bool progressive_source_flag = false;
  bool interlaced_source_flag = false;
  bool non_packed_constraint_flag = false;
  bool frame_only_constraint_flag = false;
  bool max_12bit_constraint_flag = false;
  bool max_10bit_constraint_flag = false;
  bool max_8bit_constraint_flag = false;
  bool max_422chroma_constraint_flag = false;
  bool max_420chroma_constraint_flag = false;
  bool max_monochrome_constraint_flag = false;
  bool intra_constraint_flag = false;
  bool one_picture_only_constraint_flag = false;
  bool lower_bit_rate_constraint_flag = false;
  bool max_14bit_constraint_flag = false;
  uint64_t reserved_zero_bits = 0;      // the 33, 34, 35 (with 7 before it) or 43 reserved bits
  uint8_t reserved_zero_7bits = 0;      // profile 2 only
  bool inbld_or_reserved_flag = false;  // general_inbld_flag or general_reserved_zero_bit

  // Whether the profile is j or is declared compatible with it.
  bool is(unsigned j) const { return profile_idc == j || profile_compatibility_flag[j & 31]; }
};

struct HevcSubLayerPtl {
  bool sub_layer_profile_present_flag = false;
  bool sub_layer_level_present_flag = false;
  HevcProfileInfo profile;
  uint8_t sub_layer_level_idc = 0;
};

struct HevcProfileTierLevel {
  HevcProfileInfo general;
  uint8_t general_level_idc = 0;
  std::vector<HevcSubLayerPtl> sub_layers;  // [i], maxNumSubLayersMinus1 of them
  std::array<uint8_t, 8> reserved_zero_2bits{};
};

template <class V, class P>
Status hevc_profile_tier_level(V& v, P& ptl, bool profile_present_flag,
                               unsigned max_num_sub_layers_minus1);

}  // namespace v3c
