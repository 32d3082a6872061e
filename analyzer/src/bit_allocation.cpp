#include "v3c/analyzer/bit_allocation.hpp"

#include <algorithm>
#include <cstring>
#include <string_view>
#include <tuple>
#include <unordered_map>

#include "v3c/syntax/atlas/vdmc_patches.hpp"
#include "v3c/syntax/atlas/vpcc_patches.hpp"

namespace v3c::analyzer {

BitNode* BitNode::child(const char* static_name, Kind child_kind) {
  // Elements come in the same order structure after structure: try where the last one was.
  const size_t n = children.size();
  for (size_t k = 0; k < n; ++k) {
    size_t i = next_hint + k;
    if (i >= n) i -= n;
    BitNode* c = children[i].get();
    if (c->key == static_name && c->kind == child_kind) {
      next_hint = i + 1 < n ? i + 1 : 0;
      return c;
    }
  }
  BitNode* node = child(std::string(static_name), child_kind);
  node->key = static_name;
  return node;
}

BitNode* BitNode::child(const std::string& child_name, Kind child_kind) {
  for (auto& c : children)
    if (c->kind == child_kind && c->name == child_name) return c.get();
  auto node = std::make_unique<BitNode>();
  node->name = child_name;
  node->kind = child_kind;
  children.push_back(std::move(node));
  return children.back().get();
}

void BitNode::merge(const BitNode& other) {
  count += other.count;
  bits += other.bits;
  for (const auto& c : other.children) child(c->name, c->kind)->merge(*c);
}

const char* to_string(BitNode::Kind k) {
  switch (k) {
    case BitNode::Kind::file:
      return "file";
    case BitNode::Kind::unit_type:
      return "unit_type";
    case BitNode::Kind::nal_unit_type:
      return "nal_unit_type";
    case BitNode::Kind::structure:
      return "structure";
    case BitNode::Kind::element:
      return "element";
  }
  return "?";
}

const char* to_string(Component c) {
  constexpr std::array<const char*, kComponents> names{
      "atlas",           "common_atlas",   "base_mesh",       "displacement",
      "occupancy_video", "geometry_video", "attribute_video", "packed_video"};
  return names[static_cast<size_t>(c)];
}

std::optional<Component> component_of(uint64_t unit_type) {
  switch (unit_type) {
    case V3C_AD:
      return Component::atlas;
    case V3C_CAD:
      return Component::common_atlas;
    case V3C_BMD:
      return Component::base_mesh;
    case V3C_ADD:
      return Component::displacement;
    case V3C_OVD:
      return Component::occupancy_video;
    case V3C_GVD:
      return Component::geometry_video;
    case V3C_AVD:
      return Component::attribute_video;
    case V3C_PVD:
      return Component::packed_video;
    default:
      return std::nullopt;
  }
}

uint64_t FrameStats::total() const {
  uint64_t t = 0;
  for (uint64_t b : bits) t += b;
  return t;
}

uint64_t GroupStats::total() const {
  uint64_t t = 0;
  for (uint64_t b : bits) t += b;
  return t;
}

namespace {

// The scope and element names the analysis looks at.
enum class Role : uint8_t {
  none,
  units,
  nal_units,
  v3c_unit_header,
  nal_unit_header,
  atlas_tile_header,
  patch_information_data,
  ssvu_v3c_unit_size,
  vuh_unit_type,
  vuh_atlas_id,
  vuh_attribute_index,
  vuh_map_index,
  nal_size,  // ssnu_nal_unit_size, nal_unit_length
  nal_unit_type,
  emulation_prevention_three_byte,
  trailing_bit,       // rbsp_stop_one_bit, rbsp_alignment_zero_bit
  frm_order_cnt_lsb,  // of an atlas tile, submesh or displacement layer
  ath_id,
  ath_type,
  asps_vdmc_extension_present_flag,
  atdu_patch_mode,
  lod_idx,  // mdu_lod_idx, imdu_lod_idx
};

Role role_of_text(std::string_view n) {
  static const std::unordered_map<std::string_view, Role> kRoles{
      {"units", Role::units},
      {"nal_units", Role::nal_units},
      {"v3c_unit_header", Role::v3c_unit_header},
      {"nal_unit_header", Role::nal_unit_header},
      {"atlas_tile_header", Role::atlas_tile_header},
      {"patch_information_data", Role::patch_information_data},
      {"ssvu_v3c_unit_size", Role::ssvu_v3c_unit_size},
      {"vuh_unit_type", Role::vuh_unit_type},
      {"vuh_atlas_id", Role::vuh_atlas_id},
      {"vuh_attribute_index", Role::vuh_attribute_index},
      {"vuh_map_index", Role::vuh_map_index},
      {"ssnu_nal_unit_size", Role::nal_size},
      {"nal_unit_length", Role::nal_size},
      {"nal_unit_type", Role::nal_unit_type},
      {"emulation_prevention_three_byte", Role::emulation_prevention_three_byte},
      {"rbsp_stop_one_bit", Role::trailing_bit},
      {"rbsp_alignment_zero_bit", Role::trailing_bit},
      {"ath_atlas_frm_order_cnt_lsb", Role::frm_order_cnt_lsb},
      {"smh_basemesh_frm_order_cnt_lsb", Role::frm_order_cnt_lsb},
      {"dh_displ_frm_order_cnt_lsb", Role::frm_order_cnt_lsb},
      {"ath_id", Role::ath_id},
      {"ath_type", Role::ath_type},
      {"asps_vdmc_extension_present_flag", Role::asps_vdmc_extension_present_flag},
      {"atdu_patch_mode", Role::atdu_patch_mode},
      {"mdu_lod_idx", Role::lod_idx},
      {"imdu_lod_idx", Role::lod_idx},
  };
  const auto it = kRoles.find(n);
  return it == kRoles.end() ? Role::none : it->second;
}

// The events' names are string literals: one lookup by address per event gives the name's role
// and one canonical address for its text (the same text may sit at several addresses), which
// the roll-up compares children by.
class NameTable {
 public:
  struct Info {
    Role role = Role::none;
    const char* canonical = nullptr;
  };
  const Info& operator()(const char* name) {
    // A direct-mapped cache in front of the map: a structure's few dozen names stay in it.
    const uint64_t hash = uint64_t{reinterpret_cast<uintptr_t>(name)} * 0x9E3779B97F4A7C15u;
    Slot& slot = cache_[hash >> (64 - kCacheBits)];
    if (slot.name == name) return *slot.info;
    auto it = by_address_.find(name);
    if (it == by_address_.end()) {
      const std::string_view text(name);
      auto [canonical, added] = by_text_.emplace(text, name);
      it = by_address_.emplace(name, Info{role_of_text(text), canonical->second}).first;
    }
    slot = Slot{name, &it->second};
    return it->second;
  }

