// The reference decoder's conformance logs of a stream, collected from its assembled frames:
// what `v3c decode --conformance-log` writes and what the conformance runner compares.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/decoder/logs/base_mesh_log.hpp"

namespace v3c::decoder {

struct ConformanceLog {
  uint32_t atlas_id = 0;
  std::string kind;  // the model's name: "atlas_log", "tile_log", "basemesh_log"
  std::string text;  // the whole file: its header line, then a line each, every line ended
};

class ConformanceLogCollector {
 public:
  // Every frame the assembler gives, in the order it gives them.
  void add(const AssembledFrame& frame);
  // Per atlas, by atlas id: the atlas and tile logs of its decoded atlas frames (by frame index,
  // as the model writes them), and the base-mesh log where base meshes were decoded.
  std::vector<ConformanceLog> logs() const;

 private:
  struct Atlas {
    std::map<uint64_t, std::vector<std::string>> atlas_lines, tile_lines;  // by frame index
    std::vector<BaseMeshLogFrame> base_mesh;  // a frame's hashes, not its meshes
  };
  std::map<uint32_t, Atlas> atlases_;
};

}  // namespace v3c::decoder
