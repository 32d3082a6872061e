// The state of the bit allocation sink between events (bit_allocation.cpp for the events,
// bit_allocation_frames.cpp for the frames, pictures and tables made of them).
#pragma once

#include <algorithm>
#include <array>
#include <bitset>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "roll_up_names.hpp"
#include "v3c/analyzer/bit_allocation.hpp"
#include "v3c/decoder/video/video_pictures.hpp"
#include "v3c/syntax/v3c/frame_order.hpp"

namespace v3c::analyzer {
namespace detail {

struct Scope {
  const char* name = "";    // canonical (NameTable)
  BitNode* node = nullptr;  // null while the unit or NAL unit type is not known yet
  uint64_t start_bits = 0;  // total_bits when the scope opened
  Role role = Role::none;
};

// The open scopes, the innermost last: a vector whose growing is a call of its own, out of the
// way of push_unchecked(), which the fast path of begin() takes when there is room.
class ScopeStack {
 public:
  size_t size() const { return static_cast<size_t>(end_ - data_.get()); }
  bool has_room() const { return end_ != capacity_end_; }
  Scope& back() { return end_[-1]; }
  const Scope& back() const { return end_[-1]; }
  Scope& operator[](size_t i) { return data_[i]; }
  void pop_back() { --end_; }
  void push_unchecked(const Scope& s) { *end_++ = s; }
  void push_back(const Scope& s) {
    if (!has_room()) grow();
    push_unchecked(s);
  }

 private:
  [[gnu::noinline]] void grow() {
    const size_t size = this->size();
    const size_t capacity = size ? 2 * size : 64;
    auto data = std::make_unique<Scope[]>(capacity);
    std::copy(data_.get(), end_, data.get());
    data_ = std::move(data);
    end_ = data_.get() + size;
    capacity_end_ = data_.get() + capacity;
  }
  std::unique_ptr<Scope[]> data_;
  Scope* end_ = nullptr;
  Scope* capacity_end_ = nullptr;
};

// A frame of a NAL sub-bitstream, in decoding order.
struct CodedFrame {
  int64_t order = 0;  // frame order count (its MSB derived from the LSB sequence)
  uint32_t cvs = 0;
  uint64_t bits = 0;
  uint64_t patches = 0;
  uint64_t submeshes = 0;
  MeshCounts intra;  // of the submeshes coded intra (MPEG Edgebreaker)
  MeshCounts mesh;   // of every submesh whose counts are known (intra, or carried)
  bool irap = true;  // every NAL unit (picture) of the frame of an IRAP type
};

// One sub-bitstream: the frames of a NAL sub-bitstream (decoding order, sorted at the end), or
// of a video sub-bitstream (output order, as the pictures give it).
struct Track {
  Component component = Component::atlas;
  bool video = false;
  RowStore<CodedFrame> frames;
  uint64_t pending = 0;             // bits of NAL units waiting for the next frame
  uint64_t frames_before_unit = 0;  // video: frames of the earlier units of this track
  FrameOrderCounter order;          // order counts of the frames with order count LSBs
};

using TrackKey = std::tuple<uint8_t, uint32_t, uint32_t, uint32_t>;

}  // namespace detail

struct BitAllocation::State {
  using Role = detail::Role;
  using Scope = detail::Scope;
  using Track = detail::Track;
  using TrackKey = detail::TrackKey;
  detail::NameTable names;
  detail::ChildCache children;
  detail::PairTable scopes;    // structures in units
  detail::PairTable elements;  // elements in units
  // The link of the last scope on the events' fast paths: its next link is the prediction
  // (the last element's is BitAllocation::last_element_).
  detail::PairLink* last_scope = scopes.start();
  // The link of (parent, name), made on a miss: its node looked for among the parent's children
  // once (the link is the cache). A scope of a role has no node (the slow path finds it); a
  // scope's node's key is its name's canonical address.
  detail::PairLink& scope_link(BitNode* parent, const char* name) {
    return scopes(parent, name, [&](detail::PairLink& link) {
      const detail::NameTable::Info& info = names(name);
      link.role = info.role;
      if (info.role == Role::none)
        link.node = parent->child(info.canonical, BitNode::Kind::structure);
    });
  }
  detail::PairLink& element_link(BitNode* parent, const char* name) {
    return elements(parent, name, [&](detail::PairLink& link) {
      const detail::NameTable::Info& info = names(name);
      link.role = info.role;
      link.node = parent->child(info.canonical, BitNode::Kind::element);
    });
  }
  // The unit type or NAL unit type node of `value` under `parent`, named make_name() if new. The
  // name is the value's (from the syntax's table of the unit type `parent` is under), so an index
  // by (parent, level, value) spares the search by name, once a unit and once a NAL unit.
  template <class MakeName>
  BitNode* type_node(BitNode* parent, bool unit_level, unsigned value, MakeName&& make_name) {
    return type_nodes(TypeKey{parent, value, unit_level}, [&] {
      return parent->child(make_name(),
                           unit_level ? BitNode::Kind::unit_type : BitNode::Kind::nal_unit_type);
    });
  }
  struct TypeKey {
    const BitNode* parent = nullptr;
    unsigned value = 0;
    bool unit_level = false;
    uint64_t hash() const {
      return detail::mix_hash(reinterpret_cast<uintptr_t>(parent),
                              uint64_t{value} * 2 + unit_level);
    }
    bool operator==(const TypeKey&) const = default;
  };
  detail::FlatIndex<TypeKey, BitNode*> type_nodes;

