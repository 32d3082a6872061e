// The JSON and CSV forms of `v3c stats` (docs/json-schema.md); the text form is in stats_text.cpp.
#include "v3c/analyzer/stats_output.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <string_view>

#include "v3c/syntax/v3c/names.hpp"

namespace v3c::analyzer {
namespace {

using Json = nlohmann::ordered_json;

Json optional_number(const std::optional<uint32_t>& v) { return v ? Json(*v) : Json(nullptr); }

// A share of a frame's area, or null where it is not known.
Json occupancy(const std::optional<uint64_t>& covered, const std::optional<uint64_t>& area) {
  if (!covered || !area || *area == 0) return nullptr;
  return static_cast<double>(*covered) / static_cast<double>(*area);
}

Json split_json(uint64_t count_value, const char* count_key, const BitSplit& s) {
  Json j;
  j[count_key] = count_value;
  j["bits"] = s.bits();
  j["size_field_bits"] = s.size_field_bits;
  j["header_bits"] = s.header_bits;
  j["payload_bits"] = s.payload_bits;
  return j;
}

// A node's children largest first, so that the roll-up reads top-down.
std::vector<const BitNode*> sorted_children(const BitNode& n) {
  std::vector<const BitNode*> sorted;
  for (const auto& c : n.children) sorted.push_back(c.get());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const BitNode* a, const BitNode* b) { return a->bits > b->bits; });
  return sorted;
}

Json tree_json(const BitNode& n) {
  Json j;
  j["name"] = n.name;
  j["kind"] = to_string(n.kind);
  j["count"] = n.count;
  j["bits"] = n.bits;
  if (!n.children.empty()) {
    Json children = Json::array();
    for (const BitNode* c : sorted_children(n)) children.push_back(tree_json(*c));
    j["children"] = std::move(children);
  }
  return j;
}

Json unit_row(const UnitStats& u) {
  Json ju;
  ju["index"] = u.index;
  ju["type"] = u.type_known ? unit_type_name(u.type) : std::string();
  ju["atlas_id"] = optional_number(u.atlas_id);
  ju["attribute_index"] = optional_number(u.attribute_index);
  ju["map_index"] = optional_number(u.map_index);
  ju["byte_offset"] = u.byte_offset;
  ju["bits"] = u.split.bits();
  ju["size_field_bits"] = u.split.size_field_bits;
  ju["header_bits"] = u.split.header_bits;
  ju["payload_bits"] = u.split.payload_bits;
  ju["nal_units"] = u.nal_units;
  return ju;
}

Json components_json(const std::array<uint64_t, kComponents>& bits,
                     const std::array<bool, kComponents>& present) {
  Json jc = Json::object();
  for (size_t c = 0; c < kComponents; ++c)
    if (present[c]) jc[to_string(static_cast<Component>(c))] = bits[c];
  return jc;
}

Json frame_row(const FrameStats& f, const std::array<bool, kComponents>& present) {
  Json jf;
  jf["frame"] = f.frame;
  jf["bits"] = f.total();
  jf["components"] = components_json(f.bits, present);
  jf["random_access"] = f.random_access;
  if (present[static_cast<size_t>(Component::atlas)]) {
    jf["patches"] = f.patches;
    jf["new_patches"] = f.new_patches;
    jf["carried_patches"] = f.carried_patches;
    jf["occupancy"] = occupancy(f.covered_area, f.frame_area);
    if (f.attribute_frame_area)
      jf["texture_occupancy"] = occupancy(f.attribute_covered_area, f.attribute_frame_area);
  }
  if (present[static_cast<size_t>(Component::base_mesh)]) {
    jf["submeshes"] = f.submeshes;
    jf["intra_mesh"] = {{"submeshes", f.intra_mesh.submeshes},
                        {"triangles", f.intra_mesh.triangles},
                        {"vertices", f.intra_mesh.vertices}};
    jf["mesh"] = {{"submeshes", f.mesh.submeshes},
                  {"triangles", f.mesh.triangles},
                  {"vertices", f.mesh.vertices}};
  }
  return jf;
}

