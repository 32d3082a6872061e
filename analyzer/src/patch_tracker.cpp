#include "v3c/analyzer/patch_tracker.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <utility>
#include <variant>

#include "v3c/syntax/v3c/nal_unit_types.hpp"

namespace v3c::analyzer {

uint64_t union_area(const std::vector<PatchRect>& rects, uint64_t width, uint64_t height,
                    size_t limit) {
  // Clipped to the frame; empty ones dropped.
  std::vector<PatchRect> r;
  r.reserve(rects.size());
  for (PatchRect p : rects) {
    if (p.x >= width || p.y >= height) continue;
    p.width = std::min(p.width, width - p.x);
    p.height = std::min(p.height, height - p.y);
    if (p.width && p.height) r.push_back(p);
  }
  if (r.size() > limit) return UINT64_MAX;
  if (r.size() <= 1) return r.empty() ? 0 : r[0].width * r[0].height;
  std::sort(r.begin(), r.end(), [](const PatchRect& a, const PatchRect& b) { return a.x < b.x; });
  std::vector<uint64_t> ys;
  ys.reserve(2 * r.size());
  for (const PatchRect& p : r) {
    ys.push_back(p.y);
    ys.push_back(p.y + p.height);
  }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  uint64_t area = 0;
  for (size_t i = 0; i + 1 < ys.size(); ++i) {
    // The rectangles across this band, in x order: the length of their union.
    uint64_t covered = 0, run_start = 0, run_end = 0;
    bool in_run = false;
    for (const PatchRect& p : r) {
      if (p.y > ys[i] || p.y + p.height < ys[i + 1]) continue;
      if (in_run && p.x <= run_end) {
        run_end = std::max(run_end, p.x + p.width);
        continue;
      }
      if (in_run) covered += run_end - run_start;
      run_start = p.x;
      run_end = p.x + p.width;
      in_run = true;
    }
    if (in_run) covered += run_end - run_start;
    area += covered * (ys[i + 1] - ys[i]);
  }
  return area;
}

namespace {

// The frames kept for reference: the largest decoded atlas frame buffer and the current frame.
constexpr size_t kKeptFrames = 17;

// The lineage of each patch of each tile of a frame the decoder may still refer to.
struct KeptFrame {
  uint64_t decode_index = 0;
  std::vector<std::pair<uint32_t, std::vector<uint64_t>>> tiles;  // (tile id, lineage by patch)

