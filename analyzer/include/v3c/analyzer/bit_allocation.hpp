// Where the bits of a V3C sample stream go: a sink over the parse events that rolls every
// element's bits up by unit type, NAL unit type, structure and element, and splits them by
// frame, video picture, patch mode, tile and submesh (docs/stats.md).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "v3c/analyzer/patch_tracker.hpp"
#include "v3c/analyzer/row_store.hpp"
#include "v3c/decoder/video/video_pictures.hpp"
#include "v3c/parser/vps_store.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/sink.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::analyzer {

namespace detail {
enum class Role : uint8_t;  // the names the bit allocation looks at (roll_up_names.hpp)
struct PairLink;            // a (structure node, event name) pair the events met (there too)
}  // namespace detail

// The names of scopes, elements and attributes the bit allocation reads for more than their
// bits (unit and NAL unit sizes and headers, order counts, tile and patch types, LoDs, mesh
// counts, a layer's frame and submesh), by text: each shall be a name the descriptors or the
// parser emit, which a test checks on the real streams.
std::vector<std::string_view> names_read();

// One node of the roll-up: a unit type, NAL unit type, structure or element.
struct BitNode {
  enum class Kind : uint8_t { file, unit_type, nal_unit_type, structure, element };
  std::string name;
  const char* key = nullptr;  // the canonical name it was made by, if any (compared by address)
  Kind kind = Kind::structure;
  uint64_t count = 0;
  uint64_t bits = 0;
  std::vector<std::unique_ptr<BitNode>> children;
  size_t next_hint = 0;  // where the next child looked up is likely to be (syntax repeats)

  // The child of that name and kind, made if new. `canonical_name` must outlive the tree and be
  // the one address of its text (the roll-up's name table gives it): children made by it are
  // compared by address alone. The other names children by text (the unit and NAL unit types).
  BitNode* child(const char* canonical_name, Kind child_kind);
  BitNode* child(const std::string& name, Kind child_kind);

 private:
  BitNode* add_child(std::string_view child_name, const char* child_key, Kind child_kind);
};
const char* to_string(BitNode::Kind k);

// Bits of a V3C unit or NAL unit: its size field, its header and the rest.
struct BitSplit {
  uint64_t size_field_bits = 0;
  uint64_t header_bits = 0;
  uint64_t payload_bits = 0;
  uint64_t bits() const { return size_field_bits + header_bits + payload_bits; }
  void add(const BitSplit& o) {
    size_field_bits += o.size_field_bits;
    header_bits += o.header_bits;
    payload_bits += o.payload_bits;
  }
};

// The frame components, in report order.
enum class Component : uint8_t {
  atlas,
  common_atlas,
  base_mesh,
  displacement,
  occupancy_video,
  geometry_video,
  attribute_video,
  packed_video
};
constexpr size_t kComponents = 8;
const char* to_string(Component c);
std::optional<Component> component_of(uint64_t unit_type);
// "V3C_AVD", or "V3C_RSVD_<code>" for a reserved code.
std::string unit_type_name(uint64_t unit_type);

struct UnitStats {
  uint64_t index = 0;
  uint8_t type = 0;         // vuh_unit_type (unit_type_name)
  bool type_known = false;  // false: the unit ends before its vuh_unit_type
  std::optional<uint32_t> atlas_id, attribute_index, map_index;
  uint64_t byte_offset = 0;
  BitSplit split;
  uint64_t nal_units = 0;
};

struct UnitTypeStats {
  std::string name;  // "V3C_AD"
  uint64_t units = 0;
  BitSplit split;
};

struct NalTypeStats {
  std::string unit_type, nal_unit_type;
  uint64_t count = 0;
  BitSplit split;
  uint64_t emulation_prevention_bits = 0;
  uint64_t trailing_bits = 0;
};

