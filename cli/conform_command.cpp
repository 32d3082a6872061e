// v3c conform: a stream decoded by v3c in process, its conformance logs compared key by key with
// the reference decoder's (docs/conformance.md).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "command_line.hpp"
#include "commands.hpp"
#include "decode_frames.hpp"
#include "limit_options.hpp"
#include "output.hpp"
#include "v3c/conformance/log_comparison.hpp"

namespace v3c::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kNonConforming = 4;

constexpr const char* kHelp = R"(Usage: v3c conform STREAM --reference-logs DIR [options]

Decodes a V-DMC stream with v3c's decoder (in process: the atlas, base-mesh, displacement and
video decoders and the reconstruction, as v3c decode --conformance-log) and compares each of its
conformance logs with the reference decoder's file of the same name in DIR
(<stem>_GOF_0_conformance_dec_<kind>.txt, <stem>_conformance_dec_bitstream_md5.txt), as the
reference decoder's checker compares them: line by line, key by key, spaces and header lines
ignored. Per log: pass, fail with the first difference (its frame, key and both values, and the
line in each file), or missing (a reference log v3c does not write for this stream). Where DIR
has no log named after STREAM but the logs of one stream, those are taken.

Options:
  --reference-logs DIR       the reference decoder's logs of the stream
  --format text|json         output format (default text)
  -o, --output OUT           write the report to OUT instead of standard output
)" V3C_LIMIT_OPTIONS_HELP R"(  -h, --help                 this help

Exit codes: 0 every log conforms, 1 usage, 2 input/output error, 3 the stream cannot be decoded
(no log), 4 a log differs or is missing.
)";

struct Verdict {
  std::string file, kind;
  enum class Result { pass, fail, missing } result = Result::pass;
  conformance::LogComparison comparison;
};

const char* word(Verdict::Result r) {
  return r == Verdict::Result::pass ? "pass" : r == Verdict::Result::fail ? "fail" : "missing";
}

}  // namespace

int conform_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line = read_command_line(
      argv,
      {.name = "conform",
       .help = kHelp,
       .with_value = with_limit_options({"--reference-logs", "--format", "--output"}),
       .switches = {},
       .inputs = 1,
       .required = {"--reference-logs"},
       .usage = "one stream and --reference-logs DIR"},
      exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  const auto format = format_option(args, {"text", "json"});
  if (!format) return kUsage;
  const fs::path reference_dir = *args.value("--reference-logs");
  if (std::error_code ec; !fs::is_directory(reference_dir, ec)) {
    print_error(reference_dir.string() + " is not a directory");
    return kIo;
  }
  InputFile input;
  if (!open_input(args.positional()[0], input)) return kIo;
  Output out;
  if (const int e = out.open(args.value("--output"), false, {&input}); e != kOk) return e;

  // The reference logs of the stream: those named after it, else the one stream's in DIR.
  std::string stem = fs::path(args.positional()[0]).stem().string();
  std::map<std::string, std::vector<fs::path>> by_stem;
  for (const auto& e : fs::directory_iterator(reference_dir)) {
    const std::string name = e.path().filename().string();
    const size_t at = name.find("_conformance_dec_");
    if (at == std::string::npos || !name.ends_with(".txt")) continue;
    const size_t gof = name.rfind("_GOF_", at);
    by_stem[name.substr(0, gof == std::string::npos ? at : gof)].push_back(e.path());
  }
  if (!by_stem.count(stem) && by_stem.size() == 1) stem = by_stem.begin()->first;
  if (!by_stem.count(stem)) {
    print_error("no reference log of " + stem + " in " + reference_dir.string());
    return kIo;
  }
  std::vector<fs::path> references = by_stem[stem];
  std::sort(references.begin(), references.end());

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

  std::vector<Verdict> verdicts;
  for (const fs::path& r : references) {
    Verdict v;
    v.file = r.filename().string();
    v.kind = v.file.substr(v.file.find("_conformance_dec_") + 17);
    v.kind = v.kind.substr(0, v.kind.size() - 4);
    const auto it = ours.find(v.file);
    if (it == ours.end()) {
      v.result = Verdict::Result::missing;
    } else {
      InputFile reference;
      if (!open_input(r.string(), reference)) return kIo;
      const auto bytes = reference.data();
      v.comparison = conformance::compare_logs(
          {reinterpret_cast<const char*>(bytes.data()), bytes.size()}, it->second->text);
      v.result = v.comparison.equal() ? Verdict::Result::pass : Verdict::Result::fail;
    }
    verdicts.push_back(std::move(v));
  }
  const bool conforms = std::all_of(verdicts.begin(), verdicts.end(), [](const Verdict& v) {
    return v.result == Verdict::Result::pass;
  });

  if (*format == "json") {
    nlohmann::ordered_json j;
    j["stream"] = input.path();
    j["reference_logs"] = reference_dir.string();
    j["verdict"] = conforms ? "pass" : "fail";
    j["logs"] = nlohmann::ordered_json::array();
    for (const Verdict& v : verdicts) {
      nlohmann::ordered_json l;
      l["kind"] = v.kind;
      l["file"] = v.file;
      l["verdict"] = word(v.result);
      if (v.result != Verdict::Result::missing) {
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
    for (const Verdict& v : verdicts) {
      passed += v.result == Verdict::Result::pass;
      if (v.result == Verdict::Result::pass) {
        fmt::print(out.file(), "pass     {} ({} lines)\n", v.kind, v.comparison.expected_records);
      } else if (v.result == Verdict::Result::missing) {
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
