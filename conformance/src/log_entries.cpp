#include "v3c/conformance/log_entries.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <tuple>

#include "v3c/conformance/log_comparison.hpp"

namespace v3c::conformance {
namespace {

// The ids a line is under, and the component name each gives.
const char* qualifier(const std::string& key) {
  if (key == "SubmeshID") return "submesh";
  if (key == "SubdisplacementID") return "subdisplacement";
  if (key == "TileID") return "tile";
  if (key == "MapIdx") return "map";
  if (key == "AttrIdx") return "attr";
  if (key == "AttrPartIdx") return "part";
  return nullptr;
}

std::optional<uint64_t> number(const std::string& s) {
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

}  // namespace

std::string atlas_component(uint32_t atlas_id, std::string_view name) {
  return atlas_id == 0 ? std::string(name) : fmt::format("atlas{}.{}", atlas_id, name);
}

std::vector<LogEntry> log_entries(std::string_view kind, uint32_t atlas_id, std::string_view text) {
  const std::string base =
      atlas_component(atlas_id, kind.ends_with("_log") ? kind.substr(0, kind.size() - 4) : kind);
  const bool sections = kind == "picture_log";
  std::vector<LogEntry> out;
  std::optional<uint64_t> frame;
  std::string section;  // of the picture log: "geometry", "attribute", ...
  // The section's ids (MapIdx, AttrIdx, AttrPartIdx): kept for the lines below them.
  std::vector<std::pair<std::string, std::string>> section_ids;
  std::map<std::tuple<std::optional<uint64_t>, std::string, std::string>, unsigned> seen;
  for (const LogRecord& r : parse_log(text)) {
    if (sections && r.fields.size() == 1 && r.fields[0].first.empty()) {
      section = lower(r.fields[0].second);
      section_ids.clear();
      frame.reset();
      continue;
    }
    // The line's own ids (SubmeshID, TileID) qualify it alone; a picture-log line of ids only
    // (MapIdx = 0, ...) names the section's pictures below it.
    std::vector<std::pair<std::string, std::string>> ids;
    bool has_frame = false, only_ids = true, only_size = true;
    for (const auto& [key, value] : r.fields) {
      if (is_frame_key(key)) {
        frame = number(value);
        has_frame = true;
      } else if (qualifier(key)) {
        ids.emplace_back(qualifier(key), value);
      } else {
        only_ids = false;
      }
      if (key != "Width" && key != "Height") only_size = false;
    }
    if (sections && !ids.empty() && !has_frame) {
      // One order of the ids whatever the log's (TMC2 prints AttrIdx first, the V-DMC model
      // MapIdx), so that a picture is named alike in both and from a raw video file's name.
      section_ids = ids;
      const auto rank = [](const std::string& n) { return n == "map" ? 0 : n == "attr" ? 1 : 2; };
      std::stable_sort(section_ids.begin(), section_ids.end(),
                       [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
    }
    std::string component = base;
    if (!section.empty()) component += "." + section;
    for (const auto& [name, value] : sections ? section_ids : ids) component += "." + name + value;
    if (only_ids && (has_frame || !ids.empty())) continue;  // nothing but where it is
    // A picture section's size is the section's, not its last frame's.
    const std::optional<uint64_t> at = sections && only_size ? std::nullopt : frame;
    for (const auto& [key, value] : r.fields) {
      if (is_frame_key(key) || qualifier(key)) continue;
      const std::string name = key.empty() ? "text" : key;
      const unsigned n = ++seen[{at, component, name}];
      out.push_back({std::string(kind), at, component,
                     n == 1 ? name : fmt::format("{}#{}", name, n), value, r.line});
    }
  }
  return out;
}

}  // namespace v3c::conformance
