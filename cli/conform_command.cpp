// v3c conform: a stream decoded by v3c in process, its conformance logs compared key by key with
// the reference decoder's (docs/conformance.md).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "command_line.hpp"
#include "commands.hpp"
#include "conform_suite.hpp"
#include "decode_frames.hpp"
#include "limit_options.hpp"
#include "output.hpp"
#include "v3c/conformance/log_comparison.hpp"
#include "v3c/conformance/log_files.hpp"

namespace v3c::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kConformHelp = R"(Usage: v3c conform STREAM --reference-logs DIR [options]
       v3c conform SUITE.json [options]
       v3c conform --make-suite STREAM... -o SUITE.json [options]

With --reference-logs: decodes a V-DMC stream with v3c's decoder (in process: everything v3c
decode --conformance-log does) and compares each of its conformance logs with the reference
decoder's file of the same name in DIR (<stem>_GOF_0_conformance_dec_<kind>.txt,
<stem>_conformance_dec_bitstream_md5.txt) as the reference decoder's checker compares them: line
by line, key by key, spaces and header lines ignored. Per log: pass, fail with the first
difference (its frame, key and both values, and the line in each file), or missing. Where DIR
has no log named after STREAM but the logs of one stream, those are taken.

With SUITE.json (a suite manifest, docs/conformance.md): runs every stream of the suite through
the decoder under test, each in a process of its own, and compares what it gives with the
suite's expected values, value by value: a verdict per stream (pass, fail, error, timeout,
not-supported, skipped, expected-failure) with its first divergence, and one per check. Each
stream's own parse must be clean and its rewrite byte for byte; V-DMC streams must be within the
level limits of their signalled level.

With --make-suite: writes a suite manifest of the streams, their expected values taken from the
reference decoder's logs in each stream's directory (or --reference-logs DIR, where {stem} stands
for the stream's name) and, with
--reference-meshes DIR, the rounded hashes of the reference decoder's decoded meshes.

Options:
  --reference-logs DIR       the reference decoder's logs of the stream
  --format text|json         output format (default text)
  -o, --output OUT           write the report (the manifest, with --make-suite) to OUT
Suite runs:
  --streams-dir DIR          where the suite's relative paths start (default: the suite's folder)
  --decoder 'CMD'            the decoder under test, a shell command with {stream}, {outdir},
                             {name} and {stem} replaced; it writes its meshes (OBJ or PLY, a
                             file a frame, named with the frame number) and optionally its
                             conformance logs into {outdir} (default: v3c's own decoder)
  -j, --jobs N               streams decoded at once (default: the number of cores)
  --timeout S                seconds a stream may take (default 600)
  --only NAME                run only this stream (repeatable)
  --fps N                    frames a second, for the per-second level limits (default 30)
  --no-level-checks          do not check the level limits of V-DMC streams
  --no-stream-checks         do not check the streams' own parse and rewrite
  --junit FILE               also write a JUnit XML report
  --markdown FILE            also write a Markdown report
  --html FILE                also write an HTML report (one page, no request)
Making suites:
  --make-suite               write a manifest instead of running one
  --name NAME                the suite's name (default: the manifest's file name)
  --suite-version V          its version (default 1)
  --description TEXT         what it is
  --by-reference             name each stream's reference-log directory instead of copying its
                             values into the manifest
  --reference-meshes DIR     the reference decoder's decoded meshes (<stem>_<frame>_dec.obj)
  --reference-textures DIR   the reference decoder's textures (<stem>_<frame>_dec.png): their
                             plane MD5s
  --known-error CODE         a diagnostic code of an error the streams are known to have (their
                             encoder's, documented elsewhere): reported, not failed (repeatable)
  --digits N                 significant digits of the rounded mesh hashes (default 6)
  --tolerance P[,T]          compare decoded meshes with the reference meshes, positions within
                             P and texture coordinates within T (default P)
)" V3C_LIMIT_OPTIONS_HELP R"(  -h, --help                 this help

Exit codes: 0 every log or stream conforms (suites: or is not supported, skipped or an expected
failure), 1 usage, 2 input/output error, 3 the stream cannot be decoded (no log) or the suite is
not valid, 4 a log or stream does not conform.
)";

struct LogVerdict {
  std::string file, kind;
  enum class Result { pass, fail, missing } result = Result::pass;
  conformance::LogComparison comparison;
};

const char* word(LogVerdict::Result r) {
  return r == LogVerdict::Result::pass   ? "pass"
         : r == LogVerdict::Result::fail ? "fail"
                                         : "missing";
}

}  // namespace