  detail::ScopeStack stack;
  // Events seen before the unit or NAL unit type that names their node: replayed then.
  struct Deferred {
    size_t depth;
    const char* name;
    uint64_t len;
  };
  std::vector<Deferred> deferred;
  size_t resolve_depth = 0;  // depth of the scope whose node waits for its type; 0: none

  // The unit being read.
  bool in_unit = false;
  size_t unit_depth = 0;
  UnitStats unit;
  const std::string* unit_type_name = &kNoName;  // of `unit`, once its vuh_unit_type is read
  inline static const std::string kNoName;
  // The name of a unit type, made when first met (vuh_unit_type is u(5)).
  const std::string& unit_type_text(uint64_t type) {
    if (type >= unit_type_names.size()) return other_unit_type = analyzer::unit_type_name(type);
    std::string& name = unit_type_names[type];
    if (name.empty()) name = analyzer::unit_type_name(type);
    return name;
  }
  std::array<std::string, 32> unit_type_names;
  std::string other_unit_type;
  bool unit_header = false;
  size_t unit_header_depth = 0;

  // The NAL unit being read.
  bool in_nal = false;
  size_t nal_depth = 0;
  bool nal_header = false;
  size_t nal_header_depth = 0;
  BitSplit nal_split;
  bool nal_type_known = false;
  unsigned nal_type_value = 0;
  const char* nal_type_name = nullptr;  // the value's name in the syntax's table, if it has one
  std::string nal_type_text() const {
    return nal_type_name ? nal_type_name : "NAL_TYPE_" + std::to_string(nal_type_value);
  }
  uint64_t nal_epb = 0;
  uint64_t nal_trailing = 0;
  std::optional<uint64_t> nal_frame;
  std::optional<std::pair<uint64_t, uint8_t>> nal_lsb;  // value, width
  std::optional<uint64_t> nal_tile;
  std::optional<uint64_t> nal_submesh;
  uint64_t nal_patches = 0;
  std::optional<MeshCounts> nal_intra_mesh;  // an Edgebreaker submesh: its counts
  // The counts of each submesh's last intra layer, by (atlas, submesh id), in decoding order:
  // those of its inter and skip layers, which keep their reference's connectivity.
  std::map<std::pair<uint32_t, uint64_t>, MeshCounts> last_intra_mesh;
  std::string nal_submesh_type;
  uint64_t ath_type = 0;
  // Patches: the mode of the patch being read.
  PatchModeStats* patch_mode = nullptr;  // of the patch being read (a node of `modes`)
  // What names a patch's mode: its atlas, its atdu_patch_mode, whether the atlas is V-DMC's and
  // its tile's ath_type.
  struct PatchModeKey {
    uint32_t atlas = 0;
    unsigned mode = 0;
    bool vdmc = false;
    uint64_t ath_type = 0;
    uint64_t hash() const {
      return detail::mix_hash(uint64_t{atlas} << 33 | uint64_t{mode} << 1 | vdmc, ath_type);
    }
    bool operator==(const PatchModeKey&) const = default;
  };
  detail::FlatIndex<PatchModeKey, PatchModeStats*> patch_mode_rows;  // the rows of `modes`
  std::bitset<64> vdmc_atlas;  // asps_vdmc_extension_present_flag by atlas id (vuh_atlas_id: u(6))
  int64_t patch_lod = -1;      // of the patch being read; -1: none coded
  std::map<std::pair<uint32_t, int64_t>, LodStats> lods;

  std::map<std::pair<uint8_t, unsigned>, NalTypeStats> nal_types;  // by unit and NAL unit type
  std::map<std::pair<uint32_t, std::string>, PatchModeStats> modes;
  std::map<std::pair<uint32_t, uint64_t>, TileStats> tiles;
  std::map<std::pair<uint32_t, uint64_t>, SubmeshStats> submeshes;
  std::map<TrackKey, Track> tracks;
  uint64_t stream_header_bits = 0;

  size_t depth() const { return stack.size(); }

  TrackKey track_key() const {
    const bool video = is_video_unit(unit.type);
    return {unit.type, unit.atlas_id.value_or(0), video ? unit.attribute_index.value_or(0) : 0,
            video ? unit.map_index.value_or(0) : 0};
  }
  // The unit's track, looked up once a unit.
  Track& track() {
    if (unit_track) return *unit_track;
    Track& t = track_at(track_key());
    t.component = component_of(unit.type).value_or(Component::atlas);
    t.video = is_video_unit(unit.type);
    unit_track = &t;
    return t;
  }
  Track* unit_track = nullptr;  // std::map nodes do not move
  // The track of `key`, made (its frames paging as the rows do) if new.
  Track& track_at(const TrackKey& key) {
    auto it = tracks.find(key);
    if (it == tracks.end()) {
      Track t;
      t.frames = RowStore<detail::CodedFrame>(paging);
      it = tracks.emplace(key, std::move(t)).first;
    }
    return it->second;
  }
  RowPaging paging;
  std::vector<video::VideoPicture> pictures;  // of the video unit being counted

  // The NAL unit type table row of this unit type and NAL unit type, looked up once.
  NalTypeStats& nal_type_stats(uint8_t unit_type, unsigned nal_unit_type) {
    NalTypeStats*& cached = nal_type_cache[unit_type & 31u][nal_unit_type & 63u];
    if (!cached) cached = &nal_types[{unit_type, nal_unit_type}];
    return *cached;
  }
  std::array<std::array<NalTypeStats*, 64>, 32> nal_type_cache{};  // 5-bit and 6-bit types
};

}  // namespace v3c::analyzer
