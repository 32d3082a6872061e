// edgebreaker: an MPEG Edgebreaker mesh-codec payload (the static mesh of an intra submesh data
// unit), read and written back through mesh_codec_payload().
#include "fuzz_main.hpp"
#include "fuzz_support.hpp"
#include "structure_mutation.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  v3c::fuzz::mesh_codec({data, size}, v3c::kMeshCodecMpegEdgebreaker);
  return 0;
}

namespace {
size_t mutate(uint8_t* data, size_t size, size_t max_size, uint32_t seed) {
  return v3c::fuzz::mutate_mesh_codec(data, size, max_size, seed, v3c::kMeshCodecMpegEdgebreaker);
}
}  // namespace

V3C_FUZZ_STRUCTURE_MUTATOR(mutate)
