#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c {

const char* to_string(VideoCodec c) {
  switch (c) {
    case VideoCodec::avc:
      return "AVC";
    case VideoCodec::hevc:
      return "HEVC";
    case VideoCodec::vvc:
      return "VVC";
  }
  return "?";
}

NameFn nal_unit_type_names(uint64_t v3c_unit_type) {
  switch (v3c_unit_type) {
    case V3C_BMD:
      return names::basemesh_nal_unit_type;
    case V3C_ADD:
      return names::displacement_nal_unit_type;
    case V3C_CAD:
      return names::common_atlas_nal_unit_type;
    default:
      return names::atlas_nal_unit_type;
  }
}

VideoCodec video_codec_of(const V3cParameterSet* vps) {
  if (!vps) return VideoCodec::hevc;
  const uint64_t idc = vps->ptl.ptl_profile_codec_group_idc;
  switch (names::is_vdmc_toolset(vps->ptl.ptl_profile_toolset_idc)
              ? names::vdmc_video_codec_group(idc)
              : idc) {
    case 0:
      return VideoCodec::avc;
    case 3:
      return VideoCodec::vvc;
    default:
      return VideoCodec::hevc;  // 1, 2, 4: HEVC; MP4RA: the codec ids decide, HEVC here
  }
}

}  // namespace v3c
