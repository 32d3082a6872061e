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

namespace detail {
// The element names of the profile part, general_ or sub_layer_.
struct PtlNames {
  const char* profile_space;
  const char* tier_flag;
  const char* profile_idc;
  const char* profile_compatibility_flag;
  const char* progressive_source_flag;
  const char* interlaced_source_flag;
  const char* non_packed_constraint_flag;
  const char* frame_only_constraint_flag;
  const char* max_12bit_constraint_flag;
  const char* max_10bit_constraint_flag;
  const char* max_8bit_constraint_flag;
  const char* max_422chroma_constraint_flag;
  const char* max_420chroma_constraint_flag;
  const char* max_monochrome_constraint_flag;
  const char* intra_constraint_flag;
  const char* one_picture_only_constraint_flag;
  const char* lower_bit_rate_constraint_flag;
  const char* max_14bit_constraint_flag;
  const char* reserved_zero_33bits;
  const char* reserved_zero_34bits;
  const char* reserved_zero_7bits;
  const char* reserved_zero_35bits;
  const char* reserved_zero_43bits;
  const char* inbld_flag;
  const char* reserved_zero_bit;
};
inline constexpr PtlNames kGeneralPtlNames{"general_profile_space",
                                           "general_tier_flag",
                                           "general_profile_idc",
                                           "general_profile_compatibility_flag",
                                           "general_progressive_source_flag",
                                           "general_interlaced_source_flag",
                                           "general_non_packed_constraint_flag",
                                           "general_frame_only_constraint_flag",
                                           "general_max_12bit_constraint_flag",
                                           "general_max_10bit_constraint_flag",
                                           "general_max_8bit_constraint_flag",
                                           "general_max_422chroma_constraint_flag",
                                           "general_max_420chroma_constraint_flag",
                                           "general_max_monochrome_constraint_flag",
                                           "general_intra_constraint_flag",
                                           "general_one_picture_only_constraint_flag",
                                           "general_lower_bit_rate_constraint_flag",
                                           "general_max_14bit_constraint_flag",
                                           "general_reserved_zero_33bits",
                                           "general_reserved_zero_34bits",
                                           "general_reserved_zero_7bits",
                                           "general_reserved_zero_35bits",
                                           "general_reserved_zero_43bits",
                                           "general_inbld_flag",
                                           "general_reserved_zero_bit"};
inline constexpr PtlNames kSubLayerPtlNames{"sub_layer_profile_space",
                                            "sub_layer_tier_flag",
                                            "sub_layer_profile_idc",
                                            "sub_layer_profile_compatibility_flag",
                                            "sub_layer_progressive_source_flag",
                                            "sub_layer_interlaced_source_flag",
                                            "sub_layer_non_packed_constraint_flag",
                                            "sub_layer_frame_only_constraint_flag",
                                            "sub_layer_max_12bit_constraint_flag",
                                            "sub_layer_max_10bit_constraint_flag",
                                            "sub_layer_max_8bit_constraint_flag",
                                            "sub_layer_max_422chroma_constraint_flag",
                                            "sub_layer_max_420chroma_constraint_flag",
                                            "sub_layer_max_monochrome_constraint_flag",
                                            "sub_layer_intra_constraint_flag",
                                            "sub_layer_one_picture_only_constraint_flag",
                                            "sub_layer_lower_bit_rate_constraint_flag",
                                            "sub_layer_max_14bit_constraint_flag",
                                            "sub_layer_reserved_zero_33bits",
                                            "sub_layer_reserved_zero_34bits",
                                            "sub_layer_reserved_zero_7bits",
                                            "sub_layer_reserved_zero_35bits",
                                            "sub_layer_reserved_zero_43bits",
                                            "sub_layer_inbld_flag",
                                            "sub_layer_reserved_zero_bit"};
}  // namespace detail

template <class V, class P>
Status hevc_profile_tier_level(V& v, P& ptl, bool profile_present_flag,
                               unsigned max_num_sub_layers_minus1);

}  // namespace v3c