// The triangles and vertices an intra submesh codes: MPEG Edgebreaker's mesh_triangle_count,
// and its positions (mesh_position_start_count plus the fine and coarse residual counts; the
// MANIFEST's vertex counts of s1 and s4).
struct MeshCounts {
  uint64_t submeshes = 0;
  uint64_t triangles = 0;
  uint64_t vertices = 0;
  MeshCounts& operator+=(const MeshCounts& o) {
    submeshes += o.submeshes;
    triangles += o.triangles;
    vertices += o.vertices;
    return *this;
  }
};

struct FrameStats {
  uint64_t frame = 0;  // output order
  std::array<uint64_t, kComponents> bits{};
  std::array<bool, kComponents> present{};
  uint64_t patches = 0;    // patch data units of the atlas frame (end markers not counted)
  uint64_t submeshes = 0;  // submesh layers of the base-mesh frame
  // Those of them coded intra with MPEG Edgebreaker, with their triangles and vertices (inter
  // and skip submeshes keep their reference's connectivity; Draco geometry is not parsed).
  MeshCounts intra_mesh;
  // The counts of every submesh of the frame that are known: those coded intra, and those of
  // inter and skip submeshes, carried from their submesh's last intra layer in decoding order.
  MeshCounts mesh;
  // Patch coherence (PatchTracker), summed over the atlases.
  uint64_t new_patches = 0;
  uint64_t carried_patches = 0;
  // Every component's coded frame (atlas, base-mesh, displacement frame, video picture) an
  // intra random access point (IRAP NAL unit types): a group of frames starts here.
  bool random_access = true;
  std::optional<uint64_t> frame_area, covered_area;                      // geometry atlas
  std::optional<uint64_t> attribute_frame_area, attribute_covered_area;  // V-DMC texture
  uint64_t total() const;
};

// Frames from one random access point to the next (output order).
struct GroupStats {
  uint64_t first_frame = 0;
  uint64_t frames = 0;
  std::array<uint64_t, kComponents> bits{};
  uint64_t total() const;
};

// Patches of a V-DMC atlas by level of detail (mdu_lod_idx, imdu_lod_idx; merge and skip
// patches code none and count as "inherited", lod -1).
struct LodStats {
  uint32_t atlas_id = 0;
  int64_t lod = 0;
  uint64_t patches = 0;
  uint64_t bits = 0;
};

struct PictureStats {
  uint64_t unit = 0;
  uint8_t unit_type = 0;
  std::optional<uint32_t> atlas_id, attribute_index, map_index;
  video::VideoPicture picture;
  uint64_t frame = 0;
};

struct PatchModeStats {
  uint32_t atlas_id = 0;
  std::string mode;
  uint64_t count = 0;
  uint64_t bits = 0;
};

struct TileStats {
  uint32_t atlas_id = 0;
  uint64_t tile_id = 0;
  uint64_t layers = 0;
  uint64_t bits = 0;
};

struct SubmeshStats {
  uint32_t atlas_id = 0;
  uint64_t submesh_id = 0;
  uint64_t layers = 0;
  uint64_t bits = 0;
  std::map<std::string, uint64_t> types;  // "I", "P", "SKIP"
};

// How the parse went: whether every unit parsed to its end, and the diagnostics by severity.
struct ParseOutcome {
  bool complete = true;       // no framing failure and no unit failed
  uint64_t failed_units = 0;  // units whose payload failed
  uint64_t errors = 0;        // diagnostics of severity error
  uint64_t warnings = 0;
  uint64_t infos = 0;
};

class BitAllocation final : public Sink {
 public:
  // `paging`: how the rows page (tests page often to check that paging changes nothing).
  explicit BitAllocation(RowPaging paging = {});
  ~BitAllocation() override;

  void begin(const Name& n) override;
  void end() override;
  void element(const Element& e) override;
  void attribute(std::string_view key, uint64_t value) override;
  void attribute(std::string_view key, std::string_view value) override;
  void diagnostic(const Diagnostic& d) override;

