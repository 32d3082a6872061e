// v3c check: is each stream valid? One verdict line a file, with its first errors.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "command_line.hpp"
#include "commands.hpp"
#include "limit_options.hpp"
#include "output.hpp"
#include "v3c/decoder/atlas/atlas_hash_stream.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_check.hpp"

namespace v3c::cli {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kCheckHelp = R"(Usage: v3c check FILE... [options]

Parses each V3C sample stream down to each syntax element and says whether it is valid: no
framing or unit failure and no diagnostic of severity error (docs/diagnostics.md). One line a
file, with its first errors below it. Decoded atlas information hash SEI messages are checked
against the atlas frames they follow: a hash that differs is an error (atlas-hash-mismatch).

Options:
  --format text|json         output format (default text). json: {"schema_version": 1,
                             "files": [{"file": {"name", "size"}, "valid", "complete",
                             "units", "errors", "warnings", "hash_sei": {"messages",
                             "hashes", "matched", "differ", "not_computed"}, "first_errors":
                             [{"severity", "code", "message", "path", "byte", "bit"}]}]}
  --max-errors N             errors listed per file (default 3)
  -v, --verbose              list warnings too (in first_errors as well)
  -o, --output OUT           write to OUT instead of standard output
)" V3C_LIMIT_OPTIONS_HELP R"(  -h, --help                 this help

Exit codes: 0 every file valid, 1 usage, 2 a file could not be read, 3 a file is not valid.
)";

struct HashSeiCounts {
  uint64_t messages = 0, hashes = 0, matched = 0, differ = 0, not_computed = 0;
};

struct Verdict {
  std::string name;
  uint64_t size = 0;
  bool readable = true;
  StreamValidity validity;
  HashSeiCounts hash_sei;
};

void add_finding(StreamValidity& s, StreamFinding f, size_t max) {
  if (f.severity == "error") ++s.errors;
  if (f.severity == "warning") ++s.warnings;
  if (s.listed.size() < max) s.listed.push_back(std::move(f));
}

// The decoded atlas information hash messages, each hash recomputed from its frame.
void check_hash_sei(InputFile& input, const Limits& limits, bool verbose, size_t max, Verdict& v) {
  decoder::StreamHashChecks checks;
  (void)decoder::check_stream_atlas_hashes(input.data(), limits, checks);  // parsed already
  v.hash_sei.messages = checks.messages;
  for (const decoder::FrameHashCheck& f : checks.checks) {
    const decoder::AtlasHashCheck& c = f.check;
    ++v.hash_sei.hashes;
    const std::string what = fmt::format(
        "atlas {} frame {}: the decoded atlas information hash SEI message's {}{} {}", f.atlas_id,
        f.frame_index, c.unit, c.tile_id ? fmt::format(" {}", *c.tile_id) : "", c.type);
    if (!c.not_supported.empty()) {
      ++v.hash_sei.not_computed;
      if (verbose)
        add_finding(v.validity,
                    {"warning", "atlas-hash-not-computed",
                     what + " is not computed: " + c.not_supported, "", 0},
                    max);
    } else if (c.ok()) {
      ++v.hash_sei.matched;
    } else {
      ++v.hash_sei.differ;
      add_finding(
          v.validity,
          {"error", "atlas-hash-mismatch",
           fmt::format("{} is {}, the frame's is {}", what, c.signalled, c.computed), "", 0},
          max);
    }
  }
}

// `opened`: how opening `input` went.
Verdict check_file(const std::string& path, InputFile& input, const Status& opened,
                   const Limits& limits, bool verbose, size_t max) {
  Verdict v;
  v.name = opened.ok() ? input.path() : path;  // "standard input" for "-"
  if (!opened.ok()) {
    v.readable = false;
    v.validity.complete = false;
    v.validity.errors = 1;
    v.validity.listed.push_back(
        {"error", "io", opened.error().message, opened.error().path, opened.error().bit});
    return v;
  }
  v.size = input.size();
  v.validity = check_stream(input, limits, verbose, max);
  if (v.validity.complete) check_hash_sei(input, limits, verbose, max, v);
  return v;
}

std::string plural(uint64_t n, const char* what) {
  return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
}

void write_text(std::FILE* out, const Verdict& v) {
  if (!v.readable) {
    fmt::print(out, "{}: cannot be read: {}\n", v.name, v.validity.listed.front().message);
    return;
  }
  const StreamValidity& s = v.validity;
  const std::string hashes = v.hash_sei.hashes ? fmt::format(", {} of {} SEI hashes match",
                                                             v.hash_sei.matched, v.hash_sei.hashes)
                                               : "";
  if (s.errors == 0) {
    fmt::print(out, "{}: valid ({} units{}{})\n", v.name, s.units,
               s.warnings ? ", " + plural(s.warnings, "warning") : "", hashes);
  } else {
    fmt::print(out, "{}: not valid: {}, {}{}{}\n", v.name, plural(s.errors, "error"),
               plural(s.warnings, "warning"), hashes, s.complete ? "" : " (not parsed to its end)");
  }
  for (const StreamFinding& f : s.listed)
    fmt::print(out, "  {}\n", finding_line(f.severity, f.code, f.message, f.path, f.bit));
}

Json verdict_json(const Verdict& v) {
  Json j = Json::object();
  j["file"] = {{"name", v.name}, {"size", v.size}};
  const StreamValidity& s = v.validity;
  j["valid"] = v.readable && s.errors == 0;
  j["complete"] = s.complete;
  j["units"] = s.units;
  j["errors"] = s.errors;
  j["warnings"] = s.warnings;
  j["hash_sei"] = {{"messages", v.hash_sei.messages},
                   {"hashes", v.hash_sei.hashes},
                   {"matched", v.hash_sei.matched},
                   {"differ", v.hash_sei.differ},
                   {"not_computed", v.hash_sei.not_computed}};
  Json first = Json::array();
  for (const StreamFinding& f : s.listed)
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
                         .help = kCheckHelp,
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
    invalid |= v.validity.errors > 0;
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
