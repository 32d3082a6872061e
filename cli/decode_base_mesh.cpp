#include "decode_base_mesh.hpp"

#include <fmt/format.h>

#include <map>
#include <memory>
#include <vector>

#include "args.hpp"
#include "conformance_logs.hpp"
#include "output.hpp"
#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/decoder/logs/base_mesh_log.hpp"
#include "v3c/parser/stream.hpp"

namespace v3c::cli {

namespace fs = std::filesystem;

int write_base_mesh_log(const InputFile& input, const fs::path& dir, const std::string& stem,
                        const Limits& limits) {
  Stream stream(input.data(), ParseOptions{.depth = Depth::full, .limits = limits});
  Status fatal = stream.read_header();
  decoder::FrameAssembler::Options options;
  options.limits = limits;
  options.decode_base_mesh = true;
  decoder::FrameAssembler assembler(options);
  std::map<uint32_t, std::vector<std::shared_ptr<const decoder::DecodedBaseMeshFrame>>> atlases;
  auto take = [&] {
    while (auto f = assembler.pop())
      if (f->base_mesh && f->base_mesh->decoded)
        atlases[f->atlas_id].push_back(f->base_mesh->decoded);
  };
  int code = kOk;
  for (UnitRef unit; fatal.ok() && stream.next(unit, fatal);) {
    if (!unit->payload_status.ok()) {
      print_error(fmt::format("unit {} at byte {}: {}", stream.unit_index(), stream.unit_offset(),
                              unit->payload_status.describe()));
      code = kInvalid;
    }
    assembler.add(unit, stream.vps_of(unit->unit.header));
    take();
  }
  assembler.finish();
  take();
  if (!fatal.ok()) {
    print_error(fatal.describe());
    code = kInvalid;
  }
  // Only the decoder's failures: a missing video is no business of the base mesh.
  for (const std::string& d : assembler.diagnostics())
    if (d.find("base-mesh frame") != std::string::npos) {
      print_error(d);
      code = kInvalid;
    }
  if (atlases.empty()) {
    print_error("the stream has no base-mesh sub-bitstream");
    return kInvalid;
  }
  if (!make_log_directory(dir)) return kIo;
  for (const auto& [id, frames] : atlases)
    if (!write_log(conformance_log_path(dir, stem, id, "basemesh_log"), decoder::kBaseMeshLogHeader,
                   decoder::base_mesh_log_lines(frames), input))
      return kIo;
  return code;
}

}  // namespace v3c::cli
