// frames: a whole V3C sample stream through frame assembly (the atlas decoding process, base-mesh
// frames decoded (Draco through libdraco, SKIP), displacement frames, video pictures), and for one
// input in eight the tile, atlas and base-mesh logs of its frames. Whatever the input: frames of
// an atlas leave in output order, numbered 0, 1, 2, ..., each with its atlas frame, no picture is
// given to two frames, and every submesh layer is decoded or carries its failure.
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "fuzz_main.hpp"
#include "fuzz_support.hpp"
#include "structure_mutation.hpp"
#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/decoder/logs/atlas_logs.hpp"
#include "v3c/decoder/logs/base_mesh_log.hpp"
#include "v3c/parser/stream.hpp"

namespace {

[[noreturn]] void fail(const char* what) { v3c::fuzz::invariant_broken("frame assembly", what); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  v3c::Stream stream(input, v3c::ParseOptions{v3c::Depth::full});
  if (!stream.read_header().ok()) return 0;
  v3c::decoder::FrameAssembler::Options options;
  options.decode_base_mesh = true;
  options.decode_displacements = true;
  v3c::decoder::FrameAssembler assembler(options);
  const bool logs = v3c::fuzz::one_in_eight(input);
  std::map<uint32_t, uint64_t> next;  // the next output index of each atlas
  std::set<std::pair<const v3c::SampleStreamV3cUnit*, uint64_t>> pictures;
  std::vector<std::shared_ptr<const v3c::decoder::DecodedBaseMeshFrame>> base_meshes;
  auto take = [&] {
    while (auto f = assembler.pop()) {
      if (f->output_index != next[f->atlas_id]++) fail("a frame out of output order");
      if (!f->atlas) fail("a frame without its atlas frame");
      for (const auto& p : f->pictures)
        if (!pictures.emplace(p.unit.get(), p.picture.decode_index).second)
          fail("a picture given to two frames");
      if (f->base_mesh) {
        const auto& decoded = f->base_mesh->decoded;
        if (!decoded) fail("a base-mesh frame not decoded");
        if (decoded->submeshes.size() != f->base_mesh->layers.size())
          fail("a submesh layer without its decoded submesh");
        for (const auto& s : decoded->submeshes)
          if (!s.mesh == s.status.ok()) fail("a submesh neither decoded nor failed");
        if (logs) base_meshes.push_back(decoded);
      }
      if (!logs) continue;
      (void)v3c::decoder::tile_log_lines(*f->atlas);
      if (const v3c::V3cParameterSet* vps = stream.vps_store().get(0))
        (void)v3c::decoder::atlas_log_lines(*f->atlas, *vps);
    }
  };
  v3c::Status st;
  for (v3c::UnitRef unit; stream.next(unit, st);) {
    assembler.add(unit, stream.vps_of(unit->unit.header));
    take();
  }
  assembler.finish();
  take();
  if (logs) (void)v3c::decoder::base_mesh_log_lines(base_meshes);
  return 0;
}

V3C_FUZZ_STRUCTURE_MUTATOR(v3c::fuzz::mutate_v3c_stream)
