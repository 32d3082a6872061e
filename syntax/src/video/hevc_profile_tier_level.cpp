// The descriptors of hevc_profile_tier_level.hpp and their instantiations.
#include "v3c/syntax/video/hevc_profile_tier_level.hpp"

namespace v3c {

namespace {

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
constexpr PtlNames kGeneralPtlNames{"general_profile_space",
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
constexpr PtlNames kSubLayerPtlNames{"sub_layer_profile_space",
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

}  // namespace

// The 88 bits of profile information; `i` is the sub-layer, or -1 for the general profile.
template <class V, class P>
Status hevc_profile_info(V& v, P& p, const PtlNames& n, int i) {
  const auto name = [i](const char* t) { return i < 0 ? Name(t) : Name(t, i); };
  TRY(v.u(2, name(n.profile_space), p.profile_space));
  TRY(v.u(1, name(n.tier_flag), p.tier_flag));
  TRY(v.u(5, name(n.profile_idc), p.profile_idc, names::hevc_profile));
  for (int j = 0; j < 32; ++j) {
    const Name cn =
        i < 0 ? Name(n.profile_compatibility_flag, j) : Name(n.profile_compatibility_flag, i, j);
    TRY(v.u(1, cn, p.profile_compatibility_flag[static_cast<size_t>(j)]));
  }
  TRY(v.u(1, name(n.progressive_source_flag), p.progressive_source_flag));
  TRY(v.u(1, name(n.interlaced_source_flag), p.interlaced_source_flag));
  TRY(v.u(1, name(n.non_packed_constraint_flag), p.non_packed_constraint_flag));
  TRY(v.u(1, name(n.frame_only_constraint_flag), p.frame_only_constraint_flag));
  if (p.is(4) || p.is(5) || p.is(6) || p.is(7) || p.is(8) || p.is(9) || p.is(10) || p.is(11)) {
    TRY(v.u(1, name(n.max_12bit_constraint_flag), p.max_12bit_constraint_flag));
    TRY(v.u(1, name(n.max_10bit_constraint_flag), p.max_10bit_constraint_flag));
    TRY(v.u(1, name(n.max_8bit_constraint_flag), p.max_8bit_constraint_flag));
    TRY(v.u(1, name(n.max_422chroma_constraint_flag), p.max_422chroma_constraint_flag));
    TRY(v.u(1, name(n.max_420chroma_constraint_flag), p.max_420chroma_constraint_flag));
    TRY(v.u(1, name(n.max_monochrome_constraint_flag), p.max_monochrome_constraint_flag));
    TRY(v.u(1, name(n.intra_constraint_flag), p.intra_constraint_flag));
    TRY(v.u(1, name(n.one_picture_only_constraint_flag), p.one_picture_only_constraint_flag));
    TRY(v.u(1, name(n.lower_bit_rate_constraint_flag), p.lower_bit_rate_constraint_flag));
    if (p.is(5) || p.is(9) || p.is(10) || p.is(11)) {
      TRY(v.u(1, name(n.max_14bit_constraint_flag), p.max_14bit_constraint_flag));
      TRY(v.reserved(33, name(n.reserved_zero_33bits), p.reserved_zero_bits));
    } else {
      TRY(v.reserved(34, name(n.reserved_zero_34bits), p.reserved_zero_bits));
    }
  } else if (p.is(2)) {
    TRY(v.reserved(7, name(n.reserved_zero_7bits), p.reserved_zero_7bits));
    TRY(v.u(1, name(n.one_picture_only_constraint_flag), p.one_picture_only_constraint_flag));
    TRY(v.reserved(35, name(n.reserved_zero_35bits), p.reserved_zero_bits));
  } else {
    TRY(v.reserved(43, name(n.reserved_zero_43bits), p.reserved_zero_bits));
  }
  if (p.is(1) || p.is(2) || p.is(3) || p.is(4) || p.is(5) || p.is(9) || p.is(11)) {
    TRY(v.u(1, name(n.inbld_flag), p.inbld_or_reserved_flag));
  } else {
    TRY(v.reserved(1, name(n.reserved_zero_bit), p.inbld_or_reserved_flag));
  }
  return {};
}

template <class V, class P>
Status hevc_profile_tier_level(V& v, P& ptl, bool profile_present_flag,
                               unsigned max_num_sub_layers_minus1) {
  auto scope = v.scope("profile_tier_level", "ITU-T H.265 7.3.3");
  if (profile_present_flag) TRY(hevc_profile_info(v, ptl.general, kGeneralPtlNames, -1));
  TRY(v.u(8, "general_level_idc", ptl.general_level_idc));
  TRY(v.resize(ptl.sub_layers, max_num_sub_layers_minus1, 2, "sps_max_sub_layers_minus1"));
  for (unsigned i = 0; i < max_num_sub_layers_minus1; ++i) {
    TRY(v.u(1, Name("sub_layer_profile_present_flag", i),
            ptl.sub_layers[i].sub_layer_profile_present_flag));
    TRY(v.u(1, Name("sub_layer_level_present_flag", i),
            ptl.sub_layers[i].sub_layer_level_present_flag));
  }
  if (max_num_sub_layers_minus1 > 0)
    for (unsigned i = max_num_sub_layers_minus1; i < 8; ++i)
      TRY(v.reserved(2, Name("reserved_zero_2bits", i), ptl.reserved_zero_2bits[i]));
  for (unsigned i = 0; i < max_num_sub_layers_minus1; ++i) {
    auto& s = ptl.sub_layers[i];
    if (s.sub_layer_profile_present_flag)
      TRY(hevc_profile_info(v, s.profile, kSubLayerPtlNames, static_cast<int>(i)));
    if (s.sub_layer_level_present_flag)
      TRY(v.u(8, Name("sub_layer_level_idc", i), s.sub_layer_level_idc));
  }
  return {};
}

template Status hevc_profile_tier_level(Measurer&, HevcProfileTierLevel&, bool, unsigned int);
template Status hevc_profile_tier_level(Reader&, HevcProfileTierLevel&, bool, unsigned int);
template Status hevc_profile_tier_level(Writer&, HevcProfileTierLevel&, bool, unsigned int);
template Status hevc_profile_tier_level(Writer&, const HevcProfileTierLevel&, bool, unsigned int);

}  // namespace v3c