Json coherence_json(const BitAllocation& a) {
  const Lifespans l = a.patch_tracker().lifespans();
  Json j;
  j["lineages"] = l.lineages;
  j["mean_lifespan"] = l.mean;
  j["longest_lifespan"] = l.longest;
  Json histogram = Json::array();
  for (const auto& [frames, count] : l.histogram)
    histogram.push_back({{"frames", frames}, {"lineages", count}});
  j["lifespans"] = std::move(histogram);
  return j;
}

Json picture_row(const PictureStats& p) {
  Json jp;
  jp["unit"] = p.unit;
  const char* type_name = names::v3c_unit_type(p.unit_type);
  jp["type"] = type_name ? type_name : std::to_string(p.unit_type);
  jp["atlas_id"] = optional_number(p.atlas_id);
  jp["attribute_index"] = optional_number(p.attribute_index);
  jp["map_index"] = optional_number(p.map_index);
  jp["decode_index"] = p.picture.decode_index;
  jp["output_index"] = p.picture.output_index;
  jp["poc"] = p.picture.poc;
  const char* nal_name = names::hevc_nal_unit_type(p.picture.nal_unit_type);
  jp["nal_unit_type"] = nal_name ? nal_name : std::to_string(p.picture.nal_unit_type);
  jp["slice_type"] = std::string(1, p.picture.slice_type);
  jp["frame"] = p.frame;
  jp["nal_units"] = p.picture.nal_count;
  jp["bits"] = p.picture.bits;
  return jp;
}

Json group_row(const GroupStats& g, const std::array<bool, kComponents>& present) {
  return {{"first_frame", g.first_frame},
          {"frames", g.frames},
          {"bits", g.total()},
          {"components", components_json(g.bits, present)}};
}

Json nal_row(const NalTypeStats& n) {
  Json jn;
  jn["unit_type"] = n.unit_type;
  jn["nal_unit_type"] = n.nal_unit_type;
  jn["count"] = n.count;
  jn["bits"] = n.split.bits();
  jn["size_field_bits"] = n.split.size_field_bits;
  jn["header_bits"] = n.split.header_bits;
  jn["payload_bits"] = n.split.payload_bits;
  jn["emulation_prevention_bits"] = n.emulation_prevention_bits;
  jn["trailing_bits"] = n.trailing_bits;
  return jn;
}

Json lod_row(const LodStats& l) {
  return {{"atlas_id", l.atlas_id},
          {"lod", l.lod >= 0 ? Json(l.lod) : Json("inherited")},
          {"patches", l.patches},
          {"bits", l.bits}};
}

Json patch_mode_row(const PatchModeStats& m) {
  return {{"atlas_id", m.atlas_id}, {"mode", m.mode}, {"count", m.count}, {"bits", m.bits}};
}

Json tile_row(const TileStats& t) {
  return {{"atlas_id", t.atlas_id}, {"tile_id", t.tile_id}, {"frames", t.layers}, {"bits", t.bits}};
}

Json submesh_row(const SubmeshStats& s) {
  Json types = {{"I", 0}, {"P", 0}, {"SKIP", 0}};
  for (const auto& [t, n] : s.types) types[t] = n;
  return {{"atlas_id", s.atlas_id},
          {"submesh_id", s.submesh_id},
          {"layers", s.layers},
          {"bits", s.bits},
          {"types", std::move(types)}};
}

// The roll-up as rows, one a node with its path, in the order of the JSON tree.
void tree_rows(const BitNode& n, const std::string& parent,
               const std::function<void(const Json&)>& put) {
  const std::string path = parent.empty() ? n.name : parent + "/" + n.name;
  put(Json{{"path", path}, {"kind", to_string(n.kind)}, {"count", n.count}, {"bits", n.bits}});
  for (const BitNode* c : sorted_children(n)) tree_rows(*c, path, put);
}

}  // namespace

