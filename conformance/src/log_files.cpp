#include "v3c/conformance/log_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

#include "v3c/conformance/log_entries.hpp"

namespace v3c::conformance {

namespace fs = std::filesystem;

namespace {
constexpr std::string_view kMarker = "_conformance_dec_";
constexpr std::string_view kGof = "_GOF_0";
constexpr std::string_view kTmc2Marker = "_dec_";
constexpr std::string_view kTmc2Kinds[] = {"atlas_log",      "tile_log",      "picture_log",
                                           "hls_md5",        "bitstream_md5", "pcframe_log",
                                           "rec_pcframe_log"};
}  // namespace

std::string log_file_name(const LogFileName& n) {
  if (n.tmc2)
    return fmt::format(
        "{}{}{}.txt",
        n.atlas_id == 0 || n.whole_stream ? n.stem : fmt::format("{}_atlas{}", n.stem, n.atlas_id),
        kTmc2Marker, n.kind);
  if (n.whole_stream) return fmt::format("{}{}{}.txt", n.stem, kMarker, n.kind);
  const std::string prefix =
      n.atlas_id == 0 ? n.stem : fmt::format("{}_atlas{}", n.stem, n.atlas_id);
  return fmt::format("{}{}{}{}.txt", prefix, kGof, kMarker, n.kind);
}

namespace {

// "<stem>_atlas<j>": j, and `prefix` cut to the stem; 0 (and `prefix` as it is) without one.
uint32_t take_atlas_suffix(std::string_view& prefix) {
  const size_t a = prefix.rfind("_atlas");
  if (a == std::string_view::npos) return 0;
  const std::string_view digits = prefix.substr(a + 6);
  uint32_t id = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), id);
  if (ec != std::errc{} || end != digits.data() + digits.size() || digits.empty()) return 0;
  prefix = prefix.substr(0, a);
  return id;
}

std::optional<LogFileName> parse_tmc2_name(std::string_view file) {
  for (std::string_view kind : kTmc2Kinds) {
    const std::string suffix = std::string(kTmc2Marker) + std::string(kind) + ".txt";
    if (!file.ends_with(suffix) || file.size() == suffix.size()) continue;
    LogFileName n;
    n.tmc2 = true;
    n.kind = std::string(kind);
    n.whole_stream = kind == "bitstream_md5";
    std::string_view prefix = file.substr(0, file.size() - suffix.size());
    n.atlas_id = take_atlas_suffix(prefix);
    n.stem = std::string(prefix);
    return n;
  }
  return std::nullopt;
}

}  // namespace

std::optional<LogFileName> parse_log_file_name(std::string_view file) {
  const size_t at = file.rfind(kMarker);
  if (at == std::string_view::npos) return parse_tmc2_name(file);
  if (!file.ends_with(".txt")) return std::nullopt;
  LogFileName n;
  n.kind = std::string(file.substr(at + kMarker.size(), file.size() - 4 - at - kMarker.size()));
  if (n.kind.empty()) return std::nullopt;
  std::string_view prefix = file.substr(0, at);
  n.whole_stream = !prefix.ends_with(kGof);
  if (!n.whole_stream) prefix.remove_suffix(kGof.size());
  if (!n.whole_stream) n.atlas_id = take_atlas_suffix(prefix);
  n.stem = std::string(prefix);
  return n;
}

Status find_logs(const fs::path& dir, std::string& stem, std::vector<fs::path>& out) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return Status(Error{dir.string() + " is not a directory", dir.string(), 0});
  std::map<std::string, std::vector<fs::path>> by_stem;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (const auto n = parse_log_file_name(e.path().filename().string()))
      by_stem[n->stem].push_back(e.path());
  if (!by_stem.count(stem) && by_stem.size() == 1) stem = by_stem.begin()->first;
  const auto it = by_stem.find(stem);
  if (it == by_stem.end())
    return Status(
        Error{fmt::format("no conformance log of {} in {}", stem, dir.string()), dir.string(), 0});
  out = it->second;
  std::sort(out.begin(), out.end());
  return {};
}

Status log_checks(const std::vector<fs::path>& files, std::vector<ExpectedCheck>& out) {
  for (const fs::path& f : files) {
    const auto name = parse_log_file_name(f.filename().string());
    if (!name) continue;
    std::ifstream in(f, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) return Status(Error{"cannot read " + f.string(), f.string(), 0});
    for (LogEntry& e : log_entries(name->kind, name->atlas_id, text.str()))
      out.push_back({std::move(e.kind), e.frame, std::move(e.component), std::move(e.key),
                     std::move(e.value)});
  }
  return {};
}

}  // namespace v3c::conformance