 private:
  struct Slot {
    const char* name = nullptr;
    const Info* info = nullptr;
  };
  std::unordered_map<const char*, Info> by_address_;  // nodes never move: Info* stay valid
  std::unordered_map<std::string_view, const char*> by_text_;
  static constexpr unsigned kCacheBits = 8;
  std::array<Slot, size_t{1} << kCacheBits> cache_{};
};

// A direct-mapped cache of (parent, canonical name, kind) -> child in front of
// BitNode::child: one multiply and compare for the lookups that repeat element after element.
class ChildCache {
 public:
  BitNode* operator()(BitNode* parent, const char* name, BitNode::Kind kind) {
    const uint64_t h = (uint64_t{reinterpret_cast<uintptr_t>(parent)} * 0x9E3779B97F4A7C15u) ^
                       (uint64_t{reinterpret_cast<uintptr_t>(name)} * 0xC2B2AE3D27D4EB4Fu) ^
                       static_cast<uint64_t>(kind);
    Slot& slot = slots_[h >> (64 - kBits)];
    if (slot.parent == parent && slot.name == name && slot.kind == kind) return slot.child;
    BitNode* c = parent->child(name, kind);
    slot = Slot{parent, name, kind, c};
    return c;
  }

 private:
  struct Slot {
    BitNode* parent = nullptr;
    const char* name = nullptr;
    BitNode::Kind kind = BitNode::Kind::file;
    BitNode* child = nullptr;
  };
  static constexpr unsigned kBits = 12;
  std::array<Slot, size_t{1} << kBits> slots_{};
};

// Where an element's bits count in its unit and NAL unit.
enum class Part : uint8_t { none, size_field, header, payload };

struct Scope {
  const char* name = "";    // canonical (NameTable)
  BitNode* node = nullptr;  // null while the unit or NAL unit type is not known yet
  uint64_t start_bits = 0;  // total_bits when the scope opened
  bool counted = false;
  Role role = Role::none;
};

// A frame of a NAL sub-bitstream, in decoding order.
struct CodedFrame {
  int64_t order = 0;  // frame order count (its MSB derived from the LSB sequence)
  uint32_t cvs = 0;
  uint64_t bits = 0;
  uint64_t patches = 0;
  uint64_t submeshes = 0;
  bool irap = true;  // every NAL unit (picture) of the frame of an IRAP type
};

// BLA, IDR, CRA and the reserved IRAP types: 16..23 in HEVC and in the NAL sub-bitstreams.
constexpr bool is_irap(unsigned nal_unit_type) {
  return nal_unit_type >= 16 && nal_unit_type <= 23;
}

// One sub-bitstream: the frames of a NAL sub-bitstream (decoding order, sorted at the end), or
// of a video sub-bitstream (output order, as the pictures give it).
struct Track {
  Component component = Component::atlas;
  bool video = false;
  std::vector<CodedFrame> frames;
  uint64_t pending = 0;             // bits of NAL units waiting for the next frame
  uint64_t frames_before_unit = 0;  // video: frames of the earlier units of this track
  uint32_t last_lsb = 0;
  int64_t last_msb = 0;
};

using TrackKey = std::tuple<uint8_t, uint32_t, uint32_t, uint32_t>;

}  // namespace

struct BitAllocation::State {
  NameTable names;
  ChildCache children;
  std::vector<Scope> stack;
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
  bool unit_header = false;
  size_t unit_header_depth = 0;
  // The NAL unit being read.
  bool in_nal = false;
  size_t nal_depth = 0;
  bool nal_header = false;
  size_t nal_header_depth = 0;
  BitSplit nal_split;
  std::string nal_type;
  unsigned nal_type_value = 0;
  uint64_t nal_epb = 0;
  uint64_t nal_trailing = 0;
  std::optional<uint64_t> nal_frame;
  std::optional<std::pair<uint64_t, uint8_t>> nal_lsb;  // value, width
  std::optional<uint64_t> nal_tile;
  std::optional<uint64_t> nal_submesh;
  uint64_t nal_patches = 0;
  std::string nal_submesh_type;
  uint64_t ath_type = 0;
  // Patches: the mode of the patch being read.
  PatchModeStats* patch_mode = nullptr;  // of the patch being read (a node of `modes`)
  std::tuple<uint32_t, uint64_t, unsigned> patch_mode_key;  // its atlas, ath_type and mode
  std::map<uint32_t, bool> vdmc_atlas;  // asps_vdmc_extension_present_flag by atlas id
  int64_t patch_lod = -1;               // of the patch being read; -1: none coded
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
    Track& t = tracks[track_key()];
    t.component = component_of(unit.type).value_or(Component::atlas);
    t.video = is_video_unit(unit.type);
    unit_track = &t;
    return t;
  }
  Track* unit_track = nullptr;  // std::map nodes do not move

