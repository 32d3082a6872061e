// Base-mesh decoding (ISO/IEC 23090-29, the base-mesh decoding process): each submesh layer of a
// base-mesh frame decoded to the mesh the reference decoder holds when it logs it, frames given
// in decoding order. An intra submesh is decoded by its static-mesh codec (Draco through
// libdraco; MPEG Edgebreaker), its positions rescaled from the codec's bit depth to the
// BMSPS geometry bit depth and its texture coordinates by the BMSPS texture-coordinate bit depth
// (into [0, 1]); a SKIP submesh is the submesh of its first reference frame; a P submesh is its
// reference frame's moved by its motion vectors.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "v3c/decoder/basemesh/decoded_base_mesh.hpp"
#include "v3c/decoder/basemesh/edgebreaker/mesh_decoding.hpp"
#include "v3c/decoder/basemesh/edgebreaker/symbols.hpp"
#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

struct MotionTables;

class BaseMeshDecoder {
 public:
  // Frames kept for reference: the largest decoded frame buffer, and the current frame.
  static constexpr size_t kKeptFrames = 17;
  // The memory an intra submesh needs while it is decoded, per triangle and per vertex its
  // symbols give (the mesh, its connectivity tables and the prediction state, with room to
  // spare), charged against Limits::max_memory before anything is built.
  static constexpr uint64_t kBytesPerElement = 160;

  // `limits`: max_count bounds every list the Edgebreaker symbols give, max_memory one
  // submesh's decoding.
  explicit BaseMeshDecoder(Limits limits = {}) : limits_(limits) {}

  // Decodes a frame, given in decoding order. A submesh that fails keeps its failure in its
  // DecodedSubmesh and the others are still decoded; the first failure is returned.
  [[nodiscard]] Status decode(const MeshFrame& frame,
                              std::shared_ptr<const DecodedBaseMeshFrame>& out);

 private:
  // The submesh `index` of the reference list's entry `entry`, decoded.
  [[nodiscard]] Status reference_submesh(const BaseMeshSubmeshLayer& layer,
                                         const BaseMeshSequenceParameterSet& sps, int64_t order,
                                         uint32_t entry, uint32_t index,
                                         const DecodedSubmesh*& out) const;
  [[nodiscard]] Status decode_intra(const BaseMeshSubmeshLayer& layer,
                                    const BaseMeshSequenceParameterSet& sps, Mesh& mesh);
  [[nodiscard]] Status decode_inter(const BaseMeshSubmeshLayer& layer,
                                    const BaseMeshSequenceParameterSet& sps, int64_t order,
                                    DecodedSubmesh& s);
  // The submesh `index` of the most recent kept frame of order count `order`, or nullptr.
  const DecodedSubmesh* reference(int64_t order, uint32_t index) const;
  Limits limits_;
  // MPEG Edgebreaker's working memory, kept from one submesh to the next.
  edgebreaker::Symbols symbols_;
  edgebreaker::MeshDecoder mesh_decoder_;
  std::deque<std::shared_ptr<const DecodedBaseMeshFrame>> kept_;
  // The motion tables of the kept meshes that P submeshes have referred to: made from an intra
  // mesh when a P submesh first refers to it, passed on to the P meshes decoded from it (whose
  // connectivity is the intra mesh's); dropped with the last kept frame holding the mesh.
  struct MeshMotion {
    std::shared_ptr<const Mesh> mesh;
    std::shared_ptr<const MotionTables> tables;
  };
  std::vector<MeshMotion> motion_;
};

}  // namespace v3c::decoder
