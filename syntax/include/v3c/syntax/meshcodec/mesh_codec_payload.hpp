// The static-mesh coding payload of an intra submesh data unit: the bitstream of the mesh codec
// the BMSPS names (MPEG Edgebreaker, ISO/IEC 23090-29 Annex I; Draco).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/meshcodec/draco_header.hpp"
#include "v3c/syntax/meshcodec/edgebreaker.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// bmsps_intra_mesh_codec_id as the V-DMC test model v14.0 reads it: the base-mesh decoder casts
// it to vmesh::GeometryCodecId (source/lib/basemeshDecoder/baseMeshDecoder.cpp), whose values
// are DRACO = 0 and MPEG = 1 (source/lib/vmeshCommon/util/mesh.hpp). The MANIFEST confirms it for
// s7 (Draco, intra mesh codec id 0).
inline constexpr uint64_t kMeshCodecDraco = 0;
inline constexpr uint64_t kMeshCodecMpegEdgebreaker = 1;

// The name of a bmsps_intra_mesh_codec_id ("mpeg_edgebreaker", "draco"), or nullptr if it has
// none.
const char* mesh_codec_name(uint64_t codec_id);

struct MeshCodecPayload {
  Bytes data;           // a codec this project does not parse: the whole payload
  MeshCoding meb;       // kMeshCodecMpegEdgebreaker
  DracoPayload draco;   // kMeshCodecDraco
  Bytes trailing_data;  // bytes after the end of a parsed bitstream (an error)
  std::vector<Visitor::LongVarint> long_varints;  // varints longer than needed, to write so
};

namespace mesh_codec_detail {

template <class V, class P>
Status parse(V& v, P& p, uint64_t codec_id, uint64_t bytes);

}  // namespace mesh_codec_detail

// Visits `bytes` bytes of mesh-codec payload coded with the codec of bmsps_intra_mesh_codec_id
// `codec_id`. The payload shall be consumed exactly: bytes left over are kept as
// mesh_codec_trailing_data with an error diagnostic; a bitstream running past the end fails.
template <class V, class P>
Status mesh_codec_payload(V& v, P& p, uint64_t codec_id, uint64_t bytes);

}  // namespace v3c
