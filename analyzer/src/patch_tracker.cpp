#include "v3c/analyzer/patch_tracker.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <utility>
#include <variant>

#include "v3c/syntax/atlas/atlas_frames.hpp"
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

// What a tile leaves for the patches of later frames, by patch index.
struct TileRecord {
  struct Carried {
    PatchRect attribute;  // V-DMC attribute tiles
    uint64_t lineage = 0;
    uint32_t lod = 0;
  };
  int64_t order = 0;                    // of its frame
  std::vector<VpccPatch2d> placements;  // geometry (both V-PCC and V-DMC)
  std::vector<Carried> carried;
};

constexpr size_t kMaxTilesTracked = 1u << 16;

// Tile rectangles and the index of each tile id, of one tile layout.
struct TileMap {
  std::vector<TileLayout::Rect> rects;
  std::vector<std::pair<uint32_t, size_t>> index;  // (tile id, rectangle), sorted by id

  void clear() {
    rects.clear();
    index.clear();
  }
  void build(const TileLayout& t, uint64_t width, uint64_t height) {
    clear();
    if (t.tile_count() > kMaxTilesTracked) return;
    rects = t.tile_rects(width, height);
    for (size_t i = 0; i < t.tile_id.size() && i < rects.size(); ++i)
      index.emplace_back(t.tile_id[i], i);
    std::sort(index.begin(), index.end());  // ties by rectangle: the last is the tile's last
  }
  // A tile id given twice (the parser reports it) names its last tile.
  const TileLayout::Rect* find(uint32_t id) const {
    auto it = std::upper_bound(index.begin(), index.end(), id,
                               [](uint32_t v, const auto& entry) { return v < entry.first; });
    if (it == index.begin() || (--it)->first != id) return nullptr;
    return &rects[it->second];
  }
};

// The NAL unit a parameter set was read from. A set re-sent unit after unit (the same payload,
// read with the same emulation prevention) reads the same, and is not copied again.
struct SetSource {
  std::vector<uint8_t> payload;
  bool emulation_prevention = true;

  bool same(const NalUnit& n) const {
    const std::span<const uint8_t> p = n.payload.view();
    return n.emulation_prevention == emulation_prevention &&
           std::equal(payload.begin(), payload.end(), p.begin(), p.end());
  }
  void assign(const NalUnit& n) {
    payload.assign(n.payload.view().begin(), n.payload.view().end());
    emulation_prevention = n.emulation_prevention;
  }
};

struct FrameParameters {
  AtlasFrameParameterSet afps;
  SetSource source;
  TileMap geometry;   // over the ASPS's frame, when it was known
  TileMap attribute;  // V-DMC attribute tiles of attribute 0
  uint32_t asps_id = UINT32_MAX;
  uint64_t asps_serial = 0;  // of the ASPS slot when the AFPS was read: an AFPS reads by its ASPS
};

bool is_attribute_tile(uint32_t t) {
  return t == P_TILE_ATTR || t == I_TILE_ATTR || t == SKIP_TILE_ATTR;
}

}  // namespace

struct PatchTracker::Atlas {
  std::array<std::optional<AtlasSequenceParameterSet>, 16> asps;
  std::array<SetSource, 16> asps_source;
  std::array<uint64_t, 16> asps_serial{};  // a new one each time a different ASPS fills the slot
  uint64_t serials = 0;
  std::array<std::optional<FrameParameters>, 64> afps;
  AtlasFrameList<TileRecord> frames;
  uint64_t last_frame = UINT64_MAX;  // decode index of the current frame
  size_t current = SIZE_MAX;         // its row in frames_
  uint32_t cvs = 0;
  std::vector<PatchRect> rects, attribute_rects;  // of the current frame
  std::vector<const TileRecord*> refs;            // of the current tile
  bool area_unknown = false;
};

PatchTracker::PatchTracker() : PatchTracker(Options{}) {}
PatchTracker::PatchTracker(Options options)
    : options_(options), frames_(options.paging), lineages_(options.paging) {}
