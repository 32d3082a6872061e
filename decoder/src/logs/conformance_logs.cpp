#include "v3c/decoder/logs/conformance_logs.hpp"

#include "v3c/decoder/logs/atlas_logs.hpp"

namespace v3c::decoder {
namespace {

void append_lines(std::string& text, const std::vector<std::string>& lines) {
  for (const std::string& line : lines) text += line + "\n";
}

}  // namespace

void ConformanceLogCollector::add(const AssembledFrame& frame) {
  Atlas& a = atlases_[frame.atlas_id];
  if (frame.atlas) {
    const uint64_t index = frame.atlas->frame_index;
    if (frame.vps) a.atlas_lines[index] = atlas_log_lines(*frame.atlas, *frame.vps);
    a.tile_lines[index] = tile_log_lines(*frame.atlas);
  }
  if (frame.base_mesh && frame.base_mesh->decoded)
    a.base_mesh.push_back(base_mesh_log_frame(*frame.base_mesh->decoded));
}

std::vector<ConformanceLog> ConformanceLogCollector::logs() const {
  std::vector<ConformanceLog> out;
  for (const auto& [id, a] : atlases_) {
    if (!a.tile_lines.empty()) {
      ConformanceLog atlas{id, "atlas_log", "**********ATLAS**********\n"};
      ConformanceLog tile{id, "tile_log", "**********TILE**********\n"};
      for (const auto& [index, lines] : a.atlas_lines) append_lines(atlas.text, lines);
      for (const auto& [index, lines] : a.tile_lines) append_lines(tile.text, lines);
      out.push_back(std::move(atlas));
      out.push_back(std::move(tile));
    }
    if (!a.base_mesh.empty()) {
      ConformanceLog log{id, "basemesh_log", std::string(kBaseMeshLogHeader) + "\n"};
      append_lines(log.text, base_mesh_log_lines(a.base_mesh));
      out.push_back(std::move(log));
    }
  }
  return out;
}

}  // namespace v3c::decoder
