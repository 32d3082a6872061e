// V-DMC reconstruction of a frame (ISO/IEC 23090-29, 11.2 and 11.3), as the V-DMC test model v14
// computes it: each base-mesh submesh, with the parameters of its first LoD-0 patch in the
// frame's geometry tiles, subdivided, its displacements unpacked from the frame's geometry
// picture, inverse quantised, inverse lifted and applied, its texture coordinates adapted to
// its attribute patch and scaled to the texture-coordinate bit depth (the model's dequantizeUV
// 0); then the submeshes appended in base-mesh submesh order; then the frame's zippering SEI
// message (post-reconstruction) applied to the submeshes, appended again. Texture coordinates
// by projection are derived on the base mesh first. Not yet (an error naming it): zippering by
// cracks and of unmatched levels of detail, projection by connected components.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/decoder/mesh/mesh.hpp"
#include "v3c/decoder/reconstruction/displacements.hpp"
#include "v3c/decoder/reconstruction/subdivision.hpp"
#include "v3c/decoder/video/picture.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

struct ReconstructionOptions {
  // Texture coordinates left in [0, 1] (the model's dequantizeUV 1); by default they are scaled
  // to the texture-coordinate bit depth, as in the conformance configurations.
  bool normalized_texcoords = false;
  uint64_t max_bytes = uint64_t{2} << 30;  // one submesh's subdivision
  // Scalable decoding at a level of detail (the model's decTargetLoD): each subdivided submesh
  // subdivided this many times (at most its signalled count), its displacements those of the
  // levels kept, inverse lifting over those levels only.
  std::optional<uint32_t> lod;
};

struct ReconstructedFrame {
  uint32_t atlas_id = 0;
  uint64_t frame_index = 0;            // in output order
  std::vector<Mesh> submeshes;         // by base-mesh submesh index; empty where not decoded
  std::vector<Status> submesh_status;  // why not
  Mesh mesh;                           // the submeshes appended
  // After post-reconstruction (zippering), where it changed the frame: the submeshes zippered
  // and appended. output() is the frame's final mesh.
  std::optional<Mesh> post_reconstructed;
  const Mesh& output() const { return post_reconstructed ? *post_reconstructed : mesh; }
  bool unsupported = false;  // a submesh needs a tool not reconstructed yet (not a stream error)
};

// The first LoD-0 patch of a submesh in the frame's geometry tiles, and its tile: where the
// model takes a submesh's reconstruction parameters from (both null where there is none).
struct BasePatch {
  const DecodedTile* tile = nullptr;
  const MeshPatch* patch = nullptr;
};
BasePatch base_patch(const DecodedAtlasFrame& atlas, uint32_t submesh_id);
// The patch's subdivision method of each iteration, and its edge-length limit.
std::vector<uint32_t> subdivision_methods(const MeshPatch& patch);
EdgeLengthLimit edge_length_limit(const AtlasSequenceParameterSet& asps, const MeshPatch& patch);
// How the patch's displacements are packed in the frame's geometry picture (or in the
// displacement region of its packed picture): block size, reverse packing, components, the bit
// depth they are centred on, the patch's position (its tile's offset added) and width.
DisplacementPacking displacement_packing(const AssembledFrame& frame, const BasePatch& base);

// `geometry`: the frame's picture of the geometry video (map 0), or of the packed video where the
// displacements are packed; nullptr where there is none.
// A submesh that fails leaves its slot empty and its failure in submesh_status; the first
// failure is returned.
[[nodiscard]] Status reconstruct_frame(const AssembledFrame& frame, const video::Picture* geometry,
                                       const ReconstructionOptions& options,
                                       ReconstructedFrame& out);

}  // namespace v3c::decoder
