// v3c parse: a V3C sample stream to JSON, NDJSON or a text trace, or (--select) the values of
// chosen elements.
#include <fmt/format.h>

#include <memory>

#include "command_line.hpp"
#include "commands.hpp"
#include "limit_options.hpp"
#include "output.hpp"
#include "parse_output.hpp"
#include "v3c/analyzer/element_select.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c::cli {
namespace {

constexpr const char* kParseHelp = R"(Usage: v3c parse FILE [options]

Parses a V3C sample stream (V-PCC, V-DMC) down to each syntax element.

Options:
  --format json|ndjson|text  output format (default json, text with --select): one JSON
                             document, one JSON line per element, or a text trace with bit
                             positions
  --select PATH              print only the elements whose path matches PATH (repeatable: the
                             union, in stream order). PATH is segments joined by '.': a name
                             (any subscripts), a name with subscripts such as nal_units[2] or
                             vps_frame_width[*] (exactly those), '*' (any one segment) or '**'
                             (any number of segments); a name alone is that name anywhere.
                             The facts of a scope (offset, size, codec, submesh_id,
                             atlas_frame_index, ...) are selected by name too. A PATH that
                             matches nothing is named on standard error (with --strict, exit
                             3). Examples:
                               units[*].v3c_unit_header.vuh_unit_type
                               units[1].**.ath_type
                               pdu_2d_size_x_minus1
                               units[*].size
                             Output: text lines PATH = VALUE (NAME), a bytes payload as
                             N bytes; json: {"schema_version":2,"matches":[{"path",
                             "value","name" (named values only),"desc","bit","len"}]}, a
                             fact {"path","value","fact":true}; ndjson: one match object a
                             line
  --where KEY=VALUE          with --select: only the matches inside a scope whose fact KEY is
                             VALUE, the nearest scope with that fact deciding (repeatable:
                             all must hold). Examples: --where atlas_frame_index=1 (the atlas
                             tile layers of frame 1, headers included), --where submesh_id=0,
                             --where submesh_type=P
  --values-only              with --select and text: print only the value, one a line
  -o, --output OUT           write to OUT instead of standard output
  --depth units|nal|full     stop expanding below V3C unit headers (units), below NAL unit
                             headers (nal), or expand everything parsed (full, default: the
                             video NAL units' HEVC VPS, SPS, PPS and slice segment headers
                             too, their slice data as bytes)
  --strict                   exit with 3 when any diagnostic of severity error is raised (or
                             a --select PATH matches nothing, or --where keeps nothing)
  -v, --verbose              print the warnings (and infos) on standard error too, not only
                             the errors
  --compact                  JSON: one line per unit instead of indented output (not with
                             --select)
)" V3C_LIMIT_OPTIONS_HELP R"(  -h, --help                 this help

Exit codes: 0 ok, 1 usage, 2 input/output error, 3 invalid bitstream (a limit exceeded
included; what was parsed before is still printed).
)";

bool read_patterns(const std::vector<std::string>& texts,
                   std::vector<analyzer::SelectPattern>& patterns) {
  for (const std::string& text : texts) {
    analyzer::SelectPattern p;
    if (Status st = analyzer::parse_select_pattern(text, p); !st.ok()) {
      print_error(fmt::format("--select '{}': {}", text, st.error().message));
      return false;
    }
    patterns.push_back(std::move(p));
  }
  return true;
}

// The matches of --select, as text, JSON or NDJSON; nothing else goes to the output.
class SelectOutput final : public ParseOutput {
 public:
  SelectOutput(std::vector<analyzer::SelectPattern> patterns,
               std::vector<analyzer::SelectCondition> conditions,
               std::unique_ptr<analyzer::MatchWriter> writer, uint64_t max_memory)
      : writer_(std::move(writer)),
        sink_(std::move(patterns), *writer_, std::move(conditions), max_memory) {}
  Sink* sink() override { return &sink_; }
  void begin(const ParseSummary&) override { writer_->begin(); }
  void header_done() override {}
  void unit_done(const Error*) override {}
  void finish(const ParseSummary&, const DiagnosticCollector&) override { writer_->finish(); }
  // The patterns that matched no element.
  std::vector<std::string> unmatched() const {
    std::vector<std::string> out;
    for (size_t k = 0; k < sink_.patterns().size(); ++k)
      if (sink_.matches_of(k) == 0) out.push_back(sink_.patterns()[k].text);
    return out;
  }
  bool overflowed() const { return sink_.conditions_overflowed(); }
  // Elements matched, but none kept by the --where conditions.
  bool all_filtered_out() const {
    uint64_t matched = 0;
    for (size_t k = 0; k < sink_.patterns().size(); ++k) matched += sink_.matches_of(k);
    return matched > 0 && sink_.matches() == 0;
  }

 private:
  std::unique_ptr<analyzer::MatchWriter> writer_;
  analyzer::SelectSink sink_;
};

