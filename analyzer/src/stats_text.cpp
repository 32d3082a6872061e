// The text form of `v3c stats`: totals, then the tables, largest first.
#include <fmt/format.h>

#include <optional>
#include <string>

#include "v3c/analyzer/stats_output.hpp"

namespace v3c::analyzer {
namespace {

// Hands the text made so far on once it is long, so that it stays short.
void put_when_full(std::string& text, const TextOut& put) {
  if (text.size() < (size_t{1} << 16)) return;
  put(text);
  text.clear();
}

std::string percent(uint64_t part, uint64_t whole) {
  return whole ? fmt::format("{:.2f}%", 100.0 * double(part) / double(whole)) : "-";
}

}  // namespace

std::string stats_text(const BitAllocation& a, const std::string& file_name) {
  std::string text;
  stats_text(a, file_name, [&](std::string_view piece) { text += piece; });
  return text;
}

void stats_text(const BitAllocation& a, const std::string& file_name, const TextOut& put) {
  const uint64_t total = a.total_bits();
  std::string out = fmt::format("{}: {} bytes, {} bits\n\n", file_name, a.file_bytes(), total);
  out += fmt::format("{:<10} {:>6} {:>12} {:>8} {:>10} {:>10} {:>12}\n", "unit type", "units",
                     "bits", "share", "size bits", "header", "payload");
  for (const auto& [code, v] : a.by_unit_type())
    out += fmt::format("{:<10} {:>6} {:>12} {:>8} {:>10} {:>10} {:>12}\n", v.name, v.units,
                       v.split.bits(), percent(v.split.bits(), total), v.split.size_field_bits,
                       v.split.header_bits, v.split.payload_bits);
  out += fmt::format("{:<10} {:>6} {:>12}\n\n", "(stream)", "", a.sample_stream_header_bits());

  out += fmt::format("{:<10} {:<22} {:>6} {:>12} {:>8} {:>8}\n", "unit type", "NAL unit type",
                     "count", "bits", "share", "EPB");
  for (const NalTypeStats& n : a.by_nal_unit_type())
    out += fmt::format("{:<10} {:<22} {:>6} {:>12} {:>8} {:>8}\n", n.unit_type, n.nal_unit_type,
                       n.count, n.split.bits(), percent(n.split.bits(), total),
                       n.emulation_prevention_bits / 8);

  const auto present = a.components_present();
  if (!a.frames().empty()) {
    out += fmt::format("\n{:>6}", "frame");
    for (size_t c = 0; c < kComponents; ++c)
      if (present[c]) out += fmt::format(" {:>16}", to_string(static_cast<Component>(c)));
    const bool atlas = present[static_cast<size_t>(Component::atlas)];
    const bool base_mesh = present[static_cast<size_t>(Component::base_mesh)];
    out += fmt::format(" {:>12}", "total");
    if (atlas)
      out += fmt::format(" {:>8} {:>5} {:>7} {:>9}", "patches", "new", "carried", "occupancy");
    if (base_mesh) out += fmt::format(" {:>9} {:>9} {:>9}", "submeshes", "triangles", "vertices");
    out += "\n";
    for (const FrameStats& f : a.frames()) {
      out += fmt::format("{:>6}", f.frame);
      for (size_t c = 0; c < kComponents; ++c)
        if (present[c]) out += fmt::format(" {:>16}", f.bits[c]);
      out += fmt::format(" {:>12}", f.total());
      if (atlas) {
        const bool known = f.covered_area && f.frame_area && *f.frame_area;
        out += fmt::format(" {:>8} {:>5} {:>7} {:>9}", f.patches, f.new_patches, f.carried_patches,
                           known ? percent(*f.covered_area, *f.frame_area) : "-");
      }
      if (base_mesh) {
        // The counts of the submeshes (inter and skip ones: their last intra layer's); "-"
        // where one is not known (Draco).
        const bool counted = f.mesh.submeshes == f.submeshes && f.submeshes > 0;
        out += fmt::format(" {:>9} {:>9} {:>9}", f.submeshes,
                           counted ? std::to_string(f.mesh.triangles) : "-",
                           counted ? std::to_string(f.mesh.vertices) : "-");
      }
      out += "\n";
      put_when_full(out, put);
    }
  }
  out += fmt::format("\n{} frames; {} bits in no frame (stream and unit headers, VPS)\n",
                     a.frames().size(), a.non_frame_bits());
  // The groups when there are several, or one of an atlas.
  std::optional<GroupStats> first_group;
  bool several = false;
  auto print = [&](const GroupStats& g) {
    out += fmt::format("group of frames {}..{}: {} bits\n", g.first_frame,
                       g.first_frame + g.frames - 1, g.total());
    put_when_full(out, put);
  };
  a.for_each_group([&](const GroupStats& g) {
    if (!first_group) {
      first_group = g;
      return;
    }
    if (!several) print(*first_group);
    several = true;
    print(g);
  });
  if (first_group && !several && present[static_cast<size_t>(Component::atlas)])
    print(*first_group);
  if (present[static_cast<size_t>(Component::atlas)]) {
    const Lifespans l = a.patch_tracker().lifespans();
    out += fmt::format("patch lineages: {}, mean lifespan {:.2f} frames, longest {}\n", l.lineages,
                       l.mean, l.longest);
  }
  for (const LodStats& l : a.lods())
    out += fmt::format("atlas {} LoD {}: {} patches, {} bits\n", l.atlas_id,
                       l.lod >= 0 ? std::to_string(l.lod) : std::string("inherited"), l.patches,
                       l.bits);
  for (const std::string& w : a.warnings()) out += "warning: " + w + "\n";
  put(out);
}

}  // namespace v3c::analyzer
