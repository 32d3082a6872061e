// The frames, pictures, groups and tables of the bit allocation, made of what the events left
// (bit_allocation.hpp).
#include <algorithm>
#include <functional>
#include <optional>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "bit_allocation_state.hpp"
#include "v3c/analyzer/output_order.hpp"
#include "v3c/syntax/video/hevc_nal_unit_types.hpp"

namespace v3c::analyzer {

using detail::CodedFrame;
using detail::Track;
using detail::TrackKey;

void BitAllocation::unit_done(const SampleStreamV3cUnit& ssu, const V3cParameterSet* vps,
                              const Limits& limits) {
  State& s = *s_;
  if (ssu.unit.header.vuh_unit_type == V3C_AD) patches_.add_unit(ssu);
  if (units_.empty()) return;
  const UnitStats& u = units_.back();
  const auto component = component_of(u.type);
  if (!component || !is_video_unit(u.type)) return;

  Track& t = s.track_at(TrackKey{u.type, u.atlas_id.value_or(0), u.attribute_index.value_or(0),
                                 u.map_index.value_or(0)});
  t.component = *component;
  t.video = true;
  std::vector<video::VideoPicture>& pictures = s.pictures;  // its memory kept from unit to unit
  const Status st = video::video_pictures(ssu.unit.video, pictures, limits);
  uint64_t per_frame = 1;
  if (vps && u.type != V3C_OVD && u.type != V3C_PVD) {
    if (const VpsAtlas* a = vps->find_atlas(u.atlas_id.value_or(0));
        a && !a->vps_multiple_map_streams_present_flag)
      per_frame = a->vps_map_count_minus1 + 1u;
  }
  uint64_t video_bits = 0;
  for (const auto& n : ssu.unit.video.nal_units)
    video_bits += 8 * (4 + uint64_t{n.nal_unit_length});
  if (!st.ok() || pictures.empty()) {
    if (!st.ok())
      warnings_.push_back("unit " + std::to_string(u.index) + ": pictures not told apart (" +
                          st.error().message + ")");
    t.pending += video_bits;
    return;
  }
  uint64_t frames_in_unit = 0;
  for (const video::VideoPicture& p : pictures) {
    const uint64_t frame = t.frames_before_unit + p.output_index / per_frame;
    if (frame >= t.frames.size()) t.frames.resize(frame + 1);
    t.frames[frame].order = static_cast<int64_t>(frame);
    t.frames[frame].bits += p.bits;
    t.frames[frame].irap = t.frames[frame].irap && is_hevc_irap(p.nal_unit_type);
    frames_in_unit = std::max(frames_in_unit, p.output_index / per_frame + 1);
    PictureStats ps;
    ps.unit = u.index;
    ps.unit_type = u.type;
    ps.atlas_id = u.atlas_id;
    ps.attribute_index = u.attribute_index;
    ps.map_index = u.map_index;
    ps.picture = p;
    ps.frame = frame;
    pictures_.push_back(ps);
  }
  t.frames_before_unit += frames_in_unit;
}

// The row of the frame at output rank `rank`, made (with its number) if new.
FrameStats& BitAllocation::frame_row(uint64_t rank) {
  while (frames_.size() <= rank) {
    FrameStats f;
    f.frame = frames_.size();
    frames_.push_back(f);
  }
  return frames_[rank];
}

void BitAllocation::finish(uint64_t file_bytes) {
  State& s = *s_;
  s.elements.flush();  // the counts the events' fast paths kept in the links
  file_bytes_ = file_bytes;
  root_->bits = total_bits_;
  stream_header_bits_ = s.stream_header_bits;
  uint64_t frame_bits = 0;
  for (auto& entry : s.tracks) {
    auto& t = entry.second;  // not a structured binding: clang 14 cannot capture one
    // NAL units after the last frame count with it (none: no frame carries them).
    if (t.pending && !t.frames.empty()) t.frames.back().bits += t.pending;
    const auto c = static_cast<size_t>(t.component);
    uint64_t rank = 0;
    auto add = [&](size_t i) {
      const CodedFrame coded = std::as_const(t.frames)[i];
      FrameStats& f = frame_row(rank++);
      f.bits[c] += coded.bits;
      f.present[c] = true;
      f.patches += coded.patches;
      f.submeshes += coded.submeshes;
      f.intra_mesh += coded.intra;
      f.mesh += coded.mesh;
      f.random_access = f.random_access && coded.irap;
      frame_bits += coded.bits;
    };
    // Output order: a video track's frames are in it; a NAL sub-bitstream's go by coded
    // sequence and order count.
    if (t.video) {
      for (size_t i = 0; i < t.frames.size(); ++i) add(i);
    } else {
      in_output_order(
          t.frames.size(),
          [&](size_t i) -> std::optional<std::pair<uint32_t, int64_t>> {
            const CodedFrame& f = std::as_const(t.frames)[i];  // read only: the page stays clean
            return std::pair{f.cvs, f.order};
          },
          add);
    }
  }
  non_frame_bits_ = total_bits_ - frame_bits;
  add_patch_coherence();
}

void BitAllocation::add_patch_coherence() {
  patches_.finish();
  // Each atlas's frames in output order, as the tracks above rank them.
  const RowStore<PatchFrame>& frames = patches_.frames();
  std::set<uint32_t> atlases;
  for (const PatchFrame& f : frames) atlases.insert(f.atlas_id);
  for (const uint32_t atlas : atlases) {
    uint64_t rank = 0;
    in_output_order(
        frames.size(),
        [&](size_t i) -> std::optional<std::pair<uint32_t, int64_t>> {
          const PatchFrame& p = frames[i];
          if (p.atlas_id != atlas) return std::nullopt;
          return std::pair{p.cvs, p.order};
        },
        [&](size_t i) {
          const PatchFrame p = frames[i];
          FrameStats& f = frame_row(rank++);
          f.new_patches += p.new_patches;
          f.carried_patches += p.carried_patches;
          auto add = [](std::optional<uint64_t>& to, uint64_t v) { to = to.value_or(0) + v; };
          if (p.covered_area) {
            add(f.frame_area, p.frame_width * p.frame_height);
            add(f.covered_area, *p.covered_area);
          }
          if (p.attribute_covered_area) {
            add(f.attribute_frame_area, p.attribute_frame_width * p.attribute_frame_height);
            add(f.attribute_covered_area, *p.attribute_covered_area);
          }
        });
  }
  for (const std::string& w : patches_.warnings()) warnings_.push_back(w);
}

std::array<bool, kComponents> BitAllocation::components_present() const {
  std::array<bool, kComponents> p{};
  for (const FrameStats& f : frames_)
    for (size_t c = 0; c < kComponents; ++c) p[c] = p[c] || f.present[c];
  return p;
}

std::vector<NalTypeStats> BitAllocation::by_nal_unit_type() const {
  std::vector<NalTypeStats> out;
  for (const auto& [key, v] : s_->nal_types) out.push_back(v);
  return out;
}

std::vector<PatchModeStats> BitAllocation::patch_modes() const {
  std::vector<PatchModeStats> out;
  for (const auto& [key, v] : s_->modes) out.push_back(v);
  return out;
}

std::vector<TileStats> BitAllocation::tiles() const {
  std::vector<TileStats> out;
  for (const auto& [key, v] : s_->tiles) out.push_back(v);
  return out;
}

std::vector<SubmeshStats> BitAllocation::submeshes() const {
  std::vector<SubmeshStats> out;
  for (const auto& [key, v] : s_->submeshes) out.push_back(v);
  return out;
}

void BitAllocation::for_each_group(const std::function<void(const GroupStats&)>& visit) const {
  // A group starts at the first frame and at every random access point.
  std::optional<GroupStats> g;
  for (const FrameStats& f : frames_) {
    if (g && f.random_access) visit(*g);
    if (!g || f.random_access) {
      g = GroupStats{};
      g->first_frame = f.frame;
    }
    g->frames++;
    for (size_t c = 0; c < kComponents; ++c) g->bits[c] += f.bits[c];
  }
  if (g) visit(*g);
}

std::vector<LodStats> BitAllocation::lods() const {
  std::vector<LodStats> out;
  for (const auto& [key, v] : s_->lods) out.push_back(v);
  return out;
}

}  // namespace v3c::analyzer