int conform_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line = read_command_line(
      argv,
      {.name = "conform",
       .help = kConformHelp,
       .with_value = with_limit_options({"--reference-logs",
                                         "--format",
                                         "--output",
                                         "--streams-dir",
                                         "--decoder",
                                         "--jobs",
                                         "--timeout",
                                         "--only",
                                         "--fps",
                                         "--junit",
                                         "--markdown",
                                         "--html",
                                         "--name",
                                         "--suite-version",
                                         "--description",
                                         "--reference-meshes",
                                         "--reference-textures",
                                         "--known-error",
                                         "--digits",
                                         "--tolerance"}),
       .switches = {"--make-suite", "--by-reference", "--no-level-checks", "--no-stream-checks"},
       .inputs = 0,
       .required = {},
       .usage = "STREAM --reference-logs DIR, a SUITE.json, or --make-suite STREAM..."},
      exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  if (args.has("--make-suite")) return make_suite_command(args);
  if (args.positional().size() != 1) {
    print_error(
        "conform takes one stream with --reference-logs DIR, or one suite manifest (see "
        "v3c conform --help)");
    return kUsage;
  }
  if (!args.has("--reference-logs")) return run_suite_command(args, argv);
  const auto format = format_option(args, {"text", "json"});
  if (!format) return kUsage;
  const fs::path reference_dir = *args.value("--reference-logs");
  InputFile input;
  if (!open_input(args.positional()[0], input)) return kIo;
  Output out;
  if (const int e = out.open(args.value("--output"), false, {&input}); e != kOk) return e;

  // The reference logs of the stream: those named after it, else the one stream's in DIR.
  std::string stem = fs::path(args.positional()[0]).stem().string();
  std::vector<fs::path> references;
  if (const Status st = conformance::find_logs(reference_dir, stem, references); !st.ok()) {
    print_error(st.error().message);
    return kIo;
  }

  std::vector<decoder::ConformanceLog> logs;
  FrameOutputs outputs;
  outputs.stem = stem;
  if (!read_limits(args, outputs.limits)) return kUsage;
  outputs.collected = &logs;
  const int decoded = decode_frames(input, outputs);
  if (decoded == kIo) return kIo;
  std::map<std::string, const decoder::ConformanceLog*> ours;
  for (const decoder::ConformanceLog& log : logs)
    ours[conformance_log_name(outputs.stem, log)] = &log;

  std::vector<LogVerdict> verdicts;
  for (const fs::path& r : references) {
    LogVerdict v;
    v.file = r.filename().string();
    v.kind = conformance::parse_log_file_name(v.file)->kind;
    const auto it = ours.find(v.file);
    if (it == ours.end()) {
      v.result = LogVerdict::Result::missing;
    } else {
      InputFile reference;
      if (!open_input(r.string(), reference)) return kIo;
      const auto bytes = reference.data();
      v.comparison = conformance::compare_logs(
          {reinterpret_cast<const char*>(bytes.data()), bytes.size()}, it->second->text);
      v.result = v.comparison.equal() ? LogVerdict::Result::pass : LogVerdict::Result::fail;
    }
    verdicts.push_back(std::move(v));
  }
  const bool conforms = std::all_of(verdicts.begin(), verdicts.end(), [](const LogVerdict& v) {
    return v.result == LogVerdict::Result::pass;
  });

  if (*format == "json") {
    nlohmann::ordered_json j;
    j["file"] = {{"name", input.path()}, {"size", input.size()}};
    j["reference_logs"] = reference_dir.string();
    j["verdict"] = conforms ? "pass" : "fail";
    j["logs"] = nlohmann::ordered_json::array();
    for (const LogVerdict& v : verdicts) {
      nlohmann::ordered_json l;
      l["kind"] = v.kind;
      l["reference_log"] = v.file;
      l["verdict"] = word(v.result);
      if (v.result != LogVerdict::Result::missing) {
        l["reference_records"] = v.comparison.expected_records;
        l["records"] = v.comparison.actual_records;
        l["equal_records"] = v.comparison.equal_records;
      }
      if (const auto& m = v.comparison.first)
        l["first_difference"] = {{"frame", m->frame},
                                 {"key", m->key},
                                 {"reference", m->expected},
                                 {"ours", m->actual},
                                 {"reference_line", m->expected_line},
                                 {"line", m->actual_line}};
      j["logs"].push_back(std::move(l));
    }
    fmt::print(out.file(), "{}\n", j.dump(2));
  } else {
    size_t passed = 0;
    for (const LogVerdict& v : verdicts) {
      passed += v.result == LogVerdict::Result::pass;
      if (v.result == LogVerdict::Result::pass) {
        fmt::print(out.file(), "pass     {} ({} lines)\n", v.kind, v.comparison.expected_records);
      } else if (v.result == LogVerdict::Result::missing) {
        fmt::print(out.file(), "missing  {}: v3c wrote no such log for this stream\n", v.kind);
      } else {
        const conformance::LogMismatch& m = *v.comparison.first;
        fmt::print(out.file(),
                   "FAIL     {}: first difference{}, {}: reference {}, ours {} (reference line "
                   "{}, ours {}; {} lines equal before it)\n",
                   v.kind, m.frame.empty() ? "" : " in frame " + m.frame,
                   m.key.empty() ? "a line" : m.key, m.expected.empty() ? "(none)" : m.expected,
                   m.actual.empty() ? "(none)" : m.actual, m.expected_line, m.actual_line,
                   v.comparison.equal_records);
      }
    }
    fmt::print(out.file(), "{}: {} of {} logs conform\n", input.path(), passed, verdicts.size());
  }
  if (!out.commit()) return kIo;
  if (logs.empty()) return kInvalid;
  return conforms ? kOk : kNonConforming;
}

}  // namespace v3c::cli
