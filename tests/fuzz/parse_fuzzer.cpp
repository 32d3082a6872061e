// libFuzzer target for the parse entry point: a V3C sample stream through the Reader (every
// sink attached), and for streams that parse with no error diagnostic, back through the Writer:
// it must give the input back, bit for bit.
//
// Built with -DV3C_FUZZ=ON (clang) it is a libFuzzer binary. Without it, the same code with the
// main() below replays files and folders: parse_fuzz_replay CORPUS_DIR_OR_FILE...
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/sinks/json_sink.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"

namespace {

void fuzz_one(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  v3c::JsonSink json(true);
  v3c::StatsSink stats;
  v3c::DiagnosticCollector diags;
  v3c::MultiSink sinks({&json, &stats, &diags});
  v3c::StreamParser parser(input, v3c::ParseOptions{v3c::Depth::full}, &sinks);
  if (!parser.read_header().ok()) return;
  const uint64_t first = parser.position();
  v3c::SampleStreamV3cUnit unit;
  v3c::Status st;
  uint64_t start = first;
  v3c::ParameterSetStore written_sets;  // the writer's parameter sets, carried from unit to unit
  v3c::UnitContext write_context;
  write_context.parameter_sets = &written_sets;
  while (parser.next(unit, st)) {
    (void)json.take();
    if (!st.ok()) break;
    const size_t errors_before = diags.count(v3c::Severity::error);
    const uint64_t end = parser.position();
    if (unit.payload_status.ok() && errors_before == 0) {
      v3c::BitWriter bits;
      v3c::Writer w(&bits);
      const v3c::Status ws = v3c::sample_stream_v3c_unit(w, unit, parser.header(), write_context);
      if (!ws.ok() || bits.buffer().size() != end - start ||
          !std::equal(bits.buffer().begin(), bits.buffer().end(), data + start)) {
        std::fprintf(stderr, "rewrite differs for the unit at byte %llu: %s\n",
                     static_cast<unsigned long long>(start),
                     ws.ok() ? "other bytes" : ws.describe().c_str());
        std::abort();
      }
    }
    start = end;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz_one(data, size);
  return 0;
}

#ifndef V3C_LIBFUZZER
namespace {
int replay_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                   std::istreambuf_iterator<char>()};
  fuzz_one(bytes.data(), bytes.size());
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  int files = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path p(argv[i]);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) files += replay_file(e.path());
    } else {
      files += replay_file(p);
    }
  }
  std::printf("replayed %d inputs without a crash\n", files);
  return files > 0 ? 0 : 1;
}
#endif
