// The static-mesh coding payload of an intra submesh data unit: the bitstream of the mesh codec
// the BMSPS names (MPEG Edgebreaker, ISO/IEC 23090-29 Annex I; Draco).
#pragma once

#include <cstdint>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// The name of a bmsps_intra_mesh_codec_id ("mpeg_edgebreaker", "draco"), or nullptr if it has
// none.
const char* mesh_codec_name(uint64_t codec_id);

struct MeshCodecPayload {
  Bytes data;
};

// Visits `bytes` bytes of mesh-codec payload coded with the codec of bmsps_intra_mesh_codec_id
// `codec_id`.
template <class V, class P>
Status mesh_codec_payload(V& v, P& p, uint64_t codec_id, uint64_t bytes) {
  (void)codec_id;
  return v.bytes("mesh_codec_payload", p.data, bytes);
}

}  // namespace v3c
