// v3c_stats_bench FILE parse|null|stats RUNS: reads a V3C sample stream at full depth RUNS
// times, with no sink (parse: the parser alone, which then skips making events), with a sink
// that ignores every event (null), or into the bit allocation (stats: what `v3c stats` computes,
// without writing a report), and prints the best time as key=value lines (scripts/bench-stats.sh).
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <system_error>

#include "v3c/analyzer/stats_output.hpp"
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

bool stats(v3c::InputFile& input) {
  v3c::analyzer::BitAllocation allocation;
  const auto result = v3c::analyzer::analyze_stream(input, allocation);
  return result.fatal.ok() && result.errors.empty() && allocation.total_bits() == 8 * input.size();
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
  if (runs == 0 || (mode != "parse" && mode != "null" && mode != "stats")) {
    std::fputs("Usage: v3c_stats_bench FILE parse|null|stats RUNS\n", stderr);
    return 1;
  }
  double best = 0;
  uint64_t bytes = 0;
  for (uint64_t run = 0; run < runs; ++run) {
    v3c::InputFile input;
    if (!input.open(argv[1]).ok()) {
      std::fprintf(stderr, "v3c_stats_bench: cannot open %s\n", argv[1]);
      return 2;
    }
    bytes = input.size();
    const auto t0 = std::chrono::steady_clock::now();
    NullSink null_sink;
    const bool ok = mode == "parse"  ? parse_only(input, nullptr)
                    : mode == "null" ? parse_only(input, &null_sink)
                                     : stats(input);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!ok) {
      std::fprintf(stderr, "v3c_stats_bench: %s did not parse completely\n", argv[1]);
      return 3;
    }
    if (run == 0 || s < best) best = s;
  }
  std::printf("bytes=%llu\nseconds=%.6f\nmb_per_second=%.2f\n",
              static_cast<unsigned long long>(bytes), best,
              static_cast<double>(bytes) / best / 1e6);
  return 0;
}
