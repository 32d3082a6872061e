// Names of code points (../shared/reference/V3C-TABLES.md). Each returns nullptr for a value
// without a name; the tables live in names.cpp as data.
#pragma once

#include <cstdint>

namespace v3c::names {

const char* v3c_unit_type(uint64_t v);
const char* atlas_nal_unit_type(uint64_t v);
// The atlas names but for 48..52, which the common-atlas NAL unit types of MIV (ISO/IEC 23090-12)
// use and the public tables do not name.
const char* common_atlas_nal_unit_type(uint64_t v);
const char* basemesh_nal_unit_type(uint64_t v);
const char* displacement_nal_unit_type(uint64_t v);
const char* hevc_nal_unit_type(uint64_t v);
const char* avc_nal_unit_type(uint64_t v);
const char* vvc_nal_unit_type(uint64_t v);
const char* codec_group(uint64_t v);
const char* toolset(uint64_t v);
const char* reconstruction(uint64_t v);
const char* vps_extension_type(uint64_t v);
const char* attribute_type(uint64_t v);       // ai_attribute_type_id (ISO/IEC 23090-5)
const char* mesh_attribute_type(uint64_t v);  // V-DMC base-mesh attribute types
const char* pin_region_type(uint64_t v);      // pin_region_type_id_minus2 + 2: a V3C unit type

// True for the V-DMC toolsets (ptl_profile_toolset_idc 128, 129).
constexpr bool is_vdmc_toolset(uint64_t toolset_idc) {
  return toolset_idc == 128 || toolset_idc == 129;
}

// In a V-DMC stream ptl_profile_codec_group_idc holds two codes, as the test model v14.0 reads
// it (ProfileTierLevel::setPtlCodecGroupIdc): the video codec group in its low 4 bits (0..4 as
// in V-PCC, 15 MP4RA) and the non-video one in its high 3 bits (0 base mesh Main, 1 base mesh
// Main with AC displacement Main, 7 MP4RA). The test model's s2 and s5 streams signal 17.
constexpr unsigned vdmc_video_codec_group(uint64_t idc) { return idc & 15u; }
constexpr unsigned vdmc_non_video_codec_group(uint64_t idc) { return (idc >> 4) & 7u; }
// Whether a ptl_profile_codec_group_idc is specified, not reserved, in a stream of that kind.
bool is_specified_codec_group(uint64_t idc, bool vdmc);

}  // namespace v3c::names