  // The NAL unit type table row of this unit type and NAL unit type, looked up once.
  NalTypeStats& nal_type_stats(uint8_t unit_type, unsigned nal_unit_type) {
    NalTypeStats*& cached = nal_type_cache[unit_type & 31u][nal_unit_type & 63u];
    if (!cached) cached = &nal_types[{unit_type, nal_unit_type}];
    return *cached;
  }
  std::array<std::array<NalTypeStats*, 64>, 32> nal_type_cache{};  // 5-bit and 6-bit types
};

BitAllocation::BitAllocation() : s_(std::make_unique<State>()), root_(std::make_unique<BitNode>()) {
  root_->name = "file";
  root_->kind = BitNode::Kind::file;
  root_->count = 1;
  s_->stack.push_back(Scope{"", root_.get(), 0, true, Role::none});
}

BitAllocation::~BitAllocation() = default;

void BitAllocation::begin(const Name& n) {
  State& s = *s_;
  const NameTable::Info& info = s.names(n.text);
  const Role role = info.role;
  Scope scope{info.canonical, nullptr, total_bits_, false, role};
  const size_t depth = s.depth();  // the new scope's depth
  if (depth == 1 && role == Role::units) {
    s.in_unit = true;
    s.unit_depth = depth;
    s.unit = UnitStats{};
    s.unit_track = nullptr;
    s.unit.index = n.count ? static_cast<uint64_t>(n.sub[0]) : 0;
    s.resolve_depth = depth;  // the unit type names its node
  } else if (s.in_unit && !s.in_nal && depth == s.unit_depth + 1 && role == Role::nal_units) {
    s.in_nal = true;
    s.nal_depth = depth;
    s.nal_split = {};
    s.nal_type.clear();
    s.nal_type_value = 0;
    s.nal_epb = s.nal_trailing = 0;
    s.nal_frame.reset();
    s.nal_lsb.reset();
    s.nal_tile.reset();
    s.nal_submesh.reset();
    s.nal_submesh_type.clear();
    s.nal_patches = 0;
    if (s.stack.back().node) s.resolve_depth = depth;  // the NAL unit type names its node
  } else {
    BitNode* parent = s.stack.back().node;
    if (parent) {
      scope.node = s.children(parent, info.canonical, BitNode::Kind::structure);
      scope.node->count++;
      scope.counted = true;
    }
    if (s.in_unit && !s.in_nal && depth == s.unit_depth + 1 && role == Role::v3c_unit_header) {
      s.unit_header = true;
      s.unit_header_depth = depth;
    }
    if (s.in_nal && depth == s.nal_depth + 1 && role == Role::nal_unit_header) {
      s.nal_header = true;
      s.nal_header_depth = depth;
    }
    if (s.in_nal && role == Role::atlas_tile_header) s.nal_tile = 0;
    if (role == Role::patch_information_data) s.patch_lod = -1;
  }
  s.stack.push_back(scope);
}

