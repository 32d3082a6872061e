#include "v3c/conformance/level_limits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <map>

#include "v3c/conformance/log_entries.hpp"
#include "v3c/parser/stream.hpp"
#include "v3c/syntax/v3c/names.hpp"

namespace v3c::conformance {
namespace {

// Tables, a row a level, as the test model's checker has them
// (vmeshConformance/configurationFileParser.hpp).
struct GeometryLevel {
  const char* name;
  uint32_t idc;
  uint64_t max_submeshes, max_tiles, max_atlas_size;                     // Table A-8
  uint64_t max_patches_per_second, max_submeshes_per_second, max_displ;  // Table A-9
  uint64_t max_vertices, max_vertices_per_second;                        // Table A-10
};
constexpr GeometryLevel kGeometry[] = {
    {"1.0", 30, 1, 1, 16384, 240, 30, 491520, 4000, 120000},
    {"2.0", 60, 1, 1, 65536, 240, 30, 1966080, 8000, 240000},
    {"2.1", 63, 2, 2, 524288, 480, 60, 15728640, 12000, 360000},
    {"2.2", 66, 4, 2, 1048576, 960, 120, 31457280, 24000, 720000},
};
struct AttributeLevel {
  const char* name;
  uint32_t idc;
  uint64_t max_attribute_size;  // Table A-7
};
constexpr AttributeLevel kAttribute[] = {
    {"1.0", 30, 2228224}, {"2.0", 60, 8912896}, {"3.0", 90, 35651584}};

uint64_t number(const std::string& s) {
  uint64_t v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

void add_check(std::vector<CheckResult>& out, const std::string& component, const std::string& key,
               uint64_t limit, const std::string& where,
               const std::vector<std::pair<uint64_t, uint64_t>>& values) {  // (frame, value)
  if (values.empty()) return;
  std::optional<uint64_t> first_over;
  uint64_t largest = 0, largest_frame = values.front().first;
  for (const auto& [frame, v] : values) {
    if (v > limit && !first_over) first_over = frame;
    if (v > largest) {
      largest = v;
      largest_frame = frame;
    }
  }
  out.push_back({"level", first_over ? first_over : largest_frame, component, key,
                 fmt::format("<= {} ({})", limit, where), std::to_string(largest),
                 first_over ? CheckVerdict::fail : CheckVerdict::pass});
}

// The sums of every `fps` consecutive frames (all of them when there are fewer), each at the
// window's first frame.
std::vector<std::pair<uint64_t, uint64_t>> per_second(const std::map<uint64_t, uint64_t>& per_frame,
                                                      unsigned fps) {
  std::vector<std::pair<uint64_t, uint64_t>> frames(per_frame.begin(), per_frame.end()), out;
  const size_t window = std::min<size_t>(std::max(1u, fps), frames.size());
  uint64_t sum = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    sum += frames[i].second;
    if (i + 1 >= window) {
      out.emplace_back(frames[i + 1 - window].first, sum);
      sum -= frames[i + 1 - window].second;
    }
  }
  return out;
}

}  // namespace

std::optional<StreamLevel> stream_level(std::span<const uint8_t> file) {
  Stream stream(file, ParseOptions{.depth = Depth::nal, .limits = {}});
  Status st = stream.read_header();
  for (UnitRef unit; st.ok() && stream.next(unit, st);) {
    if (unit->unit.header.vuh_unit_type != V3C_VPS || !unit->payload_status.ok()) continue;
    const ProfileTierLevel& p = unit->unit.vps.ptl;
    return StreamLevel{p.ptl_level_idc, p.ptl_attribute_level_idc,
                       names::is_vdmc_toolset(p.ptl_profile_toolset_idc)};
  }
  return std::nullopt;
}

std::vector<CheckResult> level_checks(const StreamLevel& level, const std::vector<DecodedLog>& logs,
                                      unsigned fps) {
  std::vector<CheckResult> out;
  const GeometryLevel* g = nullptr;
  for (const GeometryLevel& l : kGeometry)
    if (l.idc == level.level_idc) g = &l;
  const AttributeLevel* a = nullptr;
  for (const AttributeLevel& l : kAttribute)
    if (l.idc == level.attribute_level_idc) a = &l;
  if (!g)
    out.push_back({"level", std::nullopt, "vps", "ptl_level_idc", "30, 60, 63 or 66 (Table A-8)",
                   std::to_string(level.level_idc), CheckVerdict::fail});
  if (!a)
    out.push_back({"level", std::nullopt, "vps", "ptl_attribute_level_idc",
                   "30, 60 or 90 (Table A-7)", std::to_string(level.attribute_level_idc),
                   CheckVerdict::fail});
  if (!g || !a) return out;
  const std::string gl = fmt::format("level {}", g->name), al = fmt::format("level {}", a->name);

  for (const DecodedLog& log : logs) {
    const std::string prefix = log.atlas_id == 0 ? "" : fmt::format("atlas{}.", log.atlas_id);
    // key -> frame -> the largest value of a line, and the sum of its lines
    std::map<std::string, std::map<uint64_t, uint64_t>> largest, sums;
    for (const LogEntry& e : log_entries(log.kind, log.atlas_id, log.text)) {
      if (!e.frame) continue;
      const uint64_t v = number(e.value);
      uint64_t& m = largest[e.key][*e.frame];
      m = std::max(m, v);
      sums[e.key][*e.frame] += v;
    }
    auto frames = [](const std::map<uint64_t, uint64_t>& m) {
      return std::vector<std::pair<uint64_t, uint64_t>>(m.begin(), m.end());
    };
    if (log.kind == "atlas_log") {
      const std::string c = prefix + "atlas";
      add_check(out, c, "ASPSFrameSize", g->max_atlas_size, gl + ", Table A-8",
                frames(largest["ASPSFrameSize"]));
      add_check(out, c, "AttributeFrameSizeMax", a->max_attribute_size, al + ", Table A-7",
                frames(largest["AttributeFrameSizeMax"]));
      add_check(out, c, "NumSubmeshes", g->max_submeshes, gl + ", Table A-8",
                frames(largest["NumSubmeshes"]));
      add_check(out, c, "NumGeometryTilesAtlasFrame", g->max_tiles, gl + ", Table A-8",
                frames(largest["NumGeometryTilesAtlasFrame"]));
      // Eight mesh patches a submesh, as the model's checker limits them.
      add_check(out, c, "AtlasTotalMeshpatches", 8 * g->max_submeshes, gl + ", 8 x Table A-8",
                frames(largest["AtlasTotalMeshpatches"]));
      add_check(out, c, "NumSubmeshes per second", g->max_submeshes_per_second, gl + ", Table A-9",
                per_second(sums["NumSubmeshes"], fps));
      add_check(out, c, "AtlasTotalMeshpatches per second", g->max_patches_per_second,
                gl + ", Table A-9", per_second(sums["AtlasTotalMeshpatches"], fps));
    } else if (log.kind == "basemesh_log") {
      const std::string c = prefix + "basemesh";
      add_check(out, c, "NumVertices", g->max_vertices, gl + ", Table A-10",
                frames(largest["NumVertices"]));
      add_check(out, c, "NumVertices per second", g->max_vertices_per_second, gl + ", Table A-10",
                per_second(sums["NumVertices"], fps));
    } else if (log.kind == "ac_displacement_log") {
      const std::string c = prefix + "ac_displacement";
      add_check(out, c, "NumDisplacements", g->max_displ, gl + ", Table A-9",
                frames(largest["NumDisplacements"]));
      add_check(out, c, "NumDisplacements per second", g->max_displ, gl + ", Table A-9",
                per_second(sums["NumDisplacements"], fps));
    }
  }
  return out;
}

}  // namespace v3c::conformance
