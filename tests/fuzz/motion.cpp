// motion: the payload of a motion-coded (P) submesh decoded against a reference mesh made to fit
// it. The first byte chooses the decoder's parameters (bits 0-2: the neighbours at most, minus
// 1; bit 3: representative vertices; bits 4-7: the bit depth minus 8, at most 16); the rest is
// the motion buffer. The reference has the vertex count the buffer's header gives (at most
// 2048, which keeps an execution short; a larger count must be refused), a grid of triangles with
// every seventh vertex at the position of the one before it. A decoded mesh must keep the
// reference's connectivity, have one position a vertex, and every coordinate within the bit depth.
#include <algorithm>
#include <span>

#include "fuzz_main.hpp"
#include "fuzz_support.hpp"
#include "v3c/decoder/basemesh/motion_decoding.hpp"

namespace {

constexpr uint64_t kMaxVertices = 2048;

// mcp_vertex_count as the header gives it (0 when it runs past the buffer).
uint64_t vertex_count(std::span<const uint8_t> payload) {
  uint64_t count = 0;
  for (size_t at = 1, shift = 0; at < payload.size() && shift <= 56; ++at, shift += 7) {
    count |= static_cast<uint64_t>(payload[at] >> 1) << shift;
    if (!(payload[at] & 1)) return count;
  }
  return 0;
}

v3c::decoder::Mesh grid(uint64_t n, unsigned bit_depth) {
  v3c::decoder::Mesh m;
  const uint64_t top = (uint64_t{1} << bit_depth) - 1;
  const uint64_t width = 16;
  for (uint64_t v = 0; v < n; ++v) {
    const uint64_t at = v % 7 == 6 ? v - 1 : v;  // a duplicate of the vertex before it
    m.positions.push_back({double((at % width) * 3 % (top + 1)),
                           double((at / width) * 5 % (top + 1)), double(at % 4)});
  }
  for (uint64_t v = 0; v + width + 1 < n; ++v) {
    if (v % width == width - 1) continue;
    const auto a = static_cast<int32_t>(v), b = static_cast<int32_t>(v + 1),
               c = static_cast<int32_t>(v + width), d = static_cast<int32_t>(v + width + 1);
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({b, d, c});
  }
  return m;
}

[[noreturn]] void fault(const char* what) { v3c::fuzz::invariant_broken("motion", what); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const unsigned max_neighbours = 1 + (data[0] & 7u);
  const bool representatives = (data[0] & 8u) != 0;
  const unsigned bit_depth = std::min(8u + (data[0] >> 4), 16u);
  const std::span<const uint8_t> payload(data + 1, size - 1);
  const uint64_t n = std::min(vertex_count(payload), kMaxVertices);
  const v3c::decoder::Mesh reference = grid(n, bit_depth);
  const v3c::decoder::MotionTables tables =
      v3c::decoder::motion_tables(reference, max_neighbours, representatives);
  v3c::decoder::Mesh out;
  if (!v3c::decoder::decode_motion(payload, reference, tables, bit_depth, out).ok()) return 0;
  if (out.positions.size() != reference.positions.size()) fault("the vertex count changed");
  if (out.triangles != reference.triangles) fault("the connectivity changed");
  const double top = double((uint64_t{1} << bit_depth) - 1);
  for (const auto& p : out.positions)
    for (double x : p)
      if (!(x >= 0 && x <= top)) fault("a coordinate beyond the bit depth");
  return 0;
}
