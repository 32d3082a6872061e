// Names of code points (../shared/reference/V3C-TABLES.md). Each returns nullptr for a value
// without a name; the tables live in names.cpp as data.
#pragma once

#include <cstdint>

namespace v3c::names {

const char* v3c_unit_type(uint64_t v);
const char* atlas_nal_unit_type(uint64_t v);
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

}  // namespace v3c::names
