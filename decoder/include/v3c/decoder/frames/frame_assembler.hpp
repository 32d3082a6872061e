// Frame assembly: the units of a V3C stream in, for each atlas its frames in output order out,
// each with what belongs to it across the sub-bitstreams: the decoded atlas frame (tiles and
// patches), the base-mesh frame's submesh layers, the displacement frame's layers and, of every
// video sub-bitstream, its picture(s).
//
// Components are matched by output order, as V3C composes them: the k-th atlas frame in output
// order goes with the k-th base-mesh and displacement frames in output order and the k-th
// picture of each video sub-bitstream (the pictures k * maps .. k * maps + maps - 1 of a
// geometry or attribute video that carries its maps in one stream, one a map). Frames leave
// when every component the atlas's VPS announces (and every one the stream carries) has given
// its part, or at the end of the stream; what is missing or left over is a diagnostic. A
// base-mesh or displacement unit ends its last frame (a frame does not span units).
//
// Memory: the units a frame in flight refers to, reorder buffers of the largest decoded frame
// buffer, and at most 64 atlas frames waiting for a lagging component (past that, the component
// is taken as missing from the oldest); a stream of any length streams through.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "v3c/decoder/atlas/atlas_decoder.hpp"
#include "v3c/decoder/basemesh/decoded_base_mesh.hpp"
#include "v3c/decoder/displacement/decoded_displacement.hpp"
#include "v3c/decoder/video/video_pictures.hpp"
#include "v3c/parser/stream.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::decoder {

// A video sub-bitstream of an atlas.
struct VideoComponent {
  uint8_t unit_type = 0;  // V3C_OVD, V3C_GVD, V3C_AVD, V3C_PVD
  uint8_t attribute_index = 0;
  uint8_t map_index = 0;
  bool auxiliary = false;
  auto operator<=>(const VideoComponent&) const = default;
};
std::string describe(const VideoComponent& c);

// The parameter sets a layer activates, as they were when it came: for a submesh layer the BMSPS
// and BMFPS, for a displacement layer the DSPS and DFPS.
struct SubmeshLayerSets {
  std::shared_ptr<const BaseMeshSequenceParameterSet> sps;
  std::shared_ptr<const BaseMeshFrameParameterSet> fps;
};
struct DisplacementLayerSets {
  std::shared_ptr<const DisplSequenceParameterSet> sps;
  std::shared_ptr<const DisplFrameParameterSet> fps;
};

// A NAL unit of a base-mesh or displacement frame: a submesh layer or a displacement layer,
// kept alive (its unit and bytes) for as long as the frame is held.
struct FrameLayer {
  UnitRef unit;
  size_t nal_index = 0;
  uint32_t id = 0;                     // smh_id (the submesh id) or dh_displ_id
  uint32_t type = 0;                   // smh_type or dh_type
  SubmeshLayerSets base_mesh;          // of a submesh layer; null where a set was not received
  DisplacementLayerSets displacement;  // of a displacement layer
  const NalUnit& nal() const { return unit->unit.nal_stream.nal_units[nal_index]; }
};

// A base-mesh or displacement frame.
struct MeshFrame {
  int64_t order = 0;  // its frame order count
  uint64_t frame_index = 0;
  std::vector<FrameLayer> layers;  // in decoding order
  // A base-mesh frame with FrameAssembler::Options::decode_base_mesh: its decoded submeshes.
  std::shared_ptr<const DecodedBaseMeshFrame> decoded;
  // A displacement frame with FrameAssembler::Options::decode_displacements: its decoded layers.
  std::shared_ptr<const DecodedDisplacementFrame> displacements;
};

struct FramePicture {
  VideoComponent component;
  uint8_t map_index = 0;  // of the frame's maps, where the video interleaves them
  UnitRef unit;
  video::VideoPicture picture;  // its place in the unit: decode_index, output_index, POC, NAL units
};

struct AssembledFrame {
  uint32_t atlas_id = 0;
  uint64_t output_index = 0;  // its position among the atlas's frames in output order
  // The VPS of the atlas's units when the frame left (nullptr where the stream has none).
  std::shared_ptr<const V3cParameterSet> vps;
  std::shared_ptr<const DecodedAtlasFrame> atlas;  // nullptr where the atlas has no frame here
  std::optional<MeshFrame> base_mesh;
  std::optional<MeshFrame> displacement;
  std::vector<FramePicture> pictures;  // by component, then map
};

// What did not fit: a frame or layer that could not be decoded, or a component missing from a
// frame or left over (a layer or picture that could not be placed).
struct FrameDiagnostic {
  enum class Kind { decoding, assembly };
  Kind kind = Kind::assembly;
  std::string message;  // "atlas N: ..."
};

class FrameAssembler {
 public:
  struct Options {
    AtlasDecoder::Options atlas;  // placement_only for analysis
    // Base-mesh frames decoded as they come (in decoding order), into MeshFrame::decoded; a
    // failure is a diagnostic.
    bool decode_base_mesh = false;
    // Arithmetic-coded displacement frames decoded likewise, into MeshFrame::displacements.
    bool decode_displacements = false;
    Limits limits;  // of the video parameter sets read to group pictures, and of the decoders
  };
  FrameAssembler() : FrameAssembler(Options{}) {}
  explicit FrameAssembler(Options options);
  ~FrameAssembler();
  FrameAssembler(const FrameAssembler&) = delete;
  FrameAssembler& operator=(const FrameAssembler&) = delete;

  // Every unit in stream order, with the VPS it refers to (nullptr when the stream has none).
  void add(UnitRef unit, const V3cParameterSet* vps);
  // The end of the stream: every frame still held is released, with a diagnostic for each
  // component that is missing from it.
  void finish();
  // The next frame, if any: frames of one atlas leave in output order.
  std::optional<AssembledFrame> pop();

  const std::vector<FrameDiagnostic>& diagnostics() const { return diagnostics_; }

 private:
  struct Atlas;
  Atlas& atlas(uint32_t id);
  void release(Atlas& a, bool at_end);
  Options options_;
  std::map<uint32_t, std::unique_ptr<Atlas>> atlases_;
  std::deque<AssembledFrame> ready_;
  std::vector<FrameDiagnostic> diagnostics_;
};

}  // namespace v3c::decoder
