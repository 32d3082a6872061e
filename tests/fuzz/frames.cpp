// frames: a whole V3C sample stream through frame assembly (the atlas decoding process, base-mesh
// and displacement frames, video pictures), and for one input in eight the tile and atlas logs
// of its frames. Whatever the input: frames of an atlas leave in output order, numbered 0, 1, 2,
// ..., each with its atlas frame, and no picture is given to two frames.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <utility>

#include "fuzz_main.hpp"
#include "fuzz_support.hpp"
#include "structure_mutation.hpp"
#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/decoder/logs/atlas_logs.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "frame assembly: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  v3c::StreamParser parser(input, v3c::ParseOptions{v3c::Depth::full});
  if (!parser.read_header().ok()) return 0;
  v3c::decoder::FrameAssembler assembler;
  const bool logs = v3c::fuzz::one_in_eight(input);
  std::map<uint32_t, uint64_t> next;  // the next output index of each atlas
  std::set<std::pair<const v3c::SampleStreamV3cUnit*, uint64_t>> pictures;
  auto take = [&] {
    while (auto f = assembler.pop()) {
      if (f->output_index != next[f->atlas_id]++) fail("a frame out of output order");
      if (!f->atlas) fail("a frame without its atlas frame");
      for (const auto& p : f->pictures)
        if (!pictures.emplace(p.unit.get(), p.picture.decode_index).second)
          fail("a picture given to two frames");
      if (!logs) continue;
      (void)v3c::decoder::tile_log_lines(*f->atlas);
      if (const v3c::V3cParameterSet* vps = parser.vps_store().get(0))
        (void)v3c::decoder::atlas_log_lines(*f->atlas, *vps);
    }
  };
  v3c::Status st;
  for (auto unit = std::make_shared<v3c::SampleStreamV3cUnit>(); parser.next(*unit, st);
       unit = std::make_shared<v3c::SampleStreamV3cUnit>()) {
    assembler.add(unit, parser.vps_store().get(unit->unit.header.vuh_v3c_parameter_set_id));
    take();
  }
  assembler.finish();
  take();
  return 0;
}

V3C_FUZZ_STRUCTURE_MUTATOR(v3c::fuzz::mutate_v3c_stream)