void BitAllocation::end() {
  State& s = *s_;
  if (s.stack.size() <= 1) return;
  if (s.resolve_depth == s.depth() - 1) {
    // The type never came (a truncated unit or NAL unit): its node is "unknown".
    const bool unit_level = s.resolve_depth == s.unit_depth && !s.in_nal;
    BitNode* parent = s.stack[s.resolve_depth - 1].node;
    if (parent) {
      BitNode* node =
          parent->child(std::string("unknown"),
                        unit_level ? BitNode::Kind::unit_type : BitNode::Kind::nal_unit_type);
      node->count++;
      s.stack[s.resolve_depth].node = node;
      for (const auto& d : s.deferred) {
        // A scope opened and closed again before the type (a truncated header) is gone: its
        // elements count in the node itself.
        BitNode* at =
            d.depth < s.stack.size() && s.stack[d.depth].node ? s.stack[d.depth].node : node;
        BitNode* e = at->child(d.name, BitNode::Kind::element);
        e->count++;
        e->bits += d.len;
      }
    }
    s.deferred.clear();
    s.resolve_depth = 0;
  }
  const Scope scope = s.stack.back();
  s.stack.pop_back();
  const uint64_t bits = total_bits_ - scope.start_bits;
  if (scope.node) scope.node->bits += bits;
  const size_t depth = s.depth();  // the closed scope's depth

  if (s.in_nal && depth == s.nal_depth) {
    s.in_nal = false;
    const uint64_t nal_bits = s.nal_split.bits();
    NalTypeStats& nt = s.nal_type_stats(s.unit.type, s.nal_type_value);
    if (nt.count == 0) {
      nt.unit_type = s.unit.type_name;
      nt.nal_unit_type = s.nal_type;
    }
    nt.count++;
    nt.split.add(s.nal_split);
    nt.emulation_prevention_bits += s.nal_epb;
    nt.trailing_bits += s.nal_trailing;
    s.unit.nal_units++;
    const uint32_t atlas = s.unit.atlas_id.value_or(0);
    if (!is_video_unit(s.unit.type)) {
      Track& t = s.track();
      if (s.nal_frame) {
        const uint64_t f = *s.nal_frame;
        if (f >= t.frames.size()) {
          CodedFrame frame;
          // BLA, GBLA, IDR and GIDR (16..25) restart the order count (a new coded sequence).
          const bool restart =
              t.frames.empty() || (s.nal_type_value >= 16 && s.nal_type_value <= 25);
          frame.cvs = t.frames.empty() ? 0 : t.frames.back().cvs + (restart ? 1 : 0);
          if (s.nal_lsb) {
            const auto [lsb, width] = *s.nal_lsb;
            const int64_t max_lsb = int64_t{1} << std::min<uint8_t>(width, 32);
            int64_t msb = 0;
            if (!restart) {
              msb = t.last_msb;
              const int64_t l = static_cast<int64_t>(lsb), prev = t.last_lsb;
              if (l < prev && prev - l >= max_lsb / 2) msb += max_lsb;
              if (l > prev && l - prev > max_lsb / 2) msb -= max_lsb;
            }
            t.last_msb = msb;
            t.last_lsb = static_cast<uint32_t>(lsb);
            frame.order = msb + static_cast<int64_t>(lsb);
          } else {
            frame.order = static_cast<int64_t>(t.frames.size());
          }
          t.frames.resize(f + 1);
          t.frames[f] = frame;
        }
        t.frames[f].bits += t.pending + nal_bits;
        t.frames[f].patches += s.nal_patches;
        t.frames[f].irap = t.frames[f].irap && is_irap(s.nal_type_value);
        if (s.nal_submesh) t.frames[f].submeshes++;
        t.pending = 0;
      } else {
        t.pending += nal_bits;
      }
      if (s.nal_tile) {
        TileStats& ts = s.tiles[{atlas, *s.nal_tile}];
        ts.atlas_id = atlas;
        ts.tile_id = *s.nal_tile;
        ts.layers++;
        ts.bits += nal_bits;
      }
      if (s.nal_submesh) {
        SubmeshStats& sm = s.submeshes[{atlas, *s.nal_submesh}];
        sm.atlas_id = atlas;
        sm.submesh_id = *s.nal_submesh;
        sm.layers++;
        sm.bits += nal_bits;
        if (!s.nal_submesh_type.empty()) sm.types[s.nal_submesh_type]++;
      }
    }
  } else if (s.in_nal && s.nal_header && depth == s.nal_header_depth) {
    s.nal_header = false;
  } else if (s.in_unit && s.unit_header && depth == s.unit_header_depth) {
    s.unit_header = false;
  } else if (s.in_unit && depth == s.unit_depth) {
    s.in_unit = false;
    UnitTypeStats& ut = by_unit_type_[s.unit.type];
    ut.name = s.unit.type_name;
    ut.units++;
    ut.split.add(s.unit.split);
    units_.push_back(s.unit);
  }
  if (scope.role == Role::patch_information_data) {
    if (s.patch_mode) s.patch_mode->bits += bits;
    const uint32_t atlas = s.unit.atlas_id.value_or(0);
    const bool attribute_tile =
        s.ath_type == P_TILE_ATTR || s.ath_type == I_TILE_ATTR || s.ath_type == SKIP_TILE_ATTR;
    if (s.vdmc_atlas[atlas] && !attribute_tile) {
      LodStats& l = s.lods[{atlas, s.patch_lod}];
      l.atlas_id = atlas;
      l.lod = s.patch_lod;
      l.patches++;
      l.bits += bits;
    }
  }
}

