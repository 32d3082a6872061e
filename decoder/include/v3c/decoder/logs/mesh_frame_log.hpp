// The reference decoder's mesh-frame logs (V-DMC test model v14): per reconstructed frame, in
// output order, its vertex count and the MD5 of its mesh (docs/hashes.md), before the
// post-reconstruction (*_conformance_dec_mframe_log.txt) and after it (*_rec_mframe_log.txt).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace v3c::decoder {

inline constexpr const char* kMeshFrameLogHeader =
    "**********MESH FRAME (before post-reconstruction)**********";
inline constexpr const char* kReconstructedMeshFrameLogHeader =
    "**********RECONSTRUCTED MESH FRAME**********";

struct MeshFrameLogEntry {
  uint64_t frame_index = 0;  // the atlas frame index, which the model also logs as the order count
  uint32_t submeshes = 0;
  size_t vertices = 0;
  std::string md5;  // of the frame before post-reconstruction
  size_t reconstructed_vertices = 0;
  std::string reconstructed_md5;  // after it
};

// The whole text of each file (header lines included), the entries in the order given.
std::string mesh_frame_log_text(const std::vector<MeshFrameLogEntry>& frames);
std::string reconstructed_mesh_frame_log_text(const std::vector<MeshFrameLogEntry>& frames);

}  // namespace v3c::decoder
