// The frames, pictures, groups and tables of the bit allocation, made of what the events left
// (bit_allocation.hpp).
#include <algorithm>
#include <tuple>

#include "bit_allocation_state.hpp"

namespace v3c::analyzer {

using detail::CodedFrame;
using detail::is_irap;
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

  Track& t = s.tracks[TrackKey{u.type, u.atlas_id.value_or(0), u.attribute_index.value_or(0),
                               u.map_index.value_or(0)}];
  t.component = *component;
  t.video = true;
  std::vector<VideoPicture> pictures;
  const Status st = video_pictures(ssu.unit.video, pictures, limits);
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
  for (const VideoPicture& p : pictures) {
    const uint64_t frame = t.frames_before_unit + p.output_index / per_frame;
    if (frame >= t.frames.size()) t.frames.resize(frame + 1);
    t.frames[frame].order = static_cast<int64_t>(frame);
    t.frames[frame].bits += p.bits;
    t.frames[frame].irap = t.frames[frame].irap && is_irap(p.nal_unit_type);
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

void BitAllocation::finish(uint64_t file_bytes) {
  State& s = *s_;
  file_bytes_ = file_bytes;
  root_->bits = total_bits_;
  stream_header_bits_ = s.stream_header_bits;
  uint64_t frame_bits = 0;
  for (auto& [key, t] : s.tracks) {
    // NAL units after the last frame count with it (none: no frame carries them).
    if (t.pending && !t.frames.empty()) t.frames.back().bits += t.pending;
    // Output order: by coded sequence and order count (decoding order breaks ties).
    std::vector<size_t> order(t.frames.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (!t.video)
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return std::tie(t.frames[a].cvs, t.frames[a].order) <
               std::tie(t.frames[b].cvs, t.frames[b].order);
      });
    if (frames_.size() < order.size()) {
      const size_t old = frames_.size();
      frames_.resize(order.size());
      for (size_t i = old; i < frames_.size(); ++i) frames_[i].frame = i;
    }
    const auto c = static_cast<size_t>(t.component);
    for (size_t rank = 0; rank < order.size(); ++rank) {
      const CodedFrame& coded = t.frames[order[rank]];
      frames_[rank].bits[c] += coded.bits;
      frames_[rank].present[c] = true;
      frames_[rank].patches += coded.patches;
      frames_[rank].submeshes += coded.submeshes;
      frames_[rank].intra_mesh += coded.intra;
      frames_[rank].random_access = frames_[rank].random_access && coded.irap;
      frame_bits += t.frames[order[rank]].bits;
    }
  }
  non_frame_bits_ = total_bits_ - frame_bits;
  add_patch_coherence();
}

void BitAllocation::add_patch_coherence() {
  patches_.finish();
  // Each atlas's frames in output order, as the tracks above rank them.
  std::map<uint32_t, std::vector<const PatchFrame*>> by_atlas;
  for (const PatchFrame& f : patches_.frames()) by_atlas[f.atlas_id].push_back(&f);
  for (auto& [atlas, list] : by_atlas) {
    std::stable_sort(list.begin(), list.end(), [](const PatchFrame* a, const PatchFrame* b) {
      return std::tie(a->cvs, a->order) < std::tie(b->cvs, b->order);
    });
    if (frames_.size() < list.size()) {
      const size_t old = frames_.size();
      frames_.resize(list.size());
      for (size_t i = old; i < frames_.size(); ++i) frames_[i].frame = i;
    }
    for (size_t rank = 0; rank < list.size(); ++rank) {
      const PatchFrame& p = *list[rank];
      FrameStats& f = frames_[rank];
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
    }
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

std::vector<GroupStats> BitAllocation::groups() const {
  // A group starts at the first frame and at every random access point.
  std::vector<GroupStats> out;
  for (const FrameStats& f : frames_) {
    if (out.empty() || f.random_access) {
      out.emplace_back();
      out.back().first_frame = f.frame;
    }
    GroupStats& g = out.back();
    g.frames++;
    for (size_t c = 0; c < kComponents; ++c) g.bits[c] += f.bits[c];
  }
  return out;
}

std::vector<LodStats> BitAllocation::lods() const {
  std::vector<LodStats> out;
  for (const auto& [key, v] : s_->lods) out.push_back(v);
  return out;
}

}  // namespace v3c::analyzer
