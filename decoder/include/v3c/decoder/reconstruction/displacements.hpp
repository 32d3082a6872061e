// Displacements of V-DMC reconstruction from a decoded geometry video picture (ISO/IEC 23090-29,
// 11.2.4) and their inverse quantisation (11.2.5), as the V-DMC test model v14 computes them:
// one row of up to 3 components per subdivided vertex, LoD 0's vertices first.
//
// Packing: the patch's area in the picture holds blocks of B x B samples in raster order, each
// level of detail starting on a block of its own, a block's samples in Morton order (the
// in-block index's even bits give y, its odd bits x); with reverse packing the first vertex
// takes the last sample of the last block. In 4:2:0 (and 4:2:2) pictures the components are
// stacked in luma, one area height apart; otherwise component k is plane k. A sample becomes
// sample - 2^(bit depth - 1).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "v3c/decoder/atlas/mesh_patch.hpp"
#include "v3c/decoder/video/picture.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

using Displacement = std::array<double, 3>;

struct DisplacementPacking {
  uint32_t block_size = 1;  // 2^asps_log2_patch_packing_block_size
  bool reverse = false;     // asve_packing_method
  unsigned components = 3;  // 1 with asve_1d_displacement_flag
  unsigned bit_depth = 10;  // the VPS's gi_geometry_2d_bit_depth_minus1 + 1 (not the ASPS's)
  uint32_t x = 0, y = 0;    // the patch's top left in the picture (its tile's offset added)
  uint32_t width = 0;       // the patch's width in samples
};

// The vertices of each level of detail the patch's block counts give (mdu_block_count,
// mdu_last_pos_in_block): what the model reads with reverse packing.
std::vector<size_t> packed_vertex_counts(const MeshPatch& patch, uint32_t block_size);

// The displacements of `lod_vertices[l]` vertices of each level, in order.
[[nodiscard]] Status unpack_displacements(const video::Picture& picture,
                                          const DisplacementPacking& packing,
                                          std::span<const size_t> lod_vertices,
                                          std::vector<Displacement>& out);

// The LoD-patch layout (asve_lod_patches_enable_flag): `vertices` of one level of detail in a
// patch of their own, `height` the patch's height in samples, appended to `out`: blocks in
// raster order, reverse packing over the patch's own blocks, and, as the model reads it, every
// component from luma at the same sample in 4:2:0 and 4:2:2 pictures (plane k in 4:4:4).
[[nodiscard]] Status unpack_lod_patch(const video::Picture& picture,
                                      const DisplacementPacking& packing, uint32_t height,
                                      size_t vertices, std::vector<Displacement>& out);

// Inverse quantisation by the patch's scale table: level l's vertices (from lod_end[l - 1], 0 for
// l = 0, to lod_end[l], the subdivision's cumulative vertex counts) multiplied by its inverse
// scale per component; then, where the patch has inverse-quantisation offsets and the linear
// lifting transform, each value moved by +-(2^-p1 + 2^-p2) of its level, component and zone
// (zero, positive, negative), the precisions accumulated over the levels. Nothing where the
// patch skips inverse quantisation.
[[nodiscard]] Status inverse_quantize(std::vector<Displacement>& displacements,
                                      std::span<const size_t> lod_end, const MeshPatch& patch,
                                      unsigned components);

}  // namespace v3c::decoder