nlohmann::ordered_json stats_json(const BitAllocation& a, const std::string& file_name,
                                  bool with_rows) {
  Json j;
  j["schema_version"] = kStatsSchemaVersion;
  j["file"] = {{"name", file_name}, {"size", a.file_bytes()}};
  j["total_bits"] = a.total_bits();
  j["unparsed_bits"] =
      8 * a.file_bytes() > a.total_bits() ? 8 * a.file_bytes() - a.total_bits() : 0;
  j["sample_stream_header_bits"] = a.sample_stream_header_bits();
  const ParseOutcome& parse = a.parse_outcome();
  j["parse"] = {{"complete", parse.complete},
                {"failed_units", parse.failed_units},
                {"errors", parse.errors},
                {"warnings", parse.warnings},
                {"infos", parse.infos}};
  Json by_type = Json::object();
  for (const auto& [code, v] : a.by_unit_type())
    by_type[v.name] = split_json(v.units, "units", v.split);
  j["by_unit_type"] = std::move(by_type);

  Json units = Json::array();
  if (with_rows)
    for (const UnitStats& u : a.units()) units.push_back(unit_row(u));
  j["units"] = std::move(units);

  Json nals = Json::array();
  for (const NalTypeStats& n : a.by_nal_unit_type()) nals.push_back(nal_row(n));
  j["by_nal_unit_type"] = std::move(nals);
  j["tree"] = tree_json(a.tree());

  const auto present = a.components_present();
  Json components = Json::array();
  for (size_t c = 0; c < kComponents; ++c)
    if (present[c]) components.push_back(to_string(static_cast<Component>(c)));
  j["components"] = std::move(components);
  Json frames = Json::array();
  if (with_rows)
    for (const FrameStats& f : a.frames()) frames.push_back(frame_row(f, present));
  j["frames"] = std::move(frames);
  j["non_frame_bits"] = a.non_frame_bits();
  Json groups = Json::array();
  if (with_rows)
    a.for_each_group([&](const GroupStats& g) { groups.push_back(group_row(g, present)); });
  j["groups"] = std::move(groups);
  if (present[static_cast<size_t>(Component::atlas)]) j["patch_coherence"] = coherence_json(a);
  Json lods = Json::array();
  for (const LodStats& l : a.lods()) lods.push_back(lod_row(l));
  j["lods"] = std::move(lods);

  Json pictures = Json::array();
  if (with_rows)
    for (const PictureStats& p : a.pictures()) pictures.push_back(picture_row(p));
  j["pictures"] = std::move(pictures);

  Json modes = Json::array();
  for (const PatchModeStats& m : a.patch_modes()) modes.push_back(patch_mode_row(m));
  j["patch_modes"] = std::move(modes);
  Json tiles = Json::array();
  for (const TileStats& t : a.tiles()) tiles.push_back(tile_row(t));
  j["tiles"] = std::move(tiles);
  Json submeshes = Json::array();
  for (const SubmeshStats& s : a.submeshes()) submeshes.push_back(submesh_row(s));
  j["submeshes"] = std::move(submeshes);
  if (!a.warnings().empty()) j["warnings"] = a.warnings();
  return j;
}

