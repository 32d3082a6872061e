// v3c stats: where the bits of a stream go (docs/stats.md).
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "command_line.hpp"
#include "commands.hpp"
#include "limit_options.hpp"
#include "output.hpp"
#include "v3c/analyzer/html_report.hpp"
#include "v3c/analyzer/stats_output.hpp"

namespace v3c::cli {
namespace {

constexpr const char* kStatsHelp = R"(Usage: v3c stats FILE [options]

Where the bits of a V3C sample stream go: per V3C unit type, NAL unit type, syntax structure
and element, per frame (by component: atlas, base mesh, displacement, each video), per video
picture, patch mode, tile and submesh. The totals add up to the file size exactly.

Options:
  --format text|json|csv|html
                             text tables (default), the JSON document (docs/stats.md), tidy
                             CSV (frame,component,bits), or a self-contained HTML report
  --table NAME               text or CSV: only the table NAME, one of frame_components (the
                             CSV's default), by_unit_type, units, by_nal_unit_type, tree,
                             frames, groups, lods, pictures, patch_modes, tiles, submeshes
  --csv-dir DIR              write every table as DIR/NAME.csv (instead of -o)
  -o, --output OUT           write to OUT instead of standard output
  --compact                  JSON: on one line
)" V3C_LIMIT_OPTIONS_HELP R"(  -h, --help                 this help

Exit codes: 0 ok, 1 usage, 2 input/output error, 3 invalid bitstream (what was parsed is
still reported).
)";

}  // namespace

int stats_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line = read_command_line(
      argv,
      {.name = "stats",
       .help = kStatsHelp,
       .with_value = with_limit_options({"--format", "--output", "--table", "--csv-dir"}),
       .switches = {"--compact"},
       .inputs = 1,
       .required = {},
       .usage = "one input file"},
      exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  const auto chosen = format_option(args, {"text", "json", "csv", "html"});
  if (!chosen) return kUsage;
  const std::string& format = *chosen;
  if (args.has("--compact") && format != "json") {
    print_error("--compact goes with --format json");
    return kUsage;
  }
  const auto& tables = analyzer::stats_table_names();
  const auto table = args.value("--table");
  if (table) {
    if (format != "text" && format != "csv") {
      print_error("--table goes with --format text or csv");
      return kUsage;
    }
    if (std::find(tables.begin(), tables.end(), *table) == tables.end()) {
      print_error("unknown table '" + *table + "' (see v3c stats --help)");
      return kUsage;
    }
  }
  const auto csv_dir = args.value("--csv-dir");
  if (csv_dir && (table || args.has("--output") || args.has("--format"))) {
    print_error("--csv-dir writes every table as CSV: it goes without --table, -o and --format");
    return kUsage;
  }
  InputFile input;
  if (!open_input(args.positional()[0], input)) return kIo;
  Output out;
  if (!csv_dir)
    if (const int e = out.open(args.value("--output"), false, {&input}); e != kOk) return e;

  Limits limits;
  if (!read_limits(args, limits)) return kUsage;
  const bool progress = ::isatty(::fileno(stderr)) != 0 && input.size() > (64u << 20);
  analyzer::BitAllocation allocation;
  const analyzer::AnalyzeResult result =
      analyzer::analyze_stream(input, allocation, limits, [&](uint64_t position) {
        if (progress)
          fmt::print(stderr, "\rv3c: {:.0f}%", 100.0 * double(position) / double(input.size()));
      });
  if (progress) fmt::print(stderr, "\r          \r");
  for (const std::string& e : result.errors) print_error(e);
  if (!result.fatal.ok()) print_error(result.fatal);

  const int verdict = result.fatal.ok() && result.errors.empty() ? kOk : kInvalid;
  if (csv_dir) {
    std::error_code ec;
    std::filesystem::create_directories(*csv_dir, ec);
    for (const std::string& name : tables) {
      Output file;
      const std::string path = (std::filesystem::path(*csv_dir) / (name + ".csv")).string();
      if (const int e = file.open(path, false, {&input}); e != kOk) return e;
      (void)analyzer::stats_csv_table(allocation, name, [&](std::string_view piece) {
        (void)std::fwrite(piece.data(), 1, piece.size(), file.file());
      });
      if (!file.commit()) return kIo;
    }
    return verdict;
  }
  if (format == "json") {
    if (!analyzer::write_stats_json(allocation, input.path(), out.file(), args.has("--compact")) ||
        !out.commit()) {
      print_error("cannot write " + out.name());
      return kIo;
    }
    return result.fatal.ok() && result.errors.empty() ? kOk : kInvalid;
  }
  // Text and CSV are written as they are made; the HTML report is one document.
  bool written = true;
  const analyzer::TextOut put = [&](std::string_view piece) {
    written = std::fwrite(piece.data(), 1, piece.size(), out.file()) == piece.size() && written;
  };
  if (table && format == "text") {
    (void)analyzer::stats_text_table(allocation, *table, put);
  } else if (table) {
    (void)analyzer::stats_csv_table(allocation, *table, put);
  } else if (format == "text") {
    analyzer::stats_text(allocation, input.path(), put);
    // The tables the summary above does not show.
    for (const char* name : {"lods", "patch_modes", "tiles", "submeshes", "pictures"}) {
      put("\n");
      (void)analyzer::stats_text_table(allocation, name, put);
    }
  } else if (format == "csv") {
    analyzer::stats_csv(allocation, put);
  } else {
    put(analyzer::html_report(analyzer::stats_json(allocation, input.path())));
  }
  if (!written || !out.commit()) {
    print_error("cannot write " + out.name());
    return kIo;
  }
  return result.fatal.ok() && result.errors.empty() ? kOk : kInvalid;
}

}  // namespace v3c::cli
