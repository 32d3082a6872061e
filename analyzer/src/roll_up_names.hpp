// What the bit allocation looks up for every event: the role of a scope or element name, one
// canonical address per name text, and the roll-up child of a node by name (bit_allocation.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "v3c/analyzer/bit_allocation.hpp"

namespace v3c::analyzer::detail {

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
  mesh_triangle_count,
  mesh_position_count,  // mesh_position_start_count, fine and coarse residual counts
};

inline Role role_of_text(std::string_view n) {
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
      {"mesh_triangle_count", Role::mesh_triangle_count},
      {"mesh_position_start_count", Role::mesh_position_count},
      {"mesh_position_fine_residuals_count", Role::mesh_position_count},
      {"mesh_position_coarse_residuals_count", Role::mesh_position_count},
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
    if (slot.name == name) [[likely]]
      return *slot.info;
    return miss(slot, name);
  }

 private:
  struct Slot {
    const char* name = nullptr;
    const Info* info = nullptr;
  };
  // Out of line, so that the callers of the lookup above do not make room for the maps'.
  [[gnu::noinline]] const Info& miss(Slot& slot, const char* name) {
    auto it = by_address_.find(name);
    if (it == by_address_.end()) {
      const std::string_view text(name);
      auto [canonical, added] = by_text_.emplace(text, name);
      it = by_address_.emplace(name, Info{role_of_text(text), canonical->second}).first;
    }
    slot = Slot{name, &it->second};
    return it->second;
  }
  std::unordered_map<const char*, Info> by_address_;  // nodes never move: Info* stay valid
  std::unordered_map<std::string_view, const char*> by_text_;
  static constexpr unsigned kCacheBits = 11;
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

// The entries of the node caches. A scope's: its name's canonical address (the scope's name),
// and for a name of no role its roll-up node (null for the others: they take the slow path).
struct ScopeEntry {
  const BitNode* parent = nullptr;
  const char* name = nullptr;
  BitNode* node = nullptr;
  const char* canonical = nullptr;
};
// An element's: its roll-up node and its name's role.
struct ElementEntry {
  const BitNode* parent = nullptr;
  const char* name = nullptr;
  BitNode* node = nullptr;
  Role role = Role::none;
};

// A cache of (structure node, scope or element name as the event gives it) -> what the events
// need of the pair: one lookup, in one cache line, for most events, which are payload structures
// and elements repeating structure after structure.
template <class Entry>
class NodeCache {
 public:
  static_assert(sizeof(Entry) == 32, "two entries a cache line");
  struct alignas(64) Set : std::array<Entry, 2> {};  // one cache line
  // The entry of (parent, name), or null. Two ways a set, the one used last first: the few
  // hundred pairs of a stream's syntax would otherwise collide in pairs (a birthday bound) and
  // miss structure after structure.
  Entry* find(const BitNode* parent, const char* name) {
    Set& set = set_of(parent, name);
    if (set[0].parent == parent && set[0].name == name) [[likely]]
      return &set[0];
    if (set[1].parent == parent && set[1].name == name) {
      std::swap(set[0], set[1]);
      return &set[0];
    }
    return nullptr;
  }
  // The entry of (parent, name): a miss gives an empty entry, for the caller to fill.
  Entry& operator()(const BitNode* parent, const char* name) {
    if (Entry* hit = find(parent, name)) return *hit;
    Set& set = set_of(parent, name);
    set[1] = set[0];
    set[0] = Entry{};
    return set[0];
  }

 private:
  Set& set_of(const BitNode* parent, const char* name) {
    const uint64_t h = (uint64_t{reinterpret_cast<uintptr_t>(parent)} * 0x9E3779B97F4A7C15u) ^
                       (uint64_t{reinterpret_cast<uintptr_t>(name)} * 0xC2B2AE3D27D4EB4Fu);
    return sets_[h >> (64 - kBits)];
  }
  static constexpr unsigned kBits = 11;
  std::array<Set, size_t{1} << kBits> sets_{};
};

}  // namespace v3c::analyzer::detail