  const std::vector<uint64_t>* tile(uint32_t id) const {
    for (auto it = tiles.rbegin(); it != tiles.rend(); ++it)  // a tile id given twice: the last
      if (it->first == id) return &it->second;
    return nullptr;
  }
};

// A patch's rectangle in frame samples: its placement moved by the tile's offset and clipped to
// the tile; nullopt where the placement or the tile is not known.
std::optional<PatchRect> geometry_rect(const VpccPatch2d& place, const decoder::PatchArea& tile) {
  if (!place.known || place.size_x <= 0 || place.size_y <= 0 || place.pos_x < 0 ||
      place.pos_y < 0 || place.in_auxiliary_video)
    return std::nullopt;
  const auto px = static_cast<uint64_t>(place.pos_x), py = static_cast<uint64_t>(place.pos_y);
  if (px >= tile.width || py >= tile.height) return std::nullopt;
  return PatchRect{tile.x + px, tile.y + py,
                   std::min(static_cast<uint64_t>(place.atlas_size_x()), tile.width - px),
                   std::min(static_cast<uint64_t>(place.atlas_size_y()), tile.height - py)};
}

std::optional<PatchRect> attribute_rect(const decoder::PatchArea& a,
                                        const decoder::PatchArea& tile) {
  if (a.x >= tile.width || a.y >= tile.height || !a.width || !a.height) return std::nullopt;
  return PatchRect{tile.x + a.x, tile.y + a.y, std::min<uint64_t>(a.width, tile.width - a.x),
                   std::min<uint64_t>(a.height, tile.height - a.y)};
}

// The frame's cover, once all its tiles are in.
void close_frame(PatchFrame& f, std::vector<PatchRect>& rects, std::vector<PatchRect>& attribute,
                 PatchFrameRects* keep, std::vector<std::string>& warnings) {
  if (f.covered_area) {
    f.covered_area = union_area(rects, f.frame_width, f.frame_height);
    if (*f.covered_area == UINT64_MAX) {
      warnings.push_back("atlas " + std::to_string(f.atlas_id) + " frame " +
                         std::to_string(f.decode_index) +
                         ": too many patches to compute their cover");
      f.covered_area.reset();
    }
  }
  if (f.attribute_covered_area) {
    f.attribute_covered_area =
        union_area(attribute, f.attribute_frame_width, f.attribute_frame_height);
    if (*f.attribute_covered_area == UINT64_MAX) f.attribute_covered_area.reset();
  }
  if (keep) {
    keep->rects = rects;
    keep->attribute_rects = attribute;
  }
  rects.clear();
  attribute.clear();
}

const char* mode_name(bool vdmc, const decoder::DecodedTile& t, size_t p) {
  if (t.type == SKIP_TILE || t.type == SKIP_TILE_ATTR) return "SKIP_TILE";
  const uint64_t mode = p < t.patch_modes.size() ? t.patch_modes[p] : 99;
  const char* name = vdmc ? vdmc_patch_mode_name(t.type, static_cast<unsigned>(mode))
                          : vpcc_patch_mode_name(t.type, mode);
  return name ? name : "?";
}

}  // namespace

struct PatchTracker::Atlas {
  explicit Atlas(uint32_t id) : decoder(id, {.placement_only = true}) {}
  decoder::AtlasDecoder decoder;
  std::deque<KeptFrame> kept;
  uint32_t cvs = 0;
  bool any = false;
  std::vector<PatchRect> rects, attribute_rects;  // of the frame being added
};

PatchTracker::PatchTracker() : PatchTracker(Options{}) {}
PatchTracker::PatchTracker(Options options)
    : options_(options), frames_(options.paging), lineages_(options.paging) {}
PatchTracker::~PatchTracker() = default;

void PatchTracker::add_unit(const SampleStreamV3cUnit& ssu) {
  const V3cUnit& unit = ssu.unit;
  if (unit.header.vuh_unit_type != V3C_AD) return;
  const uint32_t atlas_id = unit.header.vuh_atlas_id;
  auto& slot = atlases_[atlas_id];
  if (!slot) slot = std::make_unique<Atlas>(atlas_id);
  Atlas& a = *slot;
  for (const NalUnit& n : unit.nal_stream.nal_units) {
    // What the decoder cannot decode it reports, and the frame keeps what it could: stats counts
    // what is there.
    (void)a.decoder.decode(n);
    while (auto f = a.decoder.pop_frame()) add_frame(a, *f);
  }
}

void PatchTracker::add_frame(Atlas& a, const decoder::DecodedAtlasFrame& df) {
  const AtlasSequenceParameterSet* asps = df.asps.get();
  const bool vdmc = asps && asps->asps_vdmc_extension_present_flag;
  if (a.any && restarts_order_count(df.nal_unit_type)) ++a.cvs;
  a.any = true;
  PatchFrame frame;
  frame.atlas_id = df.atlas_id;
  frame.decode_index = df.decode_index;
  frame.cvs = a.cvs;
  frame.order = df.order;
  if (asps) {
    frame.frame_width = asps->asps_frame_width;
    frame.frame_height = asps->asps_frame_height;
  }
  if (!vdmc || !asps->vdmc.asve_displacement_id_present_flag) frame.covered_area = 0;
  const size_t row = frames_.size();
  if (options_.keep_rectangles) rectangles_.emplace_back();

  KeptFrame kept{df.decode_index, {}};
  for (const decoder::DecodedTile& t : df.tiles) {
    if (t.attribute && t.area && asps && !asps->vdmc.asve_attribute_frame_width.empty()) {
      frame.attribute_frame_width = asps->vdmc.asve_attribute_frame_width[0];
      frame.attribute_frame_height = asps->vdmc.asve_attribute_frame_height[0];
      if (!frame.attribute_covered_area) frame.attribute_covered_area = 0;
    }
    std::vector<uint64_t> lineages;
    lineages.reserve(t.patch_count());
    for (size_t p = 0; p < t.patch_count(); ++p) {
      const decoder::PatchOrigin& o = t.origins[p];
      uint64_t lineage = UINT64_MAX;
      if (o.ref_index >= 0) {
        frame.carried_patches++;
        if (o.ref_order >= 0)
          for (const KeptFrame& k : a.kept)
            if (k.decode_index == o.ref_decode_index)
              if (const auto* l = k.tile(t.tile_id);
                  l && static_cast<uint64_t>(o.ref_patch) < l->size())
                lineage = (*l)[static_cast<size_t>(o.ref_patch)];
      } else {
        frame.new_patches++;
      }
      if (lineage == UINT64_MAX) {  // new, or its reference is not known: a lineage starts
        lineage = lineages_.size();
        lineages_.push_back(Lineage{});
      }
      Lineage& lived = lineages_[lineage];
      if (lived.last != row) {
        lived.last = row;
        lived.frames++;
      }
      lineages.push_back(lineage);
      frame.patches++;
      std::optional<PatchRect> rect;
      if (t.area) {
        if (t.attribute) {
          if (p < t.patches.size() && !t.patches[p].attribute.empty())
            rect = attribute_rect(t.patches[p].attribute[0], *t.area);
          if (rect) a.attribute_rects.push_back(*rect);
        } else {
          VpccPatch2d place;
          if (p < t.vpcc_patches.size()) {
            place = t.vpcc_patches[p];
          } else if (p < t.patches.size() && !asps->vdmc.asve_displacement_id_present_flag) {
            const decoder::PatchArea& g = t.patches[p].geometry;
            place = {g.x, g.y, g.width, g.height, 0, true, false};
          }
          rect = geometry_rect(place, *t.area);
          if (rect) a.rects.push_back(*rect);
        }
      }
      if (options_.keep_links) {
        PatchLink link;
        link.atlas_id = df.atlas_id;
        link.decode_index = df.decode_index;
        link.tile_id = t.tile_id;
        link.patch_index = p;
        link.mode = mode_name(vdmc, t, p);
        link.ref_order = o.ref_order;
        link.ref_patch = o.ref_patch;
        link.attribute = t.attribute;
        link.rect = rect;
        links_.push_back(std::move(link));
      }
    }
    kept.tiles.emplace_back(t.tile_id, std::move(lineages));
  }
  a.kept.push_back(std::move(kept));
  if (a.kept.size() > kKeptFrames) a.kept.pop_front();
  close_frame(frame, a.rects, a.attribute_rects,
              options_.keep_rectangles ? &rectangles_[row] : nullptr, warnings_);
  frames_.push_back(frame);
}

void PatchTracker::finish() {
  for (auto& [id, a] : atlases_) {
    a->decoder.flush();
    while (auto f = a->decoder.pop_frame()) add_frame(*a, *f);
  }
}

Lifespans PatchTracker::lifespans() const {
  Lifespans l;
  l.lineages = lineages_.size();
  uint64_t sum = 0;
  for (const Lineage& lineage : lineages_) {
    const uint32_t n = lineage.frames;
    l.histogram[n]++;
    l.longest = std::max<uint64_t>(l.longest, n);
    sum += n;
  }
  l.mean = l.lineages ? static_cast<double>(sum) / static_cast<double>(l.lineages) : 0.0;
  return l;
}

}  // namespace v3c::analyzer
