// edgebreaker: an MPEG Edgebreaker mesh-codec payload (the static mesh of an intra submesh data
// unit), read and written back through mesh_codec_payload(), and what reads decoded: its entropy
// layer and its mesh, every index of the mesh within its arrays (normals too).
#include <cstdio>
#include <cstdlib>
#include <vector>
#include "fuzz_main.hpp"
#include "fuzz_support.hpp"
#include "structure_mutation.hpp"

#include "v3c/decoder/basemesh/edgebreaker/mesh_decoding.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"

namespace {

// Every index of the triangles within [0, count), else a finding.
void require_indices(const std::vector<std::array<int32_t, 3>>& triangles, size_t count,
                     const char* what) {
  for (const auto& t : triangles)
    for (int32_t v : t)
      if (v < 0 || static_cast<size_t>(v) >= count) {
        std::fprintf(stderr, "edgebreaker: %s\n", what);
        std::abort();
      }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  v3c::fuzz::mesh_codec({data, size}, v3c::kMeshCodecMpegEdgebreaker);
  v3c::BitReader bits({data, size});
  v3c::PositionMap map;
  v3c::Reader r(bits, map, nullptr);
  v3c::MeshCodecPayload payload;
  if (!v3c::mesh_codec_payload(r, payload, v3c::kMeshCodecMpegEdgebreaker, size).ok()) return 0;
  namespace eb = v3c::decoder::edgebreaker;
  eb::Symbols symbols;
  if (!eb::decode_symbols(payload.meb, uint64_t{1} << 16, symbols).ok()) return 0;
  eb::MeshDecoder decoder;
  v3c::decoder::Mesh mesh;
  const bool decoded = decoder.decode(payload.meb, symbols, mesh).ok();
  // A decoder keeps its tables, and decode_symbols its lists, for the next mesh: the same payload
  // again, after whatever the first decoding left in them, gives the same result.
  v3c::decoder::Mesh again;
  if (!eb::decode_symbols(payload.meb, uint64_t{1} << 16, symbols).ok() ||
      decoder.decode(payload.meb, symbols, again).ok() != decoded || again != mesh) {
    std::fprintf(stderr, "edgebreaker: a second decoding with the same decoder differs\n");
    std::abort();
  }
  if (!decoded) return 0;
  require_indices(mesh.triangles, mesh.positions.size(), "a triangle names no vertex");
  require_indices(mesh.texcoord_triangles, mesh.texcoords.size(),
                  "a texture coordinate triangle names no value");
  require_indices(mesh.normal_triangles, mesh.normals.size(), "a normal triangle names no normal");
  for (const auto& g : mesh.generic)
    require_indices(g.triangles, g.values.size() / size_t(g.components),
                    "a generic attribute's triangle names no value");
  // (Without triangles, normals with their own index have no triangles either.)
  if (!mesh.triangles.empty() && mesh.normal_triangles.empty() && !mesh.normals.empty() &&
      mesh.normals.size() != mesh.positions.size()) {
    std::fprintf(stderr,
                 "edgebreaker: normals that share the positions' index are not one a vertex\n");
    std::abort();
  }
  return 0;
}

namespace {
size_t mutate(uint8_t* data, size_t size, size_t max_size, uint32_t seed) {
  return v3c::fuzz::mutate_mesh_codec(data, size, max_size, seed, v3c::kMeshCodecMpegEdgebreaker);
}
}  // namespace

V3C_FUZZ_STRUCTURE_MUTATOR(mutate)