PatchTracker::~PatchTracker() = default;

namespace {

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

// The reference a predicted patch names: reference index and patch index in that frame's tile.
struct Reference {
  unsigned ref_index = 0;
  int64_t patch = -1;
};

}  // namespace

void PatchTracker::add_unit(const SampleStreamV3cUnit& ssu) {
  const V3cUnit& unit = ssu.unit;
  if (unit.header.vuh_unit_type != V3C_AD) return;
  const uint32_t atlas_id = unit.header.vuh_atlas_id;
  auto& slot = atlases_[atlas_id];
  if (!slot) slot = std::make_unique<Atlas>();
  Atlas& a = *slot;

  for (const NalUnit& n : unit.nal_stream.nal_units) {
    // A NAL unit whose RBSP failed to parse holds its structure only up to the failure, values
    // out of range included (a parameter set's field the check stopped at): it is left out.
    if (!n.rbsp_parsed || !n.status.ok()) continue;
    const unsigned nal_type = n.header.nal_unit_type;
    if (const auto* sps = std::get_if<AtlasSequenceParameterSet>(&n.structure)) {
      const uint32_t id = sps->asps_atlas_sequence_parameter_set_id;
      if (id >= a.asps.size() || (a.asps[id] && a.asps_source[id].same(n))) continue;
      a.asps[id] = *sps;
      a.asps_source[id].assign(n);
      a.asps_serial[id] = ++a.serials;
      continue;
    }
    if (const auto* fps = std::get_if<AtlasFrameParameterSet>(&n.structure)) {
      if (fps->afps_atlas_frame_parameter_set_id >= a.afps.size()) continue;
      // Made again in place: an AFPS re-sent unit after unit reuses the memory of the last, and
      // one re-sent unchanged under the same ASPS is kept as it is.
      std::optional<FrameParameters>& slot_p = a.afps[fps->afps_atlas_frame_parameter_set_id];
      const uint32_t asps_id = fps->afps_atlas_sequence_parameter_set_id;
      const uint64_t asps_serial = asps_id < a.asps.size() ? a.asps_serial[asps_id] : 0;
      if (slot_p && slot_p->asps_serial == asps_serial && slot_p->source.same(n)) continue;
      FrameParameters& p = slot_p ? *slot_p : slot_p.emplace();
      p.afps = *fps;
      p.source.assign(n);
      p.asps_id = asps_id;
      p.asps_serial = asps_serial;
      p.geometry.clear();
      p.attribute.clear();
      if (p.asps_id < a.asps.size() && a.asps[p.asps_id]) {
        const AtlasSequenceParameterSet& s = *a.asps[p.asps_id];
        p.geometry.build(fps->tiles, s.asps_frame_width, s.asps_frame_height);
        if (!fps->vdmc.attribute_tiles.empty() && !s.vdmc.asve_attribute_frame_width.empty())
          p.attribute.build(fps->vdmc.attribute_tiles[0], s.vdmc.asve_attribute_frame_width[0],
                            s.vdmc.asve_attribute_frame_height[0]);
      }
      continue;
    }
    const auto* layer = std::get_if<AtlasTileLayer>(&n.structure);
    if (!layer) continue;
    const AtlasTileHeader& ath = layer->header;
    if (ath.ath_atlas_frame_parameter_set_id >= a.afps.size() ||
        !a.afps[ath.ath_atlas_frame_parameter_set_id])
      continue;
    const FrameParameters& fp = *a.afps[ath.ath_atlas_frame_parameter_set_id];
    if (fp.asps_id >= a.asps.size() || !a.asps[fp.asps_id]) continue;
    const AtlasSequenceParameterSet& asps = *a.asps[fp.asps_id];
    const bool vdmc = asps.asps_vdmc_extension_present_flag;

    // A new atlas frame: close the one before.
    const uint64_t f = a.frames.frame_of(ath, nal_type, asps);
    if (f != a.last_frame) {
      if (a.current != SIZE_MAX) close_current(a);
      const bool restart = a.last_frame != UINT64_MAX && restarts_order_count(nal_type);
      if (restart) ++a.cvs;
      PatchFrame pf;
      pf.atlas_id = atlas_id;
      pf.decode_index = f;
      pf.cvs = a.cvs;
      pf.order = a.frames.current_order();
      pf.frame_width = asps.asps_frame_width;
      pf.frame_height = asps.asps_frame_height;
      if (!vdmc || !asps.vdmc.asve_displacement_id_present_flag) pf.covered_area = 0;
      a.current = frames_.size();
      a.last_frame = f;
      frames_.push_back(pf);
      if (options_.keep_rectangles) rectangles_.emplace_back();
    }
    PatchFrame& frame = frames_[a.current];

    const bool attribute_tile = is_attribute_tile(ath.ath_type);
    const TileLayout::Rect* tile_rect =
        attribute_tile ? fp.attribute.find(ath.ath_id) : fp.geometry.find(ath.ath_id);
    if (attribute_tile && tile_rect && !asps.vdmc.asve_attribute_frame_width.empty()) {
      frame.attribute_frame_width = asps.vdmc.asve_attribute_frame_width[0];
      frame.attribute_frame_height = asps.vdmc.asve_attribute_frame_height[0];
      if (!frame.attribute_covered_area) frame.attribute_covered_area = 0;
    }
    // The co-located tiles of the reference frames, found when the tile first needs them (the
    // tiles of intra frames never do).
    bool refs_found = false;
    auto refs = [&]() -> const std::vector<const TileRecord*>& {
      if (!refs_found) a.frames.references(ath, asps, a.refs);
      refs_found = true;
      return a.refs;
    };
    auto ref_record = [&](unsigned ref_index) -> const TileRecord* {
      return ref_index < refs().size() ? a.refs[ref_index] : nullptr;
    };

    TileRecord rec;
    rec.order = frame.order;
    {
      const TileRecord* first = ath.is_skip() ? ref_record(0) : nullptr;
      const size_t patches = ath.is_skip() ? (first ? first->carried.size() : 0)
                             : vdmc        ? layer->data.vdmc.size()
                                           : layer->data.vpcc.size();
      rec.placements.reserve(patches);
      rec.carried.reserve(patches);
    }
    // Adds patch p of the tile: its placement, and its lineage (new, or the reference's).
    auto add_patch = [&](const VpccPatch2d& place, std::optional<Reference> ref, uint32_t lod,
                         const char* mode, const PatchRect* attribute_rect) {
      uint64_t lineage = UINT64_MAX;
      int64_t ref_order = -1;
      if (ref) {
        const TileRecord* r = ref_record(ref->ref_index);
        if (r && ref->patch >= 0 && static_cast<uint64_t>(ref->patch) < r->carried.size()) {
          lineage = r->carried[static_cast<size_t>(ref->patch)].lineage;
          ref_order = r->order;
        }
        frame.carried_patches++;
      } else {
        frame.new_patches++;
      }
      if (lineage == UINT64_MAX) {  // new, or its reference is not known: a lineage starts
        lineage = lineages_.size();
        lineages_.push_back(Lineage{});
      }
      Lineage& lived = lineages_[lineage];
      if (lived.last != a.current) {
        lived.last = a.current;
        lived.frames++;
      }
      frame.patches++;
      // In frame samples: moved by the tile's offset, clipped to the tile.
      std::optional<PatchRect> in_frame;
      if (place.known && tile_rect && place.size_x > 0 && place.size_y > 0 && place.pos_x >= 0 &&
          place.pos_y >= 0 && !place.in_auxiliary_video) {
        const auto px = static_cast<uint64_t>(place.pos_x), py = static_cast<uint64_t>(place.pos_y);
        if (px < tile_rect->width && py < tile_rect->height) {
          in_frame = PatchRect{
              tile_rect->x + px, tile_rect->y + py,
              std::min(static_cast<uint64_t>(place.atlas_size_x()), tile_rect->width - px),
              std::min(static_cast<uint64_t>(place.atlas_size_y()), tile_rect->height - py)};
          a.rects.push_back(*in_frame);
        }
      }
      if (attribute_rect && tile_rect) {
        PatchRect r = *attribute_rect;
        if (r.x < tile_rect->width && r.y < tile_rect->height && r.width && r.height) {
          r.width = std::min(r.width, tile_rect->width - r.x);
          r.height = std::min(r.height, tile_rect->height - r.y);
          r.x += tile_rect->x;
          r.y += tile_rect->y;
          in_frame = r;
          a.attribute_rects.push_back(r);
        }
      }
      rec.placements.push_back(place);
      rec.carried.push_back({attribute_rect ? *attribute_rect : PatchRect{}, lineage, lod});
      if (options_.keep_links) {
        PatchLink link;
        link.atlas_id = atlas_id;
        link.decode_index = f;
        link.tile_id = ath.ath_id;
        link.patch_index = rec.carried.size() - 1;
        link.mode = mode;
        link.ref_order = ref_order;
        link.ref_patch = ref ? ref->patch : -1;
        link.attribute = attribute_tile;
        link.rect = in_frame;
        links_.push_back(std::move(link));
      }
    };

    if (ath.is_skip()) {
      // A skip tile repeats the patches of its first reference frame's co-located tile.
      if (const TileRecord* r = ref_record(0)) {
        for (size_t p = 0; p < r->carried.size(); ++p)
          add_patch(r->placements[p], Reference{0, static_cast<int64_t>(p)}, r->carried[p].lod,
                    "SKIP_TILE", attribute_tile ? &r->carried[p].attribute : nullptr);
      }
    } else if (!vdmc) {
      const AtlasTileContext ctx{asps, fp.afps, ath, nal_type};
      VpccTileState state;
      state.record = false;
      if (ath.ath_type != I_TILE)  // the patches of an intra tile predict from none
        for (const TileRecord* r : refs()) state.references.push_back(r ? &r->placements : nullptr);
      const auto& modes = layer->data.atdu_patch_mode;
      for (size_t p = 0; p < layer->data.vpcc.size(); ++p) {
        const VpccPatch& patch = layer->data.vpcc[p];
        std::optional<Reference> ref;
        if (const auto* ipdu = std::get_if<InterPatchDataUnit>(&patch))
          ref = Reference{ipdu->ipdu_ref_index, state.pred_patch_idx + ipdu->ipdu_patch_index};
        else if (const auto* mpdu = std::get_if<MergePatchDataUnit>(&patch))
          ref = Reference{mpdu->mpdu_ref_index, static_cast<int64_t>(p)};
        else if (std::holds_alternative<SkipPatchDataUnit>(patch))
          ref = Reference{0, static_cast<int64_t>(p)};
        const VpccPatch2d place = vpcc_derive_patch_2d(state, patch, static_cast<unsigned>(p), ctx);
        const char* mode = vpcc_patch_mode_name(ath.ath_type, p < modes.size() ? modes[p] : 99);
        add_patch(place, ref, 0, mode ? mode : "?", nullptr);
      }
    } else {
      // V-DMC: the test model's atlas decoder. Positions count in patch packing blocks;
      // geometry sizes in blocks too, attribute sizes in the patch size quantizer's units.
      const int64_t block = int64_t{1} << asps.asps_log2_patch_packing_block_size;
      const int64_t qx = asps.asps_patch_size_quantizer_present_flag
                             ? int64_t{1} << ath.ath_patch_size_x_info_quantizer
                             : block;
      const int64_t qy = asps.asps_patch_size_quantizer_present_flag
                             ? int64_t{1} << ath.ath_patch_size_y_info_quantizer
                             : block;
      const bool coded_area = !asps.vdmc.asve_displacement_id_present_flag;
      const bool subtexture = !asps.vdmc.asve_attribute_subtexture_enabled_flag.empty() &&
                              asps.vdmc.asve_attribute_subtexture_enabled_flag[0];
      int64_t predictor = 0;
      const auto& modes = layer->data.atdu_patch_mode;
      auto reference = [&](unsigned ref_index, int64_t patch, VpccPatch2d& place, uint32_t& lod,
                           PatchRect& attr) {
        const TileRecord* r = ref_record(ref_index);
        if (!r || patch < 0 || static_cast<uint64_t>(patch) >= r->placements.size()) return;
        place = r->placements[static_cast<size_t>(patch)];
        lod = r->carried[static_cast<size_t>(patch)].lod;
        attr = r->carried[static_cast<size_t>(patch)].attribute;
      };
      for (size_t p = 0; p < layer->data.vdmc.size(); ++p) {
        const VdmcPatch& patch = layer->data.vdmc[p];
        VpccPatch2d place;
        uint32_t lod = 0;
        PatchRect attr;
        std::optional<Reference> ref;
        if (const auto* mdu = std::get_if<MeshPatchDataUnit>(&patch)) {
          lod = mdu->mdu_lod_idx;
          if (attribute_tile) {
            if (subtexture)
              attr = {
                  uint64_t{mdu->mdu_attributes_2d_pos_x} * static_cast<uint64_t>(block),
                  uint64_t{mdu->mdu_attributes_2d_pos_y} * static_cast<uint64_t>(block),
                  (uint64_t{mdu->mdu_attributes_2d_size_x_minus1} + 1) * static_cast<uint64_t>(qx),
                  (uint64_t{mdu->mdu_attributes_2d_size_y_minus1} + 1) * static_cast<uint64_t>(qy)};
            else if (tile_rect)
              attr = {0, 0, tile_rect->width, tile_rect->height};
          } else if (coded_area) {
            place.pos_x = int64_t{mdu->mdu_geometry_2d_pos_x} * block;
            place.pos_y = int64_t{mdu->mdu_geometry_2d_pos_y} * block;
            place.size_x = (int64_t{mdu->mdu_geometry_2d_size_x_minus1} + 1) * block;
            place.size_y = (int64_t{mdu->mdu_geometry_2d_size_y_minus1} + 1) * block;
            place.known = true;
          }
        } else if (const auto* imdu = std::get_if<InterMeshPatchDataUnit>(&patch)) {
          ref = Reference{imdu->imdu_ref_index, predictor + imdu->imdu_patch_index};
          predictor = ref->patch + 1;
          reference(ref->ref_index, ref->patch, place, lod, attr);
          lod = imdu->imdu_lod_idx;
          if (place.known && coded_area) {
            place.pos_x += int64_t{imdu->imdu_2d_delta_pos_x} * block;
            place.pos_y += int64_t{imdu->imdu_2d_delta_pos_y} * block;
            place.size_x += int64_t{imdu->imdu_2d_delta_size_x} * block;
            place.size_y += int64_t{imdu->imdu_2d_delta_size_y} * block;
          }
        } else if (const auto* mmdu = std::get_if<MergeMeshPatchDataUnit>(&patch)) {
          ref = Reference{mmdu->mmdu_ref_index, predictor++};
          reference(ref->ref_index, ref->patch, place, lod, attr);
        } else if (std::holds_alternative<SkipMeshPatchDataUnit>(patch)) {
          ref = Reference{0, predictor++};
          reference(0, ref->patch, place, lod, attr);
        }
        const char* mode = vdmc_patch_mode_name(ath.ath_type, p < modes.size() ? modes[p] : 99);
        add_patch(place, ref, lod, mode ? mode : "?", attribute_tile ? &attr : nullptr);
      }
    }
    a.frames.record(ath.ath_id, std::move(rec));
  }
}

void PatchTracker::close_current(Atlas& a) {
  close_frame(frames_[a.current], a.rects, a.attribute_rects,
              options_.keep_rectangles ? &rectangles_[a.current] : nullptr, warnings_);
}

void PatchTracker::finish() {
  for (auto& [id, a] : atlases_) {
    if (a->current == SIZE_MAX) continue;
    close_current(*a);
    a->current = SIZE_MAX;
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
