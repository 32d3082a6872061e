#include "v3c/decoder/frames/frame_assembler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <set>

#include "v3c/decoder/basemesh/base_mesh_decoder.hpp"
#include "v3c/decoder/displacement/displacement_decoder.hpp"
#include "v3c/parser/component_presence.hpp"
#include "v3c/syntax/v3c/frame_order.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/v3c/names.hpp"

namespace v3c::decoder {

std::string describe(const VideoComponent& c) {
  std::string s = names::v3c_unit_type(c.unit_type);
  if (c.unit_type == V3C_AVD) s += fmt::format(" attribute {}", c.attribute_index);
  if (c.unit_type == V3C_AVD || c.unit_type == V3C_GVD) s += fmt::format(" map {}", c.map_index);
  if (c.auxiliary) s += " (auxiliary)";
  return s;
}

namespace {

// Frames of a sub-bitstream come in decoding order; they leave in output order (by frame
// index) once more than a decoded frame buffer's worth is held, or at the end.
constexpr size_t kReorderDepth = 16;
// Atlas frames held for a component that has not given its part of them yet.
constexpr size_t kMaxWaiting = 4 * kReorderDepth;

template <class T>
struct Reordered {
  std::vector<T> pending;
  std::deque<T> ready;

  template <class Index>
  void settle(bool all, Index index) {
    while (!pending.empty() && (all || pending.size() > kReorderDepth)) {
      auto smallest = std::min_element(pending.begin(), pending.end(),
                                       [&](const T& a, const T& b) { return index(a) < index(b); });
      ready.push_back(std::move(*smallest));
      pending.erase(smallest);
    }
  }
};

// The frames of a base-mesh or displacement sub-bitstream: layers grouped into frames by their
// order count LSBs, the LSB width from the active sequence parameter set. The parameter sets are
// kept as they come, so that each layer keeps the ones it activated.
template <class Sps, class Fps>
struct MeshSets {
  std::array<std::shared_ptr<const Sps>, 16> sps;
  std::array<std::shared_ptr<const Fps>, 64> fps;
};

struct MeshTrack {
  FrameOrderCounter counter;
  MeshSets<BaseMeshSequenceParameterSet, BaseMeshFrameParameterSet> base_mesh;
  MeshSets<DisplSequenceParameterSet, DisplFrameParameterSet> displacement;
  std::optional<MeshFrame> current;
  Reordered<MeshFrame> frames;
  bool expected = false;
  // The base-mesh track with Options::decode_base_mesh: each frame decoded as it ends, in
  // decoding order, a failure put in `diagnostics`.
  std::unique_ptr<BaseMeshDecoder> decoder;
  // The displacement track with Options::decode_displacements, likewise.
  std::unique_ptr<DisplacementDecoder> displacement_decoder;
  std::vector<FrameDiagnostic>* diagnostics = nullptr;
  std::string where;

