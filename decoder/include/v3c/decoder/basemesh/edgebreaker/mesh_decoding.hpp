// MPEG Edgebreaker decoding after the entropy layer (ISO/IEC 23090-29 Annex I): the reverse
// Edgebreaker rebuilding the corner table from the CLERS symbols and handles, the vertex
// traversal (Edgebreaker or prediction-degree order), position prediction (multi-parallelogram,
// trapezoid, coarse fallbacks, start values), texture coordinates (seams, their own index table,
// min-stretch prediction in fixed point), normals (delta, parallelogram and cross prediction,
// octahedral coordinates), generic attributes, material ids, signalled duplicate vertices,
// reverse unification and the re-indexing of the output, into the arrays the reference decoder
// takes from it: integer positions, texture coordinates, normals and generic values as doubles.
#pragma once

#include <memory>

#include "v3c/decoder/basemesh/edgebreaker/symbols.hpp"
#include "v3c/decoder/mesh/mesh.hpp"
#include "v3c/syntax/meshcodec/edgebreaker.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder::edgebreaker {

// Decodes meshes one after another, its working tables kept from one mesh to the next so that a
// stream's frames reuse their memory. One decoder a thread.
class MeshDecoder {
 public:
  MeshDecoder();
  ~MeshDecoder();
  MeshDecoder(MeshDecoder&&) noexcept;
  MeshDecoder& operator=(MeshDecoder&&) noexcept;
  [[nodiscard]] Status decode(const MeshCoding& coding, const Symbols& symbols, Mesh& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace v3c::decoder::edgebreaker
