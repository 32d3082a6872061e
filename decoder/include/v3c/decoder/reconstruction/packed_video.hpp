// Packed video (V3C_PVD, ISO/IEC 23090-5 packing information) as the V-DMC test model v14
// separates it: the displacements and the texture of each packed picture. The model takes them
// by size, not by the regions' positions and types (docs/deviations.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "v3c/decoder/video/picture.hpp"
#include "v3c/syntax/status.hpp"
#include "v3c/syntax/v3c/v3c_parameter_set.hpp"
#include "v3c/syntax/v3c/v3c_unit_header.hpp"

namespace v3c::decoder {

// The packing information of the atlas's packed video, where it has one. As the model, that of
// the VPS's first atlas.
const PackingInformation* packed_video(const V3cParameterSet& vps, uint32_t atlas_id);

// The displacements of a packed picture: the size of the packing's region 1, taken from the
// bottom left of the luma plane, luma only.
[[nodiscard]] Status packed_displacements(const video::Picture& packed,
                                          const PackingInformation& info, video::Picture& out);

// The texture (attribute 0) of a packed picture: the top left of every plane, of the VPS's
// attribute frame size (vps_ext_attribute_frame_width and height), at the packed video's bit
// depth.
[[nodiscard]] Status packed_texture(const video::Picture& packed, const V3cParameterSet& vps,
                                    uint32_t atlas_id, video::Picture& out);

// A component of a packed picture, unpacked as its packing information says.
struct UnpackedComponent {
  uint8_t unit_type = 0;  // pin_region_type_id_minus2 + 2: V3C_OVD, V3C_GVD or V3C_AVD
  uint8_t map_index = 0;
  uint8_t attribute_index = 0, partition_index = 0;  // of an attribute
  bool auxiliary = false;
  video::Picture picture;
  // "ovd_map0", "gvd_map1", "avd_attr0_map0" ("_part<p>" for partition p > 0, "_aux").
  std::string name() const;
};

// Unpacks a packed picture: each region is copied from its place in the packed picture to its
// unpack position in the frame of its component (its type, map, attribute and partition), the
// chroma planes at their subsampling; a component's frame spans its regions, at the packed
// video's bit depth. Fails on a region outside the packed picture, a rotated region (not
// unpacked), or a type that is not a video unit's.
[[nodiscard]] Status unpack_regions(const video::Picture& packed, const PackingInformation& info,
                                    std::vector<UnpackedComponent>& out);

}  // namespace v3c::decoder
