// A stream parsed into its bit allocation, the work behind `v3c stats`.
#include <fmt/format.h>

#include "v3c/analyzer/stats_output.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c::analyzer {

AnalyzeResult analyze_stream(std::span<const uint8_t> data, BitAllocation& allocation,
                             const Limits& limits, const std::function<void(uint64_t)>& progress) {
  AnalyzeResult result;
  StreamParser parser(data, ParseOptions{Depth::full, limits}, &allocation);
  result.fatal = parser.read_header();
  if (result.fatal.ok()) {
    SampleStreamV3cUnit unit;
    while (parser.next(unit, result.fatal)) {
      ++result.units;
      if (!result.fatal.ok()) break;
      if (!unit.payload_status.ok()) allocation.unit_failed(false);
      if (!unit.payload_status.ok())
        result.errors.push_back(fmt::format("unit {} at byte {}: {}", parser.unit_index(),
                                            parser.unit_offset(), unit.payload_status.describe()));
      allocation.unit_done(unit, parser.vps_store().get(unit.unit.header.vuh_v3c_parameter_set_id),
                           limits);
      if (progress) progress(parser.position());
    }
  }
  if (!result.fatal.ok()) allocation.unit_failed(true);
  allocation.finish(data.size());
  return result;
}

AnalyzeResult analyze_stream(InputFile& input, BitAllocation& allocation, const Limits& limits,
                             const std::function<void(uint64_t)>& progress) {
  return analyze_stream(input.data(), allocation, limits, [&](uint64_t position) {
    input.release_before(position);
    if (progress) progress(position);
  });
}

}  // namespace v3c::analyzer
