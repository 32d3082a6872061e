// What the bit allocation looks up for every event: the role of a scope or element name, one
// canonical address per name text, and the roll-up child of a node by name (bit_allocation.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <iterator>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "flat_index.hpp"
#include "v3c/analyzer/bit_allocation.hpp"

namespace v3c::analyzer::detail {

// The scope and element names the analysis looks at.
enum class Role : uint8_t {
  none,
  file,  // the scope of the whole stream, around the units (no name has it)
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

// The names of the roles, as the descriptors emit them.
inline constexpr std::pair<std::string_view, Role> kRoleNames[] = {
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

// The attributes (facts the syntax layer and the parser add to a unit or layer) it reads.
namespace attribute_key {
inline constexpr std::string_view offset = "offset";  // of a unit
inline constexpr std::string_view atlas_frame_index = "atlas_frame_index";
inline constexpr std::string_view base_mesh_frame_index = "base_mesh_frame_index";
inline constexpr std::string_view displacement_frame_index = "displacement_frame_index";
inline constexpr std::string_view submesh_id = "submesh_id";
inline constexpr std::string_view submesh_type = "submesh_type";
inline constexpr std::string_view all[] = {
    offset,     atlas_frame_index, base_mesh_frame_index, displacement_frame_index,
    submesh_id, submesh_type};
}  // namespace attribute_key

inline Role role_of_text(std::string_view n) {
  static const std::unordered_map<std::string_view, Role> kRoles(std::begin(kRoleNames),
                                                                 std::end(kRoleNames));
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

// (parent, canonical name, kind) -> child, in front of BitNode::child: one hash and compare
// for the lookups of the slow paths.
class ChildCache {
 public:
  BitNode* operator()(BitNode* parent, const char* name, BitNode::Kind kind) {
    return index_(Key{parent, name, kind}, [&] { return parent->child(name, kind); });
  }

 private:
  struct Key {
    const BitNode* parent = nullptr;
    const char* name = nullptr;
    BitNode::Kind kind = BitNode::Kind::file;
    uint64_t hash() const {
      return mix_hash(reinterpret_cast<uintptr_t>(parent),
                      reinterpret_cast<uintptr_t>(name) * 8 + static_cast<uint64_t>(kind));
    }
    bool operator==(const Key&) const = default;
  };
  FlatIndex<Key, BitNode*> index_;
};

// One (structure node, event name) pair the events met, at an address that never changes:
// what the fast paths of the events need of it, and the two pairs of the same kind (scope or
// element) that came after it the last times, which the events predict and check. Events
// repeat structure after structure, so the prediction mostly holds and spares the index; the
// second guess covers an element repeated a number of times and then followed by another.
// An element's count and bits gather here, in the one cache line the fast path touches, and
// go to its node at the end (PairTable::flush).
struct alignas(64) PairLink {
  const BitNode* parent = nullptr;
  const char* name = nullptr;  // as the event gives it
  PairLink* next = nullptr;    // never null: a table's start link when nothing came yet
  uint64_t count = 0;
  uint64_t bits = 0;
  Role role = Role::none;     // its name's role
  BitNode* node = nullptr;    // its roll-up node; null for a scope of a role
  PairLink* other = nullptr;  // the guess before `next`; never null either
  bool matches(const BitNode* p, const char* n) const { return parent == p && name == n; }
  void add(uint64_t len) {  // an element of the pair
    count++;
    bits += len;
  }
  // `after` came after this link: the latest first.
  void learn(PairLink* after) {
    if (after == next) return;
    other = next;
    next = after;
  }
};

// The pairs of one kind, found by (parent, name) in a FlatIndex when the prediction fails.
class PairTable {
 public:
  PairTable() {
    start_.parent = &kNoParent;  // matches no node: a prediction of the start link always fails
    start_.next = start_.other = &start_;
  }
  PairTable(const PairTable&) = delete;
  PairTable& operator=(const PairTable&) = delete;

  // The link before the first event: its prediction fails.
  PairLink* start() { return &start_; }
  // The counts and bits gathered in the links into their nodes.
  void flush() {
    for (PairLink& link : links_) {
      if (!link.node) continue;
      link.node->count += link.count;
      link.node->bits += link.bits;
      link.count = link.bits = 0;
    }
  }
  // The link of (parent, name), made by fill(link) if new (parent, name and next set).
  template <class Fill>
  PairLink& operator()(const BitNode* parent, const char* name, Fill&& fill) {
    return *index_(Key{parent, name}, [&] {
      PairLink& link = links_.emplace_back();
      link.parent = parent;
      link.name = name;
      link.next = link.other = &start_;
      fill(link);
      return &link;
    });
  }

 private:
  struct Key {
    const BitNode* parent = nullptr;
    const char* name = nullptr;
    uint64_t hash() const {
      return mix_hash(reinterpret_cast<uintptr_t>(parent), reinterpret_cast<uintptr_t>(name));
    }
    bool operator==(const Key&) const = default;
  };
  inline static const BitNode kNoParent{};
  PairLink start_;
  std::deque<PairLink> links_;
  FlatIndex<Key, PairLink*> index_;
};

}  // namespace v3c::analyzer::detail
