// v3c parse: a V3C sample stream to JSON, NDJSON or a text trace.
#include <fmt/format.h>

#include "command_line.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "parse_output.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c::cli {
namespace {

constexpr const char* kHelp = R"(Usage: v3c parse FILE [options]

Parses a V3C sample stream (V-PCC, V-DMC) down to each syntax element.

Options:
  --format json|ndjson|text  output format (default json): one JSON document, one JSON line
                             per element, or a text trace with bit positions
  -o, --output OUT           write to OUT instead of standard output
  --depth units|nal|full     stop expanding below V3C unit headers (units), below NAL unit
                             headers (nal), or expand everything parsed (full, default)
  --strict                   exit with 3 when any diagnostic of severity error is raised
  --compact                  JSON: one line per unit instead of indented output
  -h, --help                 this help

Exit codes: 0 ok, 1 usage, 2 input/output error, 3 invalid bitstream.
)";

}  // namespace

int parse_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line = read_command_line(argv,
                                              {.name = "parse",
                                               .help = kHelp,
                                               .with_value = {"--format", "--output", "--depth"},
                                               .switches = {"--strict", "--compact"},
                                               .inputs = 1,
                                               .required = {},
                                               .usage = "one input file"},
                                              exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  const std::string format = args.value("--format").value_or("json");
  if (format != "json" && format != "ndjson" && format != "text") {
    print_error("unknown format '" + format + "': use json, ndjson or text");
    return kUsage;
  }
  ParseOptions options;
  const std::string depth = args.value("--depth").value_or("full");
  if (depth == "units") {
    options.depth = Depth::units;
  } else if (depth == "nal") {
    options.depth = Depth::nal;
  } else if (depth == "full") {
    options.depth = Depth::full;
  } else {
    print_error("unknown depth '" + depth + "': use units, nal or full");
    return kUsage;
  }

  InputFile input;
  if (!open_input(args.positional()[0], input)) return kIo;
  Output out;
  if (!out.open(args.value("--output"), false)) return kIo;

  std::unique_ptr<ParseOutput> output;
  if (format == "json") {
    output = make_json_output(out.file(), args.has("--compact"));
  } else if (format == "ndjson") {
    output = make_ndjson_output(out.file());
  } else {
    output = make_text_output(out.file());
  }
  DiagnosticCollector diags;
  MultiSink sinks({output->sink(), &diags});

  ParseSummary summary;
  summary.file_name = input.path();
  summary.file_size = input.size();
  output->begin(summary);

  StreamParser parser(input.data(), options, &sinks);
  Status fatal = parser.read_header();
  if (fatal.ok()) {
    output->header_done();
    SampleStreamV3cUnit unit;
    while (parser.next(unit, fatal)) {
      summary.units++;
      const Error* unit_error = nullptr;
      if (!fatal.ok()) {
        unit_error = &fatal.error();
      } else if (!unit.payload_status.ok()) {
        unit_error = &unit.payload_status.error();
        summary.unit_errors++;
        print_error(unit.payload_status);
      }
      output->unit_done(fatal.ok() ? unit_error : nullptr);
      if (!fatal.ok()) break;
      input.release_before(parser.position());
    }
  }
  if (!fatal.ok()) {
    summary.fatal = &fatal.error();
    print_error(fatal);
  }
  output->finish(summary, diags);
  if (!out.close()) return kIo;

  const size_t errors = diags.count(Severity::error);
  if (!fatal.ok() || summary.unit_errors > 0) return kInvalid;
  if (args.has("--strict") && errors > 0) {
    print_error(fmt::format("{} diagnostic{} of severity error (--strict)", errors,
                            errors == 1 ? "" : "s"));
    return kInvalid;
  }
  return kOk;
}

}  // namespace v3c::cli
