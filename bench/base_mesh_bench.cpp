// v3c_base_mesh_bench STREAM SECONDS: the base-mesh frames of a V-DMC stream (read and assembled
// once) decoded by BaseMeshDecoder again and again for at least SECONDS, single-threaded, in
// process; prints the triangles decoded a second, intra and inter (P and SKIP) frames apart, as
// `key=value` lines.
// v3c_base_mesh_bench --draco FILE.drc SECONDS: the same for libdraco decoding a Draco file.
// Run by scripts/bench-decode.sh.
#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "v3c/decoder/basemesh/base_mesh_decoder.hpp"
#include "v3c/decoder/basemesh/edgebreaker/symbols.hpp"
#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/parser/stream.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int fail(const std::string& message) {
  std::fprintf(stderr, "v3c_base_mesh_bench: %s\n", message.c_str());
  return 3;
}

int bench_stream(const char* path, double min_seconds) {
  std::unique_ptr<v3c::Stream> stream;
  if (v3c::Status st = v3c::Stream::open(path, v3c::ParseOptions{v3c::Depth::full}, stream);
      !st.ok())
    return fail(st.describe());
  v3c::decoder::FrameAssembler assembler;
  std::vector<v3c::decoder::MeshFrame> frames;  // in output order
  v3c::Status st;
  auto take = [&] {
    while (auto f = assembler.pop())
      if (f->base_mesh) frames.push_back(std::move(*f->base_mesh));
  };
  for (v3c::UnitRef unit; stream->next(unit, st);) {
    assembler.add(unit, stream->vps_of(unit->unit.header));
    take();
  }
  assembler.finish();
  take();
  if (!st.ok()) return fail(st.describe());
  // The decoder takes frames in decoding order: their order in the file.
  std::erase_if(frames, [](const auto& f) { return f.layers.empty(); });
  std::sort(frames.begin(), frames.end(), [](const auto& a, const auto& b) {
    return a.layers.front().nal().file_offset < b.layers.front().nal().file_offset;
  });
  double intra_s = 0, inter_s = 0;
  uint64_t intra_triangles = 0, inter_triangles = 0, passes = 0;
  const auto start = Clock::now();
  // One decoder for every pass, as one decodes a long stream: each pass starts again at the first
  // frame, an intra frame, and P frames find the reference decoded before them in the same pass.
  v3c::decoder::BaseMeshDecoder decoder;
  while (passes == 0 || seconds_since(start) < min_seconds) {
    for (const v3c::decoder::MeshFrame& f : frames) {
      std::shared_ptr<const v3c::decoder::DecodedBaseMeshFrame> out;
      const auto t0 = Clock::now();
      const v3c::Status s = decoder.decode(f, out);
      const double t = seconds_since(t0);
      if (!s.ok()) return fail(s.describe());
      bool intra = true;
      uint64_t triangles = 0;
      for (const auto& sm : out->submeshes) {
        intra = intra && sm.type == v3c::I_BASEMESH;
        triangles += sm.mesh ? sm.mesh->triangles.size() : 0;
      }
      (intra ? intra_s : inter_s) += t;
      (intra ? intra_triangles : inter_triangles) += triangles;
    }
    ++passes;
  }
  // The entropy decoding alone of the MPEG Edgebreaker intra submeshes (decode_symbols, which the
  // timings above include): a bound on the whole decoding's speed that no work on the rest can
  // pass, as its bins decode one after another.
  double entropy_s = 0;
  uint64_t entropy_triangles = 0;
  v3c::decoder::edgebreaker::Symbols symbols;  // its lists reused, as BaseMeshDecoder reuses them
  const auto entropy_start = Clock::now();
  while (entropy_triangles == 0 || seconds_since(entropy_start) < min_seconds) {
    uint64_t triangles = 0;
    for (const v3c::decoder::MeshFrame& f : frames)
      for (const v3c::decoder::FrameLayer& l : f.layers) {
        const auto* layer = std::get_if<v3c::BaseMeshSubmeshLayer>(&l.nal().structure);
        if (!layer || layer->header.smh_type != v3c::I_BASEMESH || !l.base_mesh.sps ||
            l.base_mesh.sps->bmsps_intra_mesh_codec_id != v3c::kMeshCodecMpegEdgebreaker)
          continue;
        const auto t0 = Clock::now();
        const v3c::Status s =
            v3c::decoder::edgebreaker::decode_symbols(layer->intra.payload.meb, 1u << 26, symbols);
        entropy_s += seconds_since(t0);
        if (!s.ok()) return fail(s.describe());
        triangles += layer->intra.payload.meb.position.mesh_triangle_count;
      }
    if (triangles == 0) break;
    entropy_triangles += triangles;
  }
  std::printf("frames=%zu\npasses=%llu\n", frames.size(), static_cast<unsigned long long>(passes));
  std::printf("intra_triangles=%llu\nintra_seconds=%.6f\nintra_triangles_per_second=%.0f\n",
              static_cast<unsigned long long>(intra_triangles), intra_s,
              intra_s > 0 ? static_cast<double>(intra_triangles) / intra_s : 0.0);
  std::printf("inter_triangles=%llu\ninter_seconds=%.6f\ninter_triangles_per_second=%.0f\n",
              static_cast<unsigned long long>(inter_triangles), inter_s,
              inter_s > 0 ? static_cast<double>(inter_triangles) / inter_s : 0.0);
  std::printf("entropy_triangles_per_second=%.0f\n",
              entropy_s > 0 ? static_cast<double>(entropy_triangles) / entropy_s : 0.0);
  return 0;
}

int bench_draco(const char* path, double min_seconds) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  uint64_t triangles = 0, passes = 0;
  double decoding = 0;
  const auto start = Clock::now();
  while (passes == 0 || seconds_since(start) < min_seconds) {
    draco::DecoderBuffer buffer;
    buffer.Init(bytes.data(), bytes.size());
    draco::Decoder decoder;
    const auto t0 = Clock::now();
    auto mesh = decoder.DecodeMeshFromBuffer(&buffer);
    decoding += seconds_since(t0);
    if (!mesh.ok()) return fail(mesh.status().error_msg_string());
    triangles += mesh.value()->num_faces();
    ++passes;
  }
  std::printf("passes=%llu\ntriangles=%llu\nseconds=%.6f\ntriangles_per_second=%.0f\n",
              static_cast<unsigned long long>(passes), static_cast<unsigned long long>(triangles),
              decoding, static_cast<double>(triangles) / decoding);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const bool draco = argc == 4 && std::string_view(argv[1]) == "--draco";
  if (argc != 3 && !draco) {
    std::fputs(
        "Usage: v3c_base_mesh_bench STREAM SECONDS\n       v3c_base_mesh_bench --draco FILE "
        "SECONDS\n",
        stderr);
    return 1;
  }
  const std::string_view text = argv[argc - 1];
  double seconds = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), seconds);
  if (ec != std::errc{} || seconds <= 0) {
    std::fprintf(stderr, "v3c_base_mesh_bench: bad SECONDS: %s\n", argv[argc - 1]);
    return 1;
  }
  return draco ? bench_draco(argv[2], seconds) : bench_stream(argv[1], seconds);
}
