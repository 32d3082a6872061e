#include "fuzz_support.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"
#include "v3c/syntax/sinks/json_sink.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c::fuzz {
namespace {

constexpr uint8_t kExampleStream[] = {
#include "example_stream.inc"
};

// Every sink the parse command can attach, with the diagnostics counted. Making and freeing the
// JSON tree takes three quarters of an execution, for code that does the same whatever the
// input (names from the descriptors, numbers): the JSON sink is attached for one input in
// eight, chosen by a hash of the input, so the other seven run some four times faster.
struct AllSinks {
  explicit AllSinks(std::span<const uint8_t> input) {
    if (one_in_eight(input)) sinks.add(&json);
  }
  JsonSink json{true};
  StatsSink stats;
  DiagnosticCollector diags{16};
  MultiSink sinks{{&stats, &diags}};
  // Whether what was read shall be written back exactly.
  bool exact() const { return diags.count(Severity::error) == 0; }
};

// The diagnostics only: the sub-bitstream targets. The JSON and statistics sinks see the same
// events through v3c_stream, and took half of these targets' time.
struct Diagnostics {
  DiagnosticCollector diags{16};
  Sink* sink() { return &diags; }
  bool exact() const { return diags.count(Severity::error) == 0; }
};

void check_rewrite(const char* what, const BitWriter& bits, std::span<const uint8_t> input,
                   uint64_t start, const Status& ws) {
  const bool same =
      ws.ok() && std::equal(bits.buffer().begin(), bits.buffer().end(), input.begin(), input.end());
  if (same) return;
  rewrite_differs(what, start, ws.ok() ? "other bytes" : ws.describe().c_str());
}

}  // namespace

std::span<const uint8_t> example_stream() { return kExampleStream; }

bool one_in_eight(std::span<const uint8_t> input) {
  uint64_t h = 0xcbf29ce484222325u ^ input.size();  // FNV-1a over the first 64 bytes
  for (const uint8_t b : input.first(std::min<size_t>(input.size(), 64)))
    h = (h ^ b) * 0x100000001b3u;
  return (h >> 61) == 0;
}

const V3cParameterSet& example_vps() {
  static const V3cParameterSet vps = [] {
    StreamParser parser(example_stream(), ParseOptions{Depth::full});
    SampleStreamV3cUnit unit;
    Status st = parser.read_header();
    while (st.ok() && parser.next(unit, st)) {
      if (st.ok() && unit.payload_status.ok() && unit.unit.header.vuh_unit_type == V3C_VPS)
        return unit.unit.vps;
    }
    std::fprintf(stderr, "the embedded example stream has no VPS\n");
    std::abort();
  }();
  return vps;
}

void invariant_broken(const char* target, const char* what) {
  std::fprintf(stderr, "%s: %s\n", target, what);
  std::abort();
}

void rewrite_differs(const char* what, uint64_t byte, const char* why) {
  std::fprintf(stderr, "rewrite differs for %s at byte %llu: %s\n", what,
               static_cast<unsigned long long>(byte), why);
  std::abort();
}

void v3c_stream(std::span<const uint8_t> input) {
  AllSinks s(input);
  StreamParser parser(input, ParseOptions{.depth = Depth::full, .video_headers = true}, &s.sinks);
  if (!parser.read_header().ok()) return;
  SampleStreamV3cUnit unit;
  Status st;
  uint64_t start = parser.position();
  ParameterSetStore written_sets;  // the writer's parameter sets, carried from unit to unit
  UnitContext write_context;
  write_context.parameter_sets = &written_sets;
  while (parser.next(unit, st)) {
    (void)s.json.take();
    if (!st.ok()) break;
    const uint64_t end = parser.position();
    if (unit.payload_status.ok() && s.exact()) {
      BitWriter bits;
      Writer w(&bits);
      const Status ws =
          sample_stream_v3c_unit(w, std::as_const(unit), parser.header(), write_context);
      check_rewrite("the V3C unit", bits, input.subspan(start, end - start), start, ws);
    }
    start = end;
  }
}

void nal_sample_stream(std::span<const uint8_t> input, uint8_t unit_type) {
  Diagnostics s;
  BitReader bits(input);
  PositionMap map;
  Reader r(bits, map, s.sink());
  NalSampleStream stream;
  ParameterSetStore sets;
  if (!nal_sub_bitstream(r, stream, unit_type, Depth::full, &sets[0]).ok() || !s.exact()) return;
  BitWriter out;
  Writer w(&out);
  ParameterSetStore written_sets;
  const Status ws =
      nal_sub_bitstream(w, std::as_const(stream), unit_type, Depth::full, &written_sets[0]);
  check_rewrite("the NAL sample stream", out, input, 0, ws);
}

void mesh_codec(std::span<const uint8_t> input, uint64_t codec_id) {
  Diagnostics s;
  BitReader bits(input);
  PositionMap map;
  Reader r(bits, map, s.sink());
  MeshCodecPayload payload;
  if (!mesh_codec_payload(r, payload, codec_id, input.size()).ok() || !s.exact()) return;
  BitWriter out;
  Writer w(&out);
  const Status ws = mesh_codec_payload(w, std::as_const(payload), codec_id, input.size());
  check_rewrite("the mesh codec payload", out, input, 0, ws);
}

}  // namespace v3c::fuzz
