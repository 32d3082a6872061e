#include "v3c/decoder/logs/mesh_frame_log.hpp"

#include <fmt/format.h>

namespace v3c::decoder {
std::string mesh_frame_log_text(const std::vector<MeshFrameLogEntry>& frames) {
  std::string text = std::string(kMeshFrameLogHeader) + "\n";
  for (const MeshFrameLogEntry& f : frames)
    text += fmt::format(
        "AtlasFrameIndex = {}, MeshFrameOrderCntVal = {}, NumSubmeshes = {}, NumVertices = {}, "
        "MD5checksum = {}\n",
        f.frame_index, f.frame_index, f.submeshes, f.vertices, f.md5);
  return text;
}

std::string reconstructed_mesh_frame_log_text(const std::vector<MeshFrameLogEntry>& frames) {
  std::string text = std::string(kReconstructedMeshFrameLogHeader) + "\n";
  for (const MeshFrameLogEntry& f : frames)
    text += fmt::format(
        "AtlasFrameIndex = {}, MeshFrameOrderCntVal = {}, NumVertices = {}, MD5checksum = {}\n",
        f.frame_index, f.frame_index, f.reconstructed_vertices, f.reconstructed_md5);
  return text;
}

}  // namespace v3c::decoder
