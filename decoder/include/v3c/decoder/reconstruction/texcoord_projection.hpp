// Texture coordinates by projection (ISO/IEC 23090-29 11.2.2,
// asve_projection_texcoord_enable_flag), as the V-DMC test model v14 derives them on the decoded
// base mesh, before subdivision: each triangle's sub-patch (by its face group id, or by its first
// texture coordinate's integer part), each corner's position projected on the sub-patch's axis
// pair, shifted to the sub-patch's corner (signalled, or its projected bounding box), scaled, moved
// by the gutter, rotated by the orientation, placed at the sub-patch's position in the frame and
// normalised to the frame size; raw sub-patches take their signalled coordinates. A corner's
// coordinate is the first equal one already made, else a new one.
#pragma once

#include <cstdint>

#include "v3c/decoder/atlas/mesh_patch.hpp"
#include "v3c/decoder/mesh/mesh.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

struct TexcoordProjectionFrame {
  // How a triangle finds its sub-patch: the VPS mesh attribute asve_projection_texcoord_mapping_
  // attribute_index names (face group ids or texture coordinates), or connected components
  // without one (not derived yet).
  enum class Mapping { texcoord, face_group, components };
  Mapping mapping = Mapping::face_group;
  // asve_projection_texcoord_upscale_factor_minus1 + 1 (as the model reads the u(40)) over
  // 2^asve_projection_texcoord_log2_downscale_factor.
  double pack_scale = 1;
  bool bbox_bias = false;
  uint32_t block_size = 1;  // 2^asps_log2_patch_packing_block_size
  uint32_t raw_projection_id = 6;
  // Of the submesh, from the AFPS: the projected frame's width, height and gutter.
  uint32_t width = 0, height = 0, gutter = 0;
};

// Replaces the mesh's texture coordinates (and their triangles) with the projected ones.
[[nodiscard]] Status project_texcoords(const TextureProjection& projection,
                                       const TexcoordProjectionFrame& frame, Mesh& mesh);

}  // namespace v3c::decoder
