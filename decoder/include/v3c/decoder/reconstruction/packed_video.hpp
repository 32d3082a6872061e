// Packed video (V3C_PVD, ISO/IEC 23090-5 packing information) as the V-DMC test model v14
// separates it: the displacements and the texture of each packed picture. The model takes them
// by size, not by the regions' positions and types (docs/deviations.md).
#pragma once

#include <cstdint>

#include "v3c/decoder/video/picture.hpp"
#include "v3c/syntax/status.hpp"
#include "v3c/syntax/v3c/v3c_parameter_set.hpp"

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

}  // namespace v3c::decoder
