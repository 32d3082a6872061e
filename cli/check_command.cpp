// v3c check: is each stream valid? One verdict line a file, with its first errors.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "command_line.hpp"
#include "commands.hpp"
#include "limit_options.hpp"
#include "output.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c::cli {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kHelp = R"(Usage: v3c check FILE... [options]

Parses each V3C sample stream down to each syntax element and says whether it is valid: no
framing or unit failure and no diagnostic of severity error (docs/diagnostics.md). One line a
file, with its first errors below it.

Options:
  --format text|json         output format (default text). json: {"schema_version": 1,
                             "files": [{"file": {"name", "size"}, "valid", "complete",
                             "units", "errors", "warnings", "first_errors": [{"severity",
                             "code", "message", "path", "byte", "bit"}]}]}
  --max-errors N             errors listed per file (default 3)
  -v, --verbose              list warnings too (in first_errors as well)
  -o, --output OUT           write to OUT instead of standard output
)" V3C_LIMIT_OPTIONS_HELP R"(  -h, --help                 this help

Exit codes: 0 every file valid, 1 usage, 2 a file could not be read, 3 a file is not valid.
)";

struct Finding {
  std::string severity, code, message, path;
  uint64_t bit = 0;
};

struct Verdict {
  std::string name;
  uint64_t size = 0;
  bool readable = true;
  bool complete = true;
  uint64_t units = 0;
  uint64_t errors = 0;
  uint64_t warnings = 0;
  std::vector<Finding> listed;
};

Finding finding_of(const Error& e, const char* code) {
  return {"error", code, e.message, e.path, e.bit};
}

// `opened`: how opening `input` went.
Verdict check_file(const std::string& path, InputFile& input, const Status& opened,
                   const Limits& limits, bool verbose, size_t max) {
  Verdict v;
  v.name = opened.ok() ? input.path() : path;  // "standard input" for "-"
  if (!opened.ok()) {
    v.readable = false;
    v.complete = false;
    v.errors = 1;
    v.listed.push_back(finding_of(opened.error(), "io"));
    return v;
  }
  v.size = input.size();
  DiagnosticCollector diags;
  std::vector<Finding> failures;
  StreamParser parser(input.data(), ParseOptions{.depth = Depth::full, .limits = limits}, &diags);
  Status fatal = parser.read_header();
  SampleStreamV3cUnit unit;
  while (fatal.ok() && parser.next(unit, fatal)) {
    if (!fatal.ok()) break;
    ++v.units;
    if (!unit.payload_status.ok()) {
      v.complete = false;
      ++v.errors;
      if (failures.size() < max)
        failures.push_back(finding_of(unit.payload_status.error(), "unit-failed"));
    }
    input.release_before(parser.position());
  }
  if (!fatal.ok()) {
    v.complete = false;
    ++v.errors;
    failures.push_back(finding_of(fatal.error(), "stream-failed"));
  }
  v.errors += diags.count(Severity::error);
  v.warnings = diags.count(Severity::warning);
  // In file order: the diagnostics and the failures, each list already in that order.
  std::vector<Finding> all = failures;
  for (const Diagnostic& d : diags.kept()) {
    if (d.severity == Severity::error || (verbose && d.severity == Severity::warning))
      all.push_back({to_string(d.severity), d.code, d.message, d.path, d.bit});
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const Finding& a, const Finding& b) { return a.bit < b.bit; });
  if (all.size() > max) all.resize(max);
  v.listed = std::move(all);
  return v;
}

std::string plural(uint64_t n, const char* what) {
  return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
}

void write_text(std::FILE* out, const Verdict& v) {
  if (!v.readable) {
    fmt::print(out, "{}: cannot be read: {}\n", v.name, v.listed.front().message);
    return;
  }
  if (v.errors == 0) {
    fmt::print(out, "{}: valid ({} units{})\n", v.name, v.units,
               v.warnings ? ", " + plural(v.warnings, "warning") : "");
  } else {
    fmt::print(out, "{}: not valid: {}, {}{}\n", v.name, plural(v.errors, "error"),
               plural(v.warnings, "warning"), v.complete ? "" : " (not parsed to its end)");
  }
  for (const Finding& f : v.listed)
    fmt::print(out, "  {}\n", finding_line(f.severity, f.code, f.message, f.path, f.bit));
}

Json verdict_json(const Verdict& v) {
  Json j = Json::object();
  j["file"] = {{"name", v.name}, {"size", v.size}};
  j["valid"] = v.readable && v.errors == 0;
  j["complete"] = v.complete;
  j["units"] = v.units;
  j["errors"] = v.errors;
  j["warnings"] = v.warnings;
  Json first = Json::array();
  for (const Finding& f : v.listed)
    first.push_back({{"severity", f.severity},
                     {"code", f.code},
                     {"message", f.message},
                     {"path", f.path},
                     {"byte", f.bit / 8},
                     {"bit", f.bit}});
  j["first_errors"] = std::move(first);
  return j;
}

}  // namespace

int check_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line =
      read_command_line(argv,
                        {.name = "check",
                         .help = kHelp,
                         .with_value = with_limit_options({"--format", "--output", "--max-errors"}),
                         .switches = {"--verbose"},
                         .inputs = 0,
                         .required = {},
                         .usage = "one or more input files"},
                        exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  const auto chosen = format_option(args, {"text", "json"});
  if (!chosen) return kUsage;
  const std::string& format = *chosen;
  std::optional<uint64_t> max_errors = 3;
  if (!number_option(args, "--max-errors", 0, 1000000, max_errors)) return kUsage;
  Limits limits;
  if (!read_limits(args, limits)) return kUsage;
  // The output may not be one of the inputs: open them all first (mapping costs no memory).
  std::vector<InputFile> inputs(args.positional().size());
  std::vector<Status> opened;
  for (size_t i = 0; i < inputs.size(); ++i) opened.push_back(inputs[i].open(args.positional()[i]));
  Output out;
  if (auto path = args.value("--output")) {
    for (const InputFile& input : inputs) {
      if (auto same = same_file_as_input(*path, {&input})) {
        print_error(*same);
        return kUsage;
      }
    }
  }
  if (const int e = out.open(args.value("--output"), false, {}); e != kOk) return e;

  Json files = Json::array();
  bool unreadable = false, invalid = false;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const Verdict v = check_file(args.positional()[i], inputs[i], opened[i], limits,
                                 args.has("--verbose"), *max_errors);
    inputs[i] = InputFile();  // unmapped once checked
    unreadable |= !v.readable;
    invalid |= v.errors > 0;
    if (format == "text") {
      write_text(out.file(), v);
    } else {
      files.push_back(verdict_json(v));
    }
  }
  if (format == "json")
    fmt::print(out.file(), "{}\n", Json{{"schema_version", 1}, {"files", files}}.dump(2));
  if (!out.commit()) return kIo;
  if (unreadable) return kIo;
  return invalid ? kInvalid : kOk;
}

}  // namespace v3c::cli
