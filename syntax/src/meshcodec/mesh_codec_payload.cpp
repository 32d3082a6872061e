// The descriptors of mesh_codec_payload.hpp and their instantiations.
#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"

namespace v3c::mesh_codec_detail {

template <class V, class P>
Status parse(V& v, P& p, uint64_t codec_id, uint64_t bytes) {
  if (codec_id == kMeshCodecMpegEdgebreaker) return mesh_coding(v, p.meb);
  return draco_payload(v, p.draco, bytes);
}

}  // namespace v3c::mesh_codec_detail

namespace v3c {

template <class V, class P>
Status mesh_codec_payload(V& v, P& p, uint64_t codec_id, uint64_t bytes) {
  const char* codec = mesh_codec_name(codec_id);
  if (!codec) {
    v.diagnose(Severity::warning, "mesh-codec-unknown",
               "bmsps_intra_mesh_codec_id " + std::to_string(codec_id) +
                   " names no known mesh codec; its payload is kept as bytes");
    return v.bytes("mesh_codec_payload", p.data, bytes);
  }
  v.attribute("mesh_codec", codec);
  Range r;
  TRY(v.enter(bytes, "the mesh codec payload", r));
  const uint64_t start = v.position();
  if constexpr (V::reading) {
    p.long_varints.clear();
    v.record_long_varints(&p.long_varints);
  } else {
    v.replay_long_varints(&p.long_varints);
  }
  Status st = mesh_codec_detail::parse(v, p, codec_id, bytes);
  v.replay_long_varints(nullptr);
  if (!st.ok()) {
    if constexpr (V::reading) v.abandon(r);
    return st;
  }
  const uint64_t used_bits = v.position() - start;
  uint64_t left = 0;
  if constexpr (V::reading) {
    left = (8 * bytes - used_bits) / 8;
    if (left)
      v.diagnose(Severity::error, "mesh-codec-trailing-data",
                 std::to_string(left) + " byte" + (left == 1 ? "" : "s") + " of the " + codec +
                     " payload of " + std::to_string(bytes) + " bytes left after its bitstream");
  } else {
    left = p.trailing_data.size();
  }
  if (left) TRY(v.bytes("mesh_codec_trailing_data", p.trailing_data, left));
  return v.leave(r);
}

}  // namespace v3c

namespace v3c::mesh_codec_detail {

template Status parse(Measurer&, MeshCodecPayload&, uint64_t, uint64_t);
template Status parse(Measurer&, const MeshCodecPayload&, uint64_t, uint64_t);
template Status parse(Reader&, MeshCodecPayload&, uint64_t, uint64_t);
template Status parse(Writer&, MeshCodecPayload&, uint64_t, uint64_t);
template Status parse(Writer&, const MeshCodecPayload&, uint64_t, uint64_t);

}  // namespace v3c::mesh_codec_detail

namespace v3c {

template Status mesh_codec_payload(Measurer&, MeshCodecPayload&, uint64_t, uint64_t);
template Status mesh_codec_payload(Measurer&, const MeshCodecPayload&, uint64_t, uint64_t);
template Status mesh_codec_payload(Reader&, MeshCodecPayload&, uint64_t, uint64_t);
template Status mesh_codec_payload(Writer&, MeshCodecPayload&, uint64_t, uint64_t);
template Status mesh_codec_payload(Writer&, const MeshCodecPayload&, uint64_t, uint64_t);

}  // namespace v3c
