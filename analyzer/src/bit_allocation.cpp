// The events of the bit allocation sink: the roll-up tree and the per-unit, per-NAL-unit and
// per-patch counts (bit_allocation.hpp).
#include <string_view>

#include "bit_allocation_state.hpp"
#include "v3c/syntax/atlas/vdmc_patches.hpp"
#include "v3c/syntax/atlas/vpcc_patches.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/v3c/names.hpp"

namespace v3c::analyzer {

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

std::string unit_type_name(uint64_t unit_type) {
  const char* name = names::v3c_unit_type(unit_type);
  return name ? name : "V3C_RSVD_" + std::to_string(unit_type);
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

using detail::CodedFrame;
using detail::NameTable;
using detail::Role;
using detail::Scope;
using detail::Track;
using detail::TrackKey;

BitAllocation::BitAllocation(RowPaging paging)
    // Default-initialized: every member has its initializer, and value-initializing would zero
    // the State's 440 KiB of caches once more before them.
    : s_(std::make_unique_for_overwrite<State>()),
      root_(std::make_unique<BitNode>()),
      units_(paging),
      frames_(paging),
      pictures_(paging),
      patches_(PatchTracker::Options{false, false, paging}) {
  s_->paging = paging;
  root_->name = "file";
  root_->kind = BitNode::Kind::file;
  root_->count = 1;
  s_->stack.push_back(Scope{"", root_.get(), 0, Role::file});  // ends take the slow path
  last_element_ = s_->elements.start();
}

BitAllocation::~BitAllocation() = default;

void BitAllocation::refresh() {
  const State& s = *s_;
  fast_node_ = s.in_unit && s.resolve_depth == 0 ? s.stack.back().node : nullptr;
}

void BitAllocation::begin(const Name& n) {
  State& s = *s_;
  // The common case first: a structure of no role in a unit whose node is known, the one that
  // came after the last structure the last time, and room on the stack. It calls nothing, so
  // that it saves no registers. The prediction's parent is never null, so it fails where the
  // fast paths do not apply (no fast node).
  detail::PairLink* p = s.last_scope->next;
  if (p->matches(fast_node_, n.text) && p->node && s.stack.has_room()) [[likely]] {
    p->node->count++;
    s.stack.push_unchecked(Scope{p->node->key, p->node, total_bits_, Role::none});
    fast_node_ = p->node;
    s.last_scope = p;
    return;
  }
  if (!fast_node_) return begin_other(n);
  begin_new(n);
}

[[gnu::noinline]] void BitAllocation::begin_new(const Name& n) {
  State& s = *s_;
  // The prediction missed, or it is a scope of a role, or the stack is full.
  detail::PairLink* link = s.last_scope->next;
  if (!link->matches(fast_node_, n.text)) {
    link = s.last_scope->other;
    if (!link->matches(fast_node_, n.text)) link = &s.scope_link(fast_node_, n.text);
    s.last_scope->learn(link);
  }
  s.last_scope = link;
  if (!link->node) return begin_other(n);  // a scope of a role
  link->node->count++;
  s.stack.push_back(Scope{link->node->key, link->node, total_bits_, Role::none});
  fast_node_ = link->node;
}

void BitAllocation::begin_other(const Name& n) {
  State& s = *s_;
  const NameTable::Info& info = s.names(n.text);
  const Role role = info.role;
  Scope scope{info.canonical, nullptr, total_bits_, role};
  const size_t depth = s.depth();  // the new scope's depth
  if (depth == 1 && role == Role::units) {
    s.in_unit = true;
    s.unit_depth = depth;
    s.unit = UnitStats{};
    s.unit_type_name = &State::kNoName;
    s.unit_track = nullptr;
    s.unit.index = n.count ? static_cast<uint64_t>(n.sub[0]) : 0;
    s.resolve_depth = depth;  // the unit type names its node
  } else if (s.in_unit && !s.in_nal && depth == s.unit_depth + 1 && role == Role::nal_units) {
    s.in_nal = true;
    s.nal_depth = depth;
    s.nal_split = {};
    s.nal_type_known = false;
    s.nal_type_name = nullptr;
    s.nal_type_value = 0;
    s.nal_epb = s.nal_trailing = 0;
    s.nal_frame.reset();
    s.nal_lsb.reset();
    s.nal_tile.reset();
    s.nal_submesh.reset();
    s.nal_submesh_type.clear();
    s.nal_patches = 0;
    s.nal_intra_mesh.reset();
    if (s.stack.back().node) s.resolve_depth = depth;  // the NAL unit type names its node
  } else {
    BitNode* parent = s.stack.back().node;
    if (parent) {
      scope.node = s.children(parent, info.canonical, BitNode::Kind::structure);
      scope.node->count++;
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
  refresh();
}

void BitAllocation::end() {
  State& s = *s_;
  // The common case first: a structure of no role, whose end changes nothing but its bits (the
  // stream, the units and NAL units, which wait for their types, their headers and patches
  // have roles).
  if (const Scope& top = s.stack.back(); top.role == Role::none) {
    if (top.node) top.node->bits += total_bits_ - top.start_bits;
    s.stack.pop_back();
    if (fast_node_) fast_node_ = s.stack.back().node;  // still in the same unit
    return;
  }
  end_other();
}

void BitAllocation::end_other() {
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
    s.nal_split.payload_bits = bits - s.nal_split.size_field_bits - s.nal_split.header_bits;
    const uint64_t nal_bits = bits;
    NalTypeStats& nt = s.nal_type_stats(s.unit.type, s.nal_type_value);
    if (nt.count == 0) {
      nt.unit_type = *s.unit_type_name;
      nt.nal_unit_type = s.nal_type_known ? s.nal_type_text() : std::string();
    }
    nt.count++;
    nt.split.add(s.nal_split);
    nt.emulation_prevention_bits += s.nal_epb;
    nt.trailing_bits += s.nal_trailing;
    s.unit.nal_units++;
    const uint32_t atlas = s.unit.atlas_id.value_or(0);
    if (!is_video_unit(s.unit.type)) {
      Track& t = s.track();
      const bool mesh_unit = s.unit.type == V3C_BMD || s.unit.type == V3C_ADD;
      if (s.nal_frame) {
        const uint64_t f = *s.nal_frame;
        if (f >= t.frames.size()) {
          CodedFrame frame;
          // BLA, GBLA, IDR and GIDR (BLA and IDR in the mesh sub-bitstreams) restart the order
          // count: a new coded sequence.
          const bool restart =
              t.frames.empty() || (mesh_unit ? mesh_restarts_order_count(s.nal_type_value)
                                             : restarts_order_count(s.nal_type_value));
          frame.cvs = t.frames.empty() ? 0 : t.frames.back().cvs + (restart ? 1 : 0);
          if (s.nal_lsb) {
            const auto [lsb, width] = *s.nal_lsb;
            frame.order = t.order.start(static_cast<uint32_t>(lsb), width, restart, 0).order;
          } else {
            frame.order = static_cast<int64_t>(t.frames.size());
          }
          t.frames.resize(f + 1);
          t.frames[f] = frame;
        }
        CodedFrame& cf = t.frames[f];  // one row: one page lookup
        cf.bits += t.pending + nal_bits;
        cf.patches += s.nal_patches;
        cf.irap = cf.irap && (mesh_unit ? is_mesh_irap_nal_unit(s.nal_type_value)
                                        : is_irap_nal_unit(s.nal_type_value));
        if (s.nal_submesh) cf.submeshes++;
        if (s.nal_intra_mesh) cf.intra += *s.nal_intra_mesh;
        if (s.nal_submesh && s.unit.type == V3C_BMD) {
          const std::pair<uint32_t, uint64_t> key{atlas, *s.nal_submesh};
          if (s.nal_intra_mesh) {
            s.last_intra_mesh[key] = *s.nal_intra_mesh;
            cf.mesh += *s.nal_intra_mesh;
          } else if (const auto it = s.last_intra_mesh.find(key); it != s.last_intra_mesh.end()) {
            cf.mesh += it->second;  // an inter or skip submesh: its reference's connectivity
          }
        }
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
    s.nal_split.header_bits += bits;
  } else if (s.in_unit && s.unit_header && depth == s.unit_header_depth) {
    s.unit_header = false;
    s.unit.split.header_bits += bits;
  } else if (s.in_unit && depth == s.unit_depth) {
    s.in_unit = false;
    s.unit.split.payload_bits = bits - s.unit.split.size_field_bits - s.unit.split.header_bits;
    UnitTypeStats& ut = by_unit_type_[s.unit.type];
    ut.name = *s.unit_type_name;
    ut.units++;
    ut.split.add(s.unit.split);
    units_.push_back(s.unit);
  }
  if (scope.role == Role::patch_information_data) {
    if (s.patch_mode) s.patch_mode->bits += bits;
    const uint32_t atlas = s.unit.atlas_id.value_or(0);
    const bool attribute_tile =
        s.ath_type == P_TILE_ATTR || s.ath_type == I_TILE_ATTR || s.ath_type == SKIP_TILE_ATTR;
    if (s.vdmc_atlas[atlas & 63] && !attribute_tile) {
      LodStats& l = s.lods[{atlas, s.patch_lod}];
      l.atlas_id = atlas;
      l.lod = s.patch_lod;
      l.patches++;
      l.bits += bits;
    }
  }
  refresh();
}

void BitAllocation::element(const Element& e) {
  total_bits_ += e.len;
  // The common case first: in a unit whose node is known, the element that came after the last
  // element the last time (its unit's and NAL unit's header and payload bits are counted at
  // their ends). Its bits go to its node; an element of a role then tells what it tells.
  detail::PairLink* p = last_element_->next;
  if (p->matches(fast_node_, e.name.text)) [[likely]] {
    last_element_ = p;
    p->add(e.len);
    if (p->role != Role::none) element_role(e, p->role);
    return;
  }
  if (!fast_node_) return element_other(e);
  element_new(e);
}

[[gnu::noinline]] void BitAllocation::element_new(const Element& e) {
  State& s = *s_;
  detail::PairLink* link = last_element_->other;
  if (!link->matches(fast_node_, e.name.text)) link = &s.element_link(fast_node_, e.name.text);
  last_element_->learn(link);
  last_element_ = link;
  link->add(e.len);
  if (link->role != Role::none) element_role(e, link->role);
}

void BitAllocation::element_role(const Element& e, detail::Role role) {
  State& s = *s_;
  // What the element of a role tells, where it tells it: the unit header, the NAL unit (its
  // header, its counts, the tile or submesh it is of) and the patches.
  switch (role) {
    case Role::vuh_unit_type:
      element_unit_type(e);
      break;
    case Role::vuh_atlas_id:
      if (s.unit_header) s.unit.atlas_id = static_cast<uint32_t>(e.value);
      break;
    case Role::vuh_attribute_index:
      if (s.unit_header) s.unit.attribute_index = static_cast<uint32_t>(e.value);
      break;
    case Role::vuh_map_index:
      if (s.unit_header) s.unit.map_index = static_cast<uint32_t>(e.value);
      break;
    case Role::nal_unit_type:
      if (s.in_nal && s.nal_header) {
        s.nal_type_value = static_cast<unsigned>(e.value);
        s.nal_type_known = true;
        s.nal_type_name = e.value_name;
      }
      break;
    case Role::emulation_prevention_three_byte:
      if (s.in_nal) s.nal_epb += e.len;
      break;
    case Role::trailing_bit:
      if (s.in_nal) s.nal_trailing += e.len;
      break;
    case Role::frm_order_cnt_lsb:
      if (s.in_nal) s.nal_lsb = {e.value, static_cast<uint8_t>(e.len)};
      break;
    case Role::ath_id:
      if (s.in_nal) s.nal_tile = e.value;
      break;
    case Role::ath_type:
      if (s.in_nal) s.ath_type = e.value;
      break;
    case Role::mesh_triangle_count:
      if (s.in_nal) s.nal_intra_mesh = MeshCounts{1, e.value, 0};
      break;
    case Role::mesh_position_count:
      if (s.in_nal && s.nal_intra_mesh) s.nal_intra_mesh->vertices += e.value;
      break;
    case Role::lod_idx:
      s.patch_lod = static_cast<int64_t>(e.value);
      break;
    case Role::asps_vdmc_extension_present_flag:
      s.vdmc_atlas[s.unit.atlas_id.value_or(0) & 63] = e.value != 0;
      break;
    case Role::atdu_patch_mode:
      element_patch_mode(e);
      break;
    default:
      break;
  }
}

[[gnu::noinline]] void BitAllocation::element_unit_type(const Element& e) {
  State& s = *s_;
  if (!s.unit_header) return;
  s.unit.type = static_cast<uint8_t>(e.value);
  s.unit.type_known = true;
  s.unit_type_name = &s.unit_type_text(e.value);
}

[[gnu::noinline]] void BitAllocation::element_patch_mode(const Element& e) {
  State& s = *s_;
  const uint32_t atlas = s.unit.atlas_id.value_or(0);
  const unsigned mode = static_cast<unsigned>(e.value);
  if (mode != 14) s.nal_patches++;  // 14: the end of the tile's patches
  // The row, by the values that name the mode.
  const bool vdmc = s.vdmc_atlas[atlas & 63];
  s.patch_mode = s.patch_mode_rows(State::PatchModeKey{atlas, mode, vdmc, s.ath_type}, [&] {
    const char* mode_name = vdmc ? vdmc_patch_mode_name(static_cast<unsigned>(s.ath_type), mode)
                                 : vpcc_patch_mode_name(s.ath_type, mode);
    const std::string mode_text = mode_name ? mode_name : "mode_" + std::to_string(mode);
    PatchModeStats& m = s.modes[{atlas, mode_text}];
    m.atlas_id = atlas;
    m.mode = mode_text;
    return &m;
  });
  s.patch_mode->count++;
  s.patch_mode->bits += e.len;
}

void BitAllocation::element_other(const Element& e) {
  State& s = *s_;
  const size_t depth = s.depth() - 1;  // the depth of the scope holding the element
  const NameTable::Info& info = s.names(e.name.text);
  const char* name = info.canonical;
  const Role role = info.role;

  // The size fields of its unit and NAL unit (their headers and payloads are counted at their
  // ends).
  if (!s.in_unit) {
    s.stream_header_bits += e.len;
  } else {
    if (depth == s.unit_depth && role == Role::ssvu_v3c_unit_size)
      s.unit.split.size_field_bits += e.len;
    if (s.in_nal && depth == s.nal_depth && role == Role::nal_size)
      s.nal_split.size_field_bits += e.len;
    if (role != Role::none && role != Role::ssvu_v3c_unit_size && role != Role::nal_size)
      element_role(e, role);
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
        unit_level
            ? s.type_node(parent, true, s.unit.type, [&] { return *s.unit_type_name; })
            : s.type_node(parent, false, s.nal_type_value, [&] { return s.nal_type_text(); });
    node->count++;
    s.stack[s.resolve_depth].node = node;
    for (size_t d = s.resolve_depth + 1; d < s.stack.size(); ++d) {
      s.stack[d].node = s.children(s.stack[d - 1].node, s.stack[d].name, BitNode::Kind::structure);
      s.stack[d].node->count++;
    }
    for (const auto& d : s.deferred) {
      BitNode* at = d.depth < s.stack.size() ? s.stack[d.depth].node : node;
      BitNode* el = s.children(at, d.name, BitNode::Kind::element);
      el->count++;
      el->bits += d.len;
    }
    s.deferred.clear();
    s.resolve_depth = 0;
    refresh();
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
  namespace k = detail::attribute_key;
  if (s.in_unit && !s.in_nal && s.depth() - 1 == s.unit_depth && key == k::offset)
    s.unit.byte_offset = value;
  if (!s.in_nal) return;
  if (key == k::atlas_frame_index || key == k::base_mesh_frame_index ||
      key == k::displacement_frame_index)
    s.nal_frame = value;
  else if (key == k::submesh_id)
    s.nal_submesh = value;
}

void BitAllocation::attribute(std::string_view key, std::string_view value) {
  State& s = *s_;
  if (s.in_nal && key == detail::attribute_key::submesh_type)
    s.nal_submesh_type = std::string(value);
}

void BitAllocation::diagnostic(const Diagnostic& d) {
  switch (d.severity) {
    case Severity::error:
      ++outcome_.errors;
      break;
    case Severity::warning:
      ++outcome_.warnings;
      break;
    case Severity::info:
      ++outcome_.infos;
      break;
  }
}

std::vector<std::string_view> names_read() {
  std::vector<std::string_view> names;
  for (const auto& [name, role] : detail::kRoleNames) names.push_back(name);
  for (std::string_view key : detail::attribute_key::all) names.push_back(key);
  return names;
}

}  // namespace v3c::analyzer
