// v3c_stats_bench FILE parse|null|stats|frames|frames-full|pair RUNS: reads a V3C sample stream at
// full depth RUNS times, with no sink (parse: the parser alone, which then skips making events),
// with a sink that ignores every event (null), into the bit allocation (stats: what `v3c stats`
// computes, without writing a report), or with a null sink into frame assembly (frames: the atlas
// frames with their patches placed, base-mesh and displacement frames, video pictures, every frame
// taken; frames-full: with every patch's reconstruction parameters too), and prints the best time
// as key=value lines (scripts/bench-stats.sh). pair: RUNS pairs of a null run and a stats run, one
// after the other, so that both of a pair meet the same load on the machine; prints the best of
// each and the median of the pairs' ratios (stats time / null time).
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "v3c/analyzer/stats_output.hpp"
#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace {

// A sink that takes every event and keeps nothing: the parser's cost of emitting them.
class NullSink final : public v3c::Sink {};

bool parse_only(v3c::InputFile& input, v3c::Sink* sink) {
  v3c::StreamParser parser(input.data(), v3c::ParseOptions{v3c::Depth::full}, sink);
  v3c::Status st = parser.read_header();
  v3c::SampleStreamV3cUnit unit;
  while (st.ok() && parser.next(unit, st)) {
    if (!unit.payload_status.ok()) return false;
    input.release_before(parser.position());
  }
  return st.ok();
}

// The units are kept while frames refer to them: the file stays mapped.
bool frames(v3c::InputFile& input, v3c::Sink* sink, bool placement_only) {
  v3c::StreamParser parser(input.data(), v3c::ParseOptions{v3c::Depth::full}, sink);
  v3c::Status st = parser.read_header();
  v3c::decoder::FrameAssembler::Options options;
  options.atlas.placement_only = placement_only;
  v3c::decoder::FrameAssembler assembler(options);
  uint64_t taken = 0;
  for (auto unit = std::make_shared<v3c::SampleStreamV3cUnit>(); st.ok() && parser.next(*unit, st);
       unit = std::make_shared<v3c::SampleStreamV3cUnit>()) {
    if (!unit->payload_status.ok()) return false;
    assembler.add(unit, parser.vps_store().get(unit->unit.header.vuh_v3c_parameter_set_id));
    while (assembler.pop()) ++taken;
  }
  assembler.finish();
  while (assembler.pop()) ++taken;
  return st.ok() && taken > 0 && assembler.diagnostics().empty();
}

bool stats(v3c::InputFile& input) {
  v3c::analyzer::BitAllocation allocation;
  const auto result = v3c::analyzer::analyze_stream(input, allocation);
  return result.fatal.ok() && result.errors.empty() && allocation.total_bits() == 8 * input.size();
}

// One run of `mode` over the file: seconds, or a negative number when it failed (message given).
double run_once(const char* path, std::string_view mode, uint64_t& bytes) {
  v3c::InputFile input;
  if (!input.open(path).ok()) {
    std::fprintf(stderr, "v3c_stats_bench: cannot open %s\n", path);
    return -1;
  }
  bytes = input.size();
  const auto t0 = std::chrono::steady_clock::now();
  NullSink null_sink;
  const bool ok = mode == "parse"         ? parse_only(input, nullptr)
                  : mode == "null"        ? parse_only(input, &null_sink)
                  : mode == "frames"      ? frames(input, &null_sink, true)
                  : mode == "frames-full" ? frames(input, &null_sink, false)
                                          : stats(input);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!ok) {
    std::fprintf(stderr, "v3c_stats_bench: %s did not parse completely\n", path);
    return -1;
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  uint64_t runs = 0;
  const std::string_view mode = argc == 4 ? argv[2] : "";
  if (argc == 4) {
    const std::string_view text = argv[3];
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), runs);
    if (ec != std::errc{} || ptr != text.data() + text.size()) runs = 0;
  }
  if (runs == 0 || (mode != "parse" && mode != "null" && mode != "stats" && mode != "frames" &&
                    mode != "frames-full" && mode != "pair")) {
    std::fputs("Usage: v3c_stats_bench FILE parse|null|stats|frames|frames-full|pair RUNS\n",
               stderr);
    return 1;
  }
  uint64_t bytes = 0;
  if (mode == "pair") {
    double best_null = 0, best_stats = 0;
    std::vector<double> ratios;
    for (uint64_t run = 0; run < runs; ++run) {
      const double n = run_once(argv[1], "null", bytes);
      const double s = n < 0 ? n : run_once(argv[1], "stats", bytes);
      if (s < 0) return 3;
      if (run == 0 || n < best_null) best_null = n;
      if (run == 0 || s < best_stats) best_stats = s;
      ratios.push_back(s / n);
    }
    std::sort(ratios.begin(), ratios.end());
    const size_t m = ratios.size() / 2;
    const double median = ratios.size() % 2 ? ratios[m] : (ratios[m - 1] + ratios[m]) / 2;
    std::printf("bytes=%llu\nnull_seconds=%.6f\nstats_seconds=%.6f\nmedian_ratio=%.4f\n",
                static_cast<unsigned long long>(bytes), best_null, best_stats, median);
    return 0;
  }
  double best = 0;
  for (uint64_t run = 0; run < runs; ++run) {
    const double s = run_once(argv[1], mode, bytes);
    if (s < 0) return 3;
    if (run == 0 || s < best) best = s;
  }
  std::printf("bytes=%llu\nseconds=%.6f\nmb_per_second=%.2f\n",
              static_cast<unsigned long long>(bytes), best,
              static_cast<double>(bytes) / best / 1e6);
  return 0;
}