  void close() {
    if (!current) return;
    Status st;
    if (decoder) st = decoder->decode(*current, current->decoded);
    if (displacement_decoder) st = displacement_decoder->decode(*current, current->displacements);
    if (!st.ok() && diagnostics)
      diagnostics->push_back({FrameDiagnostic::Kind::decoding, where + ": " + st.error().message});
    frames.pending.push_back(std::move(*current));
    current.reset();
  }
  // `bits` the active sequence parameter set's LSB width (4, the least, without one).
  void layer(FrameLayer l, uint32_t lsb, unsigned bits, uint32_t sps, unsigned nal_unit_type) {
    if (!current || counter.starts_frame(lsb)) {
      close();
      const FrameOrder o = counter.start(lsb, bits, mesh_restarts_order_count(nal_unit_type), sps);
      current = MeshFrame{o.order, o.frame_index, {}, nullptr, nullptr};
    }
    current->layers.push_back(std::move(l));
  }
};

struct VideoTrack {
  unsigned maps = 1;  // pictures per frame: the maps of a video that interleaves them
  std::deque<FramePicture> ready;
  uint64_t pictures = 0;
  bool announced = false;
};

}  // namespace

struct FrameAssembler::Atlas {
  Atlas(uint32_t id, const Options& o, std::vector<FrameDiagnostic>* diagnostics)
      : atlas_id(id), decoder(id, o.atlas) {
    if (o.decode_base_mesh) base_mesh.decoder = std::make_unique<BaseMeshDecoder>(o.limits);
    if (o.decode_displacements)
      displacement.displacement_decoder = std::make_unique<DisplacementDecoder>(o.limits);
    for (MeshTrack* t : {&base_mesh, &displacement}) {
      t->diagnostics = diagnostics;
      t->where = fmt::format("atlas {}", id);
    }
  }
  uint32_t atlas_id;
  AtlasDecoder decoder;
  Reordered<std::shared_ptr<const DecodedAtlasFrame>> frames;
  MeshTrack base_mesh, displacement;
  std::map<VideoComponent, VideoTrack> videos;
  bool configured = false;                     // the expected components taken from a VPS
  std::shared_ptr<const V3cParameterSet> vps;  // of its last atlas unit
  uint64_t emitted = 0;
  std::map<std::string, std::pair<uint64_t, uint64_t>> missing;  // what -> (frames, first frame)
};

FrameAssembler::FrameAssembler(Options options) : options_(options) {}
FrameAssembler::~FrameAssembler() = default;

FrameAssembler::Atlas& FrameAssembler::atlas(uint32_t id) {
  auto& slot = atlases_[id];
  if (!slot) slot = std::make_unique<Atlas>(id, options_, &diagnostics_);
  return *slot;
}

namespace {

// The pictures a frame takes from a geometry or attribute video that carries all maps.
unsigned maps_per_frame(const V3cParameterSet* vps, uint32_t atlas_id, uint8_t unit_type,
                        bool auxiliary) {
  if (!vps || auxiliary || (unit_type != V3C_GVD && unit_type != V3C_AVD)) return 1;
  const VpsAtlas* a = vps->find_atlas(atlas_id);
  return a && !a->vps_multiple_map_streams_present_flag ? a->vps_map_count_minus1 + 1u : 1u;
}

}  // namespace

void FrameAssembler::add(UnitRef unit, const V3cParameterSet* vps) {
  const V3cUnitHeader& h = unit->unit.header;
  const uint8_t type = h.vuh_unit_type;
  if (!has_atlas_id(type)) return;
  Atlas& a = atlas(h.vuh_atlas_id);
  if (!a.configured && vps) {
    a.configured = true;
    for (const AnnouncedComponent& c : announced_components(*vps)) {
      if (c.atlas_id != a.atlas_id) continue;
      if (c.unit_type == V3C_BMD) a.base_mesh.expected = true;
      if (c.unit_type == V3C_ADD) a.displacement.expected = true;
      if (!is_video_unit(c.unit_type)) continue;
      VideoTrack& v = a.videos[{c.unit_type, c.attribute_index, c.map_index, false}];
      v.announced = true;
      v.maps = maps_per_frame(vps, a.atlas_id, c.unit_type, false);
    }
  }
  const std::string where = fmt::format("atlas {}", a.atlas_id);
  if (type == V3C_AD) {
    if (vps) a.vps = std::make_shared<const V3cParameterSet>(*vps);
    for (const NalUnit& n : unit->unit.nal_stream.nal_units) {
      const Status s = a.decoder.decode(n);
      if (!s.ok())
        diagnostics_.push_back({FrameDiagnostic::Kind::decoding, where + ": " + s.error().message});
      while (auto f = a.decoder.pop_frame()) a.frames.pending.push_back(std::move(f));
    }
  } else if (type == V3C_BMD || type == V3C_ADD) {
    MeshTrack& t = type == V3C_BMD ? a.base_mesh : a.displacement;
    t.expected = true;
    const auto& nals = unit->unit.nal_stream.nal_units;
    for (size_t i = 0; i < nals.size(); ++i) {
      const NalUnit& n = nals[i];
      if (!n.rbsp_parsed || !n.status.ok()) continue;
      const unsigned nut = n.header.nal_unit_type;
      auto& bm = t.base_mesh;
      auto& dm = t.displacement;
      if (const auto* s = std::get_if<BaseMeshSequenceParameterSet>(&n.structure)) {
        bm.sps[s->bmsps_sequence_parameter_set_id % 16] =
            std::make_shared<const BaseMeshSequenceParameterSet>(*s);
      } else if (const auto* f = std::get_if<BaseMeshFrameParameterSet>(&n.structure)) {
        bm.fps[f->bfps_mesh_frame_parameter_set_id % 64] =
            std::make_shared<const BaseMeshFrameParameterSet>(*f);
      } else if (const auto* l = std::get_if<BaseMeshSubmeshLayer>(&n.structure)) {
        const BaseMeshSubmeshHeader& sh = l->header;
        FrameLayer layer{unit, i, sh.smh_id, sh.smh_type, {}, {}};
        layer.base_mesh.fps = bm.fps[sh.smh_submesh_frame_parameter_set_id % 64];
        const uint32_t sps =
            layer.base_mesh.fps ? layer.base_mesh.fps->bfps_mesh_sequence_parameter_set_id : 0;
        layer.base_mesh.sps = bm.sps[sps % 16];
        const unsigned bits = layer.base_mesh.sps ? layer.base_mesh.sps->mfoc_lsb_bits() : 4;
        t.layer(std::move(layer), sh.smh_basemesh_frm_order_cnt_lsb, bits, sps, nut);
      } else if (const auto* ds = std::get_if<DisplSequenceParameterSet>(&n.structure)) {
        dm.sps[ds->dsps_sequence_parameter_set_id % 16] =
            std::make_shared<const DisplSequenceParameterSet>(*ds);
      } else if (const auto* df = std::get_if<DisplFrameParameterSet>(&n.structure)) {
        dm.fps[df->dfps_displ_frame_parameter_set_id % 64] =
            std::make_shared<const DisplFrameParameterSet>(*df);
      } else if (const auto* dl = std::get_if<DisplacementLayer>(&n.structure)) {
        const DisplacementHeader& dh = dl->header;
        FrameLayer layer{unit, i, dh.dh_displ_id, dh.dh_type, {}, {}};
        layer.displacement.fps = dm.fps[dh.dh_displ_frame_parameter_set_id % 64];
        const uint32_t sps = layer.displacement.fps
                                 ? layer.displacement.fps->dfps_displ_sequence_parameter_set_id
                                 : 0;
        layer.displacement.sps = dm.sps[sps % 16];
        const unsigned bits = layer.displacement.sps ? layer.displacement.sps->dfoc_bits() : 4;
        t.layer(std::move(layer), dh.dh_displ_frm_order_cnt_lsb, bits, sps, nut);
      }
    }
    // A unit holds whole frames: its last frame is complete.
    t.close();
  } else if (is_video_unit(type)) {
    const bool auxiliary = (type == V3C_GVD || type == V3C_AVD) && h.vuh_auxiliary_video_flag;
    const VideoComponent c{type, type == V3C_AVD ? h.vuh_attribute_index : uint8_t{0},
                           type == V3C_AVD || type == V3C_GVD ? h.vuh_map_index : uint8_t{0},
                           auxiliary};
    auto [it, added] = a.videos.try_emplace(c);
    VideoTrack& v = it->second;
    if (added) v.maps = maps_per_frame(vps, a.atlas_id, type, auxiliary);
    std::vector<video::VideoPicture> pictures;
    const Status s = video::video_pictures(unit->unit.video, pictures, options_.limits);
    if (!s.ok())
      diagnostics_.push_back(
          {FrameDiagnostic::Kind::assembly, where + ", " + describe(c) + ": " + s.error().message});
    std::stable_sort(pictures.begin(), pictures.end(),
                     [](const auto& x, const auto& y) { return x.output_index < y.output_index; });
    for (const video::VideoPicture& p : pictures) {
      const auto map = static_cast<uint8_t>(v.pictures++ % v.maps);
      v.ready.push_back({c, map, unit, p});
    }
  }
  release(a, false);
}

void FrameAssembler::release(Atlas& a, bool at_end) {
  auto by_index = [](const auto& f) { return f->frame_index; };
  auto mesh_index = [](const MeshFrame& f) { return f.frame_index; };
  a.frames.settle(at_end, by_index);
  a.base_mesh.frames.settle(at_end, mesh_index);
  a.displacement.frames.settle(at_end, mesh_index);
  auto note_missing = [&](const std::string& what) {
    auto [it, added] = a.missing.try_emplace(what, 0, a.emitted);
    it->second.first++;
  };
  while (!a.frames.ready.empty()) {
    // Every component has its part of this frame, or the stream has ended.
    bool complete = (!a.base_mesh.expected || !a.base_mesh.frames.ready.empty()) &&
                    (!a.displacement.expected || !a.displacement.frames.ready.empty());
    for (const auto& [c, v] : a.videos) complete = complete && v.ready.size() >= v.maps;
    // A component that lags further behind than this is taken as missing: memory stays bounded.
    if (!complete && !at_end && a.frames.ready.size() <= kMaxWaiting) return;
    AssembledFrame f;
    f.atlas_id = a.atlas_id;
    f.output_index = a.emitted;
    f.vps = a.vps;
    f.atlas = std::move(a.frames.ready.front());
    a.frames.ready.pop_front();
    for (MeshTrack* t : {&a.base_mesh, &a.displacement}) {
      const bool base = t == &a.base_mesh;
      if (!t->frames.ready.empty()) {
        (base ? f.base_mesh : f.displacement) = std::move(t->frames.ready.front());
        t->frames.ready.pop_front();
      } else if (t->expected) {
        note_missing(base ? "base-mesh frame" : "displacement frame");
      }
    }
    for (auto& [c, v] : a.videos) {
      for (unsigned m = 0; m < v.maps; ++m) {
        if (v.ready.empty()) {
          note_missing("picture of " + describe(c));
          break;
        }
        f.pictures.push_back(std::move(v.ready.front()));
        v.ready.pop_front();
      }
    }
    ++a.emitted;
    ready_.push_back(std::move(f));
  }
}

void FrameAssembler::finish() {
  for (auto& entry : atlases_) {
    // No structured binding: the lambda below uses the atlas (clang before 16 cannot capture one).
    const uint32_t id = entry.first;
    Atlas* a = entry.second.get();
    a->decoder.flush();
    while (auto f = a->decoder.pop_frame()) a->frames.pending.push_back(std::move(f));
    a->base_mesh.close();
    a->displacement.close();
    release(*a, true);
    const std::string where = fmt::format("atlas {}", id);
    for (const auto& [what, n] : a->missing)
      diagnostics_.push_back({FrameDiagnostic::Kind::assembly,
                              fmt::format("{}: {} frame(s) from frame {} on have no {}", where,
                                          n.first, n.second, what)});
    // What no atlas frame took.
    auto left = [&](size_t n, const std::string& what) {
      if (n)
        diagnostics_.push_back({FrameDiagnostic::Kind::assembly,
                                fmt::format("{}: {} {} left over after the last of its {} frame(s)",
                                            where, n, what, a->emitted)});
    };
    left(a->base_mesh.frames.ready.size(), "base-mesh frame(s)");
    left(a->displacement.frames.ready.size(), "displacement frame(s)");
    for (const auto& [c, v] : a->videos) left(v.ready.size(), "picture(s) of " + describe(c));
  }
}

std::optional<AssembledFrame> FrameAssembler::pop() {
  if (ready_.empty()) return std::nullopt;
  AssembledFrame f = std::move(ready_.front());
  ready_.pop_front();
  return f;
}

}  // namespace v3c::decoder
