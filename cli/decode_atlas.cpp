#include "decode_atlas.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "args.hpp"
#include "conformance_logs.hpp"
#include "output.hpp"
#include "v3c/decoder/atlas/atlas_decoder.hpp"
#include "v3c/decoder/logs/atlas_logs.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c::cli {
namespace {

namespace fs = std::filesystem;

struct AtlasLogs {
  std::unique_ptr<decoder::AtlasDecoder> decoder;
  // By frame index: the model writes its logs in that order.
  std::map<uint64_t, std::pair<std::vector<std::string>, std::vector<std::string>>> frames;
};

}  // namespace

int write_atlas_logs(const InputFile& input, const fs::path& dir, const std::string& stem,
                     const Limits& limits) {
  StreamParser parser(input.data(), ParseOptions{.depth = Depth::full, .limits = limits});
  Status fatal = parser.read_header();
  std::map<uint32_t, AtlasLogs> atlases;
  SampleStreamV3cUnit unit;
  int code = kOk;
  auto take = [&](AtlasLogs& a, uint32_t vps_id) {
    while (auto f = a.decoder->pop_frame()) {
      const V3cParameterSet* vps = parser.vps_store().get(vps_id);
      auto& [atlas_lines, tile_lines] = a.frames[f->frame_index];
      if (vps) atlas_lines = decoder::atlas_log_lines(*f, *vps);
      tile_lines = decoder::tile_log_lines(*f);
    }
  };
  std::map<uint32_t, uint32_t> vps_of;  // atlas -> the VPS of its atlas units
  while (fatal.ok() && parser.next(unit, fatal)) {
    const V3cUnitHeader& h = unit.unit.header;
    if (h.vuh_unit_type != V3C_AD) continue;
    if (!unit.payload_status.ok()) {
      print_error(fmt::format("unit {}: {}", parser.unit_index(), unit.payload_status.describe()));
      code = kInvalid;
    }
    AtlasLogs& a = atlases[h.vuh_atlas_id];
    if (!a.decoder) a.decoder = std::make_unique<decoder::AtlasDecoder>(h.vuh_atlas_id);
    vps_of[h.vuh_atlas_id] = h.vuh_v3c_parameter_set_id;
    for (const NalUnit& n : unit.unit.nal_stream.nal_units) {
      const Status s = a.decoder->decode(n);
      if (!s.ok()) {
        print_error(fmt::format("unit {} at byte {}, atlas {}, NAL unit {}: {}",
                                parser.unit_index(), parser.unit_offset(), h.vuh_atlas_id,
                                &n - unit.unit.nal_stream.nal_units.data(), s.error().message));
        code = kInvalid;
      }
      take(a, h.vuh_v3c_parameter_set_id);
    }
  }
  if (!fatal.ok()) {
    print_error(fatal.describe());
    code = kInvalid;
  }
  if (atlases.empty()) {
    print_error("the stream has no atlas sub-bitstream");
    return kInvalid;
  }
  if (!make_log_directory(dir)) return kIo;
  for (auto& [id, a] : atlases) {
    a.decoder->flush();
    take(a, vps_of[id]);
    std::vector<std::string> atlas_lines, tile_lines;
    for (const auto& [index, lines] : a.frames) {
      atlas_lines.insert(atlas_lines.end(), lines.first.begin(), lines.first.end());
      tile_lines.insert(tile_lines.end(), lines.second.begin(), lines.second.end());
    }
    if (!write_log(conformance_log_path(dir, stem, id, "atlas_log"), "**********ATLAS**********",
                   atlas_lines, input) ||
        !write_log(conformance_log_path(dir, stem, id, "tile_log"), "**********TILE**********",
                   tile_lines, input))
      return kIo;
  }
  return code;
}

}  // namespace v3c::cli