  // After the parser has read a unit (its events already seen): the pictures of a video unit.
  // `vps` is the unit's active VPS where known. A video unit whose pictures cannot be told
  // apart counts as one block of its component (with the reason in `warnings`). The video
  // parameter sets are read within `limits`.
  void unit_done(const SampleStreamV3cUnit& unit, const V3cParameterSet* vps,
                 const Limits& limits = {});
  // After the last unit: frames in output order, pending bits placed.
  void finish(uint64_t file_bytes);

  uint64_t total_bits() const { return total_bits_; }
  uint64_t file_bytes() const { return file_bytes_; }
  const ParseOutcome& parse_outcome() const { return outcome_; }
  // A unit failed (`fatal`: the failure ended the stream).
  void unit_failed(bool fatal) {
    outcome_.complete = false;
    outcome_.failed_units += fatal ? 0 : 1;
  }
  uint64_t sample_stream_header_bits() const { return stream_header_bits_; }
  uint64_t non_frame_bits() const { return non_frame_bits_; }
  const BitNode& tree() const { return *root_; }  // complete after finish()
  // The rows, one per unit, frame and picture (paged: memory does not grow with the stream).
  const RowStore<UnitStats>& units() const { return units_; }
  const std::map<uint8_t, UnitTypeStats>& by_unit_type() const { return by_unit_type_; }
  std::vector<NalTypeStats> by_nal_unit_type() const;
  const RowStore<FrameStats>& frames() const { return frames_; }
  std::array<bool, kComponents> components_present() const;
  const RowStore<PictureStats>& pictures() const { return pictures_; }
  std::vector<PatchModeStats> patch_modes() const;
  std::vector<TileStats> tiles() const;
  std::vector<SubmeshStats> submeshes() const;
  // The groups of frames, in order, made from the frames as they are visited (no list kept).
  void for_each_group(const std::function<void(const GroupStats&)>& visit) const;
  std::vector<LodStats> lods() const;
  const PatchTracker& patch_tracker() const { return patches_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void add_patch_coherence();  // finish(): the tracker's figures into frames_
  FrameStats& frame_row(uint64_t rank);
  // The events the fast paths of begin(), end() and element() leave (bit_allocation.cpp).
  void begin_new(const Name& n);  // a structure the prediction missed
  void begin_other(const Name& n);
  void end_other();
  void element_new(const Element& e);  // an element the prediction missed
  void element_other(const Element& e);
  void element_role(const Element& e, detail::Role role);  // what an element of a role tells
  // The roles that look up rows or names, out of element_role()'s way.
  void element_unit_type(const Element& e);
  void element_patch_mode(const Element& e);

  void refresh();  // fast_node_ again, after in_unit or resolve_depth changed

  struct State;
  std::unique_ptr<State> s_;
  // What element()'s fast path reads, here rather than in State, one load nearer. fast_node_:
  // the node of the innermost scope where the events' fast paths apply, else null: in a unit
  // whose node is known, in a NAL unit whose type is known or outside NAL units. Set again by
  // refresh() and by the fast paths as they push and pop. The header bits of units and NAL
  // units are their header scopes' bits, and their payload bits what is left of their bits at
  // their end: an element on a fast path only counts in its link. last_element_: the link of
  // the last element on the fast paths, whose next link is the prediction.
  BitNode* fast_node_ = nullptr;
  detail::PairLink* last_element_ = nullptr;
  std::unique_ptr<BitNode> root_;
  RowStore<UnitStats> units_;
  std::map<uint8_t, UnitTypeStats> by_unit_type_;  // by vuh_unit_type
  RowStore<FrameStats> frames_;
  RowStore<PictureStats> pictures_;
  PatchTracker patches_;
  std::vector<std::string> warnings_;
  uint64_t total_bits_ = 0;
  uint64_t file_bytes_ = 0;
  ParseOutcome outcome_;
  uint64_t stream_header_bits_ = 0;
  uint64_t non_frame_bits_ = 0;
};

}  // namespace v3c::analyzer