void BitAllocation::element(const Element& e) {
  State& s = *s_;
  total_bits_ += e.len;
  const size_t depth = s.depth() - 1;  // the depth of the scope holding the element
  const NameTable::Info& info = s.names(e.name.text);
  const char* name = info.canonical;
  const Role role = info.role;

  // Which part of its unit and NAL unit the element is.
  if (!s.in_unit) {
    s.stream_header_bits += e.len;
  } else {
    Part unit_part = Part::payload;
    if (depth == s.unit_depth && role == Role::ssvu_v3c_unit_size)
      unit_part = Part::size_field;
    else if (s.unit_header)
      unit_part = Part::header;
    if (unit_part == Part::size_field) s.unit.split.size_field_bits += e.len;
    if (unit_part == Part::header) s.unit.split.header_bits += e.len;
    if (unit_part == Part::payload) s.unit.split.payload_bits += e.len;
    if (s.unit_header) {
      if (role == Role::vuh_unit_type) {
        s.unit.type = static_cast<uint8_t>(e.value);
        s.unit.type_name = e.value_name ? e.value_name : "V3C_RSVD_" + std::to_string(e.value);
      } else if (role == Role::vuh_atlas_id) {
        s.unit.atlas_id = static_cast<uint32_t>(e.value);
      } else if (role == Role::vuh_attribute_index) {
        s.unit.attribute_index = static_cast<uint32_t>(e.value);
      } else if (role == Role::vuh_map_index) {
        s.unit.map_index = static_cast<uint32_t>(e.value);
      }
    }
    if (s.in_nal) {
      if (depth == s.nal_depth && role == Role::nal_size)
        s.nal_split.size_field_bits += e.len;
      else if (s.nal_header)
        s.nal_split.header_bits += e.len;
      else
        s.nal_split.payload_bits += e.len;
      if (s.nal_header && role == Role::nal_unit_type) {
        s.nal_type_value = static_cast<unsigned>(e.value);
        s.nal_type = e.value_name ? e.value_name : "NAL_TYPE_" + std::to_string(e.value);
      } else if (role == Role::emulation_prevention_three_byte) {
        s.nal_epb += e.len;
      } else if (role == Role::trailing_bit) {
        s.nal_trailing += e.len;
      } else if (role == Role::frm_order_cnt_lsb) {
        s.nal_lsb = {e.value, static_cast<uint8_t>(e.len)};
      } else if (role == Role::ath_id) {
        s.nal_tile = e.value;
      } else if (role == Role::ath_type) {
        s.ath_type = e.value;
      }
    }
    if (role == Role::lod_idx) s.patch_lod = static_cast<int64_t>(e.value);
    if (role == Role::asps_vdmc_extension_present_flag)
      s.vdmc_atlas[s.unit.atlas_id.value_or(0)] = e.value != 0;
    if (role == Role::atdu_patch_mode) {
      const uint32_t atlas = s.unit.atlas_id.value_or(0);
      const unsigned mode = static_cast<unsigned>(e.value);
      if (mode != 14) s.nal_patches++;  // 14: the end of the tile's patches
      // Patches of a tile mostly share their mode: the row is looked up when it changes.
      const std::tuple<uint32_t, uint64_t, unsigned> key{atlas, s.ath_type, mode};
      if (!s.patch_mode || key != s.patch_mode_key) {
        const char* mode_name = s.vdmc_atlas[atlas]
                                    ? vdmc_patch_mode_name(static_cast<unsigned>(s.ath_type), mode)
                                    : vpcc_patch_mode_name(s.ath_type, mode);
        const std::string mode_text = mode_name ? mode_name : "mode_" + std::to_string(mode);
        PatchModeStats& m = s.modes[{atlas, mode_text}];
        m.atlas_id = atlas;
        m.mode = mode_text;
        s.patch_mode = &m;
        s.patch_mode_key = key;
      }
      s.patch_mode->count++;
      s.patch_mode->bits += e.len;
    }
  }

  // The roll-up.
  if (s.resolve_depth) {
    s.deferred.push_back({depth, name, e.len});
    const bool unit_level = s.resolve_depth == s.unit_depth && !s.in_nal;
    const bool names_it = unit_level ? (s.unit_header && role == Role::vuh_unit_type)
                                     : (s.nal_header && role == Role::nal_unit_type);
    if (!names_it) return;
    BitNode* parent = s.stack[s.resolve_depth - 1].node;
    BitNode* node =
        parent->child(unit_level ? s.unit.type_name : s.nal_type,
                      unit_level ? BitNode::Kind::unit_type : BitNode::Kind::nal_unit_type);
    node->count++;
    s.stack[s.resolve_depth].node = node;
    for (size_t d = s.resolve_depth + 1; d < s.stack.size(); ++d) {
      s.stack[d].node = s.stack[d - 1].node->child(s.stack[d].name, BitNode::Kind::structure);
      s.stack[d].node->count++;
      s.stack[d].counted = true;
    }
    for (const auto& d : s.deferred) {
      BitNode* at = d.depth < s.stack.size() ? s.stack[d.depth].node : node;
      BitNode* el = at->child(d.name, BitNode::Kind::element);
      el->count++;
      el->bits += d.len;
    }
    s.deferred.clear();
    s.resolve_depth = 0;
    return;
  }
  BitNode* at = s.stack.back().node;
  if (!at) return;
  BitNode* el = s.children(at, name, BitNode::Kind::element);
  el->count++;
  el->bits += e.len;
}

void BitAllocation::attribute(std::string_view key, uint64_t value) {
  State& s = *s_;
  if (s.in_unit && !s.in_nal && s.depth() - 1 == s.unit_depth && key == "offset")
    s.unit.byte_offset = value;
  if (!s.in_nal) return;
  if (key == "atlas_frame_index" || key == "base_mesh_frame_index" ||
      key == "displacement_frame_index")
    s.nal_frame = value;
  else if (key == "submesh_id")
    s.nal_submesh = value;
}

void BitAllocation::attribute(std::string_view key, std::string_view value) {
  State& s = *s_;
  if (s.in_nal && key == "submesh_type") s.nal_submesh_type = std::string(value);
}

void BitAllocation::unit_done(const SampleStreamV3cUnit& ssu, const V3cParameterSet* vps) {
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
  const Status st = video_pictures(ssu.unit.video, pictures);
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