bool write_stats_json(const BitAllocation& a, const std::string& file_name, std::FILE* out,
                      bool compact) {
  const Json head = stats_json(a, file_name, false);
  const auto present = a.components_present();
  const char* nl = compact ? "" : "\n";
  const char* indent = compact ? "" : "  ";
  std::string text = "{";
  text += nl;
  bool first = true;
  auto flush = [&] {
    const bool ok = std::fwrite(text.data(), 1, text.size(), out) == text.size();
    text.clear();
    return ok;
  };
  bool ok = true;
  for (const auto& [key, value] : head.items()) {
    if (!first) text += std::string(",") + nl;
    first = false;
    text += indent + Json(key).dump() + (compact ? ":" : ": ");
    // The per-unit, per-frame, per-group and per-picture arrays are written row by row.
    using Put = std::function<void(const Json&)>;
    std::function<void(const Put&)> rows;
    if (key == "units") {
      rows = [&](const Put& put) {
        for (const UnitStats& u : a.units()) put(unit_row(u));
      };
    } else if (key == "frames") {
      rows = [&](const Put& put) {
        for (const FrameStats& f : a.frames()) put(frame_row(f, present));
      };
    } else if (key == "groups") {
      rows = [&](const Put& put) {
        a.for_each_group([&](const GroupStats& g) { put(group_row(g, present)); });
      };
    } else if (key == "pictures") {
      rows = [&](const Put& put) {
        for (const PictureStats& p : a.pictures()) put(picture_row(p));
      };
    }
    if (!rows) {
      // Indented by one level more, in one pass (inserting at each line break was quadratic
      // in the size of the value: the tree of a 64 KB fuzzed stream dumps to 0.4 MB).
      for (const char c : value.dump(compact ? -1 : 2)) {
        text += c;
        if (c == '\n') text += indent;
      }
      continue;
    }
    text += "[";
    size_t count = 0;
    rows([&](const Json& row) {
      text += (count++ ? std::string(",") : std::string()) + nl + indent + indent + row.dump();
      if (text.size() > (1u << 16)) ok = flush() && ok;
    });
    text += count ? std::string(nl) + indent + "]" : "]";
  }
  text += nl;
  text += "}\n";
  return flush() && ok;
}

const std::vector<std::string>& stats_table_names() {
  static const std::vector<std::string> names = {
      "frame_components", "by_unit_type", "units",    "by_nal_unit_type", "tree",  "frames",
      "groups",           "lods",         "pictures", "patch_modes",      "tiles", "submeshes"};
  return names;
}

bool stats_rows(const BitAllocation& a, std::string_view table,
                const std::function<void(const Json&)>& put) {
  const auto present = a.components_present();
  if (table == "units") {
    for (const UnitStats& u : a.units()) put(unit_row(u));
  } else if (table == "frames") {
    for (const FrameStats& f : a.frames()) put(frame_row(f, present));
  } else if (table == "groups") {
    a.for_each_group([&](const GroupStats& g) { put(group_row(g, present)); });
  } else if (table == "pictures") {
    for (const PictureStats& p : a.pictures()) put(picture_row(p));
  } else if (table == "frame_components") {
    for (const FrameStats& f : a.frames())
      for (size_t c = 0; c < kComponents; ++c)
        if (present[c])
          put(Json{{"frame", f.frame},
                   {"component", to_string(static_cast<Component>(c))},
                   {"bits", f.bits[c]}});
  } else if (table == "tree") {
    tree_rows(a.tree(), "", put);
  } else if (table == "by_unit_type") {
    for (const auto& [code, v] : a.by_unit_type()) {
      Json row{{"unit_type", v.name}};
      const Json split = split_json(v.units, "units", v.split);
      for (const auto& [k, x] : split.items()) row[k] = x;
      put(row);
    }
  } else if (table == "by_nal_unit_type") {
    for (const NalTypeStats& n : a.by_nal_unit_type()) put(nal_row(n));
  } else if (table == "lods") {
    for (const LodStats& l : a.lods()) put(lod_row(l));
  } else if (table == "patch_modes") {
    for (const PatchModeStats& m : a.patch_modes()) put(patch_mode_row(m));
  } else if (table == "tiles") {
    for (const TileStats& t : a.tiles()) put(tile_row(t));
  } else if (table == "submeshes") {
    for (const SubmeshStats& s : a.submeshes()) put(submesh_row(s));
  } else {
    return false;
  }
  return true;
}

void stats_csv(const BitAllocation& a, const TextOut& put) {
  if (a.frames().empty()) {
    put("frame,component,bits\n");  // the columns still named when there is no row
    return;
  }
  (void)stats_csv_table(a, "frame_components", put);
}

std::string stats_csv(const BitAllocation& a) {
  std::string text;
  stats_csv(a, [&](std::string_view piece) { text += piece; });
  return text;
}

}  // namespace v3c::analyzer
