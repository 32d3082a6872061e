// v3c diff: two V3C sample streams compared unit by unit and element by element, with the bit
// cost delta of each unit type and syntax structure.
#include <fmt/format.h>

#include "command_line.hpp"
#include "commands.hpp"
#include "limit_options.hpp"
#include "output.hpp"
#include "v3c/analyzer/stream_diff.hpp"

namespace v3c::cli {
namespace {

constexpr int kDiffer = 4;

constexpr const char* kDiffHelp = R"(Usage: v3c diff A B [options]

Compares two V3C sample streams (V-PCC, V-DMC) unit by unit (unit i of A with unit i of B)
and, inside each unit, element by element in stream order. An element is equal when its path,
descriptor, length and value are equal, and for opaque payloads (video NAL units, mesh-codec
data) when the bytes are equal. Where the paths part inside a unit (an element or structure in
one stream only), the difference is reported and the comparison goes on with the next unit.

Reports the first differing element (path, values in A and B, byte.bit position and length in
each file), the number of differing elements and units, the differing units, and the bits of
each V3C unit type and syntax structure in A and B (rows that differ, largest |delta| first).

Options:
  --format text|json         output format (default text)
  -o, --output OUT           write to OUT instead of standard output
  --max-differences N        list at most N differing units (default 20; 0 lists all)
)" V3C_LIMIT_OPTIONS_HELP R"(  -h, --help                 this help

Exit codes: 0 the syntax is identical, 1 usage, 2 input/output error, 3 a stream cannot be
parsed (the comparison up to there is still printed), 4 the streams differ.
)";

void print_failures(const analyzer::DiffResult& result, const analyzer::DiffInputs& inputs) {
  for (const analyzer::ParseFailure& f : result.failures)
    print_error(fmt::format(
        "stream {} ({}) cannot be parsed: {}", f.side == analyzer::Side::a ? 'A' : 'B',
        f.side == analyzer::Side::a ? inputs.a_name : inputs.b_name, Status(f.error).describe()));
}

}  // namespace

int diff_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line = read_command_line(
      argv,
      {.name = "diff",
       .help = kDiffHelp,
       .with_value = with_limit_options({"--format", "--output", "--max-differences"}),
       .switches = {},
       .inputs = 2,
       .required = {},
       .usage = "two input files"},
      exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  const auto chosen = format_option(args, {"text", "json"});
  if (!chosen) return kUsage;
  const std::string& format = *chosen;
  std::optional<uint64_t> max_differences = 20;
  if (!number_option(args, "--max-differences", 0, UINT64_MAX, max_differences)) return kUsage;

  InputFile a, b;
  if (!open_input(args.positional()[0], a) || !open_input(args.positional()[1], b)) return kIo;
  Output out;
  if (const int e = out.open(args.value("--output"), false, {&a, &b}); e != kOk) return e;

  analyzer::DiffOptions options;
  if (!read_limits(args, options.limits)) return kUsage;
  options.max_differences = *max_differences;
  options.consumed = [&](uint64_t a_byte, uint64_t b_byte) {
    a.release_before(a_byte);
    b.release_before(b_byte);
  };
  analyzer::DiffResult result;
  const Status status = analyzer::diff_streams(a.data(), b.data(), options, result);
  const analyzer::DiffInputs inputs{a.path(), b.path(), a.size(), b.size()};
  print_failures(result, inputs);

  if (format == "json") {
    fmt::print(out.file(), "{}\n", analyzer::diff_json(result, inputs, *max_differences).dump(2));
  } else {
    fmt::print(out.file(), "{}", analyzer::diff_text(result, inputs));
  }
  if (!out.commit()) return kIo;
  if (!status.ok()) return kInvalid;
  return result.identical() ? kOk : kDiffer;
}

}  // namespace v3c::cli