std::unique_ptr<analyzer::MatchWriter> make_match_writer(const std::string& format, std::FILE* out,
                                                         bool values_only) {
  if (format == "json") return analyzer::make_json_match_writer(out);
  if (format == "ndjson") return analyzer::make_ndjson_match_writer(out);
  return analyzer::make_text_match_writer(out, values_only);
}

}  // namespace

int parse_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line = read_command_line(
      argv,
      {.name = "parse",
       .help = kParseHelp,
       .with_value = with_limit_options({"--format", "--output", "--depth", "--select", "--where"}),
       .switches = {"--strict", "--compact", "--values-only", "--verbose"},
       .inputs = 1,
       .required = {},
       .usage = "one input file"},
      exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  const bool selecting = args.has("--select");
  const auto chosen =
      format_option(args, selecting ? std::vector<std::string>{"text", "json", "ndjson"}
                                    : std::vector<std::string>{"json", "ndjson", "text"});
  if (!chosen) return kUsage;
  const std::string& format = *chosen;
  std::vector<analyzer::SelectPattern> patterns;
  if (!read_patterns(args.values("--select"), patterns)) return kUsage;
  std::vector<analyzer::SelectCondition> conditions;
  for (const std::string& text : args.values("--where")) {
    analyzer::SelectCondition c;
    if (Status st = analyzer::parse_select_condition(text, c); !st.ok()) {
      print_error(fmt::format("--where '{}': {}", text, st.error().message));
      return kUsage;
    }
    conditions.push_back(std::move(c));
  }
  if (!conditions.empty() && !selecting) {
    print_error("--where goes with --select");
    return kUsage;
  }
  if (args.has("--compact") && (selecting || format != "json")) {
    print_error("--compact goes with --format json (without --select)");
    return kUsage;
  }
  if (args.has("--values-only") && (!selecting || format != "text")) {
    print_error("--values-only goes with --select and --format text");
    return kUsage;
  }
  ParseOptions options;
  if (!read_limits(args, options.limits)) return kUsage;
  const std::string depth = args.value("--depth").value_or("full");
  if (depth == "units") {
    options.depth = Depth::units;
  } else if (depth == "nal") {
    options.depth = Depth::nal;
  } else if (depth == "full") {
    options.depth = Depth::full;
    options.video_headers = true;
  } else {
    print_error("unknown depth '" + depth + "': use units, nal or full");
    return kUsage;
  }

  InputFile input;
  if (!open_input(args.positional()[0], input)) return kIo;
  Output out;
  if (const int e = out.open(args.value("--output"), false, {&input}); e != kOk) return e;

  std::unique_ptr<ParseOutput> output;
  SelectOutput* select = nullptr;
  if (selecting) {
    auto s = std::make_unique<SelectOutput>(
        std::move(patterns), std::move(conditions),
        make_match_writer(format, out.file(), args.has("--values-only")),
        options.limits.max_memory);
    select = s.get();
    output = std::move(s);
  } else if (format == "json") {
    output = make_json_output(out.file(), args.has("--compact"), options.limits.max_memory);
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
      const std::optional<Error> cut = output->cut(fmt::format("units[{}]", parser.unit_index()));
      if (!fatal.ok()) {
        unit_error = &fatal.error();
      } else if (!unit.payload_status.ok()) {
        unit_error = &unit.payload_status.error();
        summary.unit_errors++;
        print_error(unit.payload_status);
      } else if (cut) {
        unit_error = &*cut;
        summary.unit_errors++;
        print_error(Status(*cut));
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
  if (!out.commit()) return kIo;
  print_diagnostics(diags, args.has("--verbose"));
  const std::vector<std::string> unmatched =
      select ? select->unmatched() : std::vector<std::string>{};
  for (const std::string& p : unmatched)
    print_note(fmt::format("--select '{}' matches no element", p));
  if (select && select->overflowed()) {
    print_error(fmt::format(
        "--where: the matches waiting for the facts of their scopes outgrew {} of memory; the "
        "output stops there (narrow --select, or raise {})",
        describe_bytes(options.limits.max_memory), kMaxMemoryOption));
    return kInvalid;
  }
  const bool filtered_out = select && select->all_filtered_out();
  if (filtered_out)
    print_note("--where: no element --select matches is inside a scope with those facts");

  const size_t errors = diags.count(Severity::error);
  if (!fatal.ok() || summary.unit_errors > 0) return kInvalid;
  if (args.has("--strict") && errors > 0) {
    print_error(fmt::format("the stream is not valid: {} diagnostic{} of severity error (--strict)",
                            errors, errors == 1 ? "" : "s"));
    return kInvalid;
  }
  if (args.has("--strict") && (!unmatched.empty() || filtered_out)) return kInvalid;
  return kOk;
}

}  // namespace v3c::cli
