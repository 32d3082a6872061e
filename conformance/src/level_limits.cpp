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

// Tables of ISO/IEC 23090-5 (V-PCC), a row a level, as TMC2's checker has them
// (PccLibConformance/include/PCCConfigurationFileParser.h).
struct VpccLevel {
  const char* name;
  uint32_t idc;
  uint64_t max_map_count, max_attributes, max_attribute_dimension;  // Table A-5
  uint64_t max_proj_patches, max_raw_patches, max_eom_patches;      // Table A-6
  uint64_t max_tiles, max_atlas_size;
  uint64_t max_proj_per_second, max_raw_per_second, max_eom_per_second;
};
constexpr VpccLevel kVpcc[] = {
    {"1.0", 30, 2, 1, 3, 2048, 32, 32, 50, 2228224, 65536, 1024, 1024},
    {"1.5", 45, 2, 3, 3, 4096, 64, 32, 50, 2228224, 131072, 2048, 1024},
    {"2.0", 60, 4, 4, 3, 16384, 128, 64, 200, 8912896, 524288, 4096, 2048},
    {"2.5", 75, 4, 8, 4, 32384, 128, 64, 200, 8912896, 1036288, 4096, 2048},
    {"3.0", 90, 8, 16, 5, 65536, 512, 128, 500, 35651584, 2097152, 16384, 4096},
    {"3.5", 105, 8, 24, 6, 65536, 512, 512, 500, 35651584, 4194304, 32768, 32768},
};

// The number its leading digits make; 0 without any.
uint64_t leading_number(const std::string& s) {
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

namespace {

// key -> frame -> the largest value of a line (by frame), and the sum of its lines.
struct LogValues {
  std::map<std::string, std::map<uint64_t, uint64_t>> largest, sums;
  std::vector<std::pair<uint64_t, uint64_t>> frames(const std::string& key) {
    const auto& m = largest[key];
    return {m.begin(), m.end()};
  }
};

LogValues values_of(const DecodedLog& log) {
  LogValues v;
  for (const LogEntry& e : log_entries(log.kind, log.atlas_id, log.text)) {
    if (!e.frame) continue;
    const uint64_t n = leading_number(e.value);
    uint64_t& m = v.largest[e.key][*e.frame];
    m = std::max(m, n);
    v.sums[e.key][*e.frame] += n;
  }
  return v;
}

// The V-PCC limits, on TMC2's atlas log: per frame its sizes and counts, per second its patches.
std::vector<CheckResult> vpcc_level_checks(const StreamLevel& level,
                                           const std::vector<DecodedLog>& logs, unsigned fps) {
  std::vector<CheckResult> out;
  const VpccLevel* l = nullptr;
  for (const VpccLevel& row : kVpcc)
    if (row.idc == level.level_idc) l = &row;
  if (!l) {
    out.push_back({"level", std::nullopt, "vps", "ptl_level_idc",
                   "30, 45, 60, 75, 90 or 105 (Table A-5)", std::to_string(level.level_idc),
                   CheckVerdict::fail});
    return out;
  }
  const std::string a5 = fmt::format("level {}, Table A-5", l->name);
  const std::string a6 = fmt::format("level {}, Table A-6", l->name);
  for (const DecodedLog& log : logs) {
    if (log.kind != "atlas_log") continue;
    LogValues v = values_of(log);
    const std::string c = atlas_component(log.atlas_id, "atlas");
    add_check(out, c, "VPSMapCount", l->max_map_count, a5, v.frames("VPSMapCount"));
    add_check(out, c, "AttributeCount", l->max_attributes, a5, v.frames("AttributeCount"));
    add_check(out, c, "AttributeDimension", l->max_attribute_dimension, a5,
              v.frames("AttributeDimension"));
    add_check(out, c, "ASPSFrameSize", l->max_atlas_size, a6, v.frames("ASPSFrameSize"));
    add_check(out, c, "NumTilesAtlasFrame", l->max_tiles, a6, v.frames("NumTilesAtlasFrame"));
    const std::pair<const char*, std::pair<uint64_t, uint64_t>> patches[] = {
        {"AtlasTotalNumProjPatches", {l->max_proj_patches, l->max_proj_per_second}},
        {"AtlasTotalNumRawPatches", {l->max_raw_patches, l->max_raw_per_second}},
        {"AtlasTotalNumEomPatches", {l->max_eom_patches, l->max_eom_per_second}}};
    for (const auto& [key, limits] : patches) {
      add_check(out, c, key, limits.first, a6, v.frames(key));
      add_check(out, c, std::string(key) + " per second", limits.second, a6,
                per_second(v.sums[key], fps));
    }
  }
  return out;
}

}  // namespace

std::vector<CheckResult> level_checks(const StreamLevel& level, const std::vector<DecodedLog>& logs,
                                      unsigned fps) {
  if (!level.vdmc) return vpcc_level_checks(level, logs, fps);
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
    LogValues v = values_of(log);
    if (log.kind == "atlas_log") {
      const std::string c = atlas_component(log.atlas_id, "atlas");
      add_check(out, c, "ASPSFrameSize", g->max_atlas_size, gl + ", Table A-8",
                v.frames("ASPSFrameSize"));
      add_check(out, c, "AttributeFrameSizeMax", a->max_attribute_size, al + ", Table A-7",
                v.frames("AttributeFrameSizeMax"));
      add_check(out, c, "NumSubmeshes", g->max_submeshes, gl + ", Table A-8",
                v.frames("NumSubmeshes"));
      add_check(out, c, "NumGeometryTilesAtlasFrame", g->max_tiles, gl + ", Table A-8",
                v.frames("NumGeometryTilesAtlasFrame"));
      // Eight mesh patches a submesh, as the model's checker limits them.
      add_check(out, c, "AtlasTotalMeshpatches", 8 * g->max_submeshes, gl + ", 8 x Table A-8",
                v.frames("AtlasTotalMeshpatches"));
      add_check(out, c, "NumSubmeshes per second", g->max_submeshes_per_second, gl + ", Table A-9",
                per_second(v.sums["NumSubmeshes"], fps));
      add_check(out, c, "AtlasTotalMeshpatches per second", g->max_patches_per_second,
                gl + ", Table A-9", per_second(v.sums["AtlasTotalMeshpatches"], fps));
    } else if (log.kind == "basemesh_log") {
      const std::string c = atlas_component(log.atlas_id, "basemesh");
      add_check(out, c, "NumVertices", g->max_vertices, gl + ", Table A-10",
                v.frames("NumVertices"));
      add_check(out, c, "NumVertices per second", g->max_vertices_per_second, gl + ", Table A-10",
                per_second(v.sums["NumVertices"], fps));
    } else if (log.kind == "ac_displacement_log") {
      const std::string c = atlas_component(log.atlas_id, "ac_displacement");
      add_check(out, c, "NumDisplacements", g->max_displ, gl + ", Table A-9",
                v.frames("NumDisplacements"));
      add_check(out, c, "NumDisplacements per second", g->max_displ, gl + ", Table A-9",
                per_second(v.sums["NumDisplacements"], fps));
    }
  }
  return out;
}

}  // namespace v3c::conformance
