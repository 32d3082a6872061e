#include "v3c/syntax/meshcodec/mesh_codec_names.hpp"

#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"

namespace v3c {

namespace {
template <size_t N>
const char* pick(const char* const (&table)[N], uint64_t v) {
  return v < N ? table[v] : nullptr;
}
}  // namespace

const char* mesh_codec_name(uint64_t codec_id) {
  switch (codec_id) {
    case kMeshCodecDraco:
      return "draco";
    case kMeshCodecMpegEdgebreaker:
      return "mpeg_edgebreaker";
    default:
      return nullptr;
  }
}

namespace names {

const char* meb_codec_type(uint64_t v) {
  static const char* const t[] = {"reverse"};
  return pick(t, v);
}
const char* meb_vertex_traversal_method(uint64_t v) {
  static const char* const t[] = {"edgebreaker", "degree"};
  return pick(t, v);
}
const char* meb_position_prediction_method(uint64_t v) {
  static const char* const t[] = {"multi_parallelogram"};
  return pick(t, v);
}
const char* meb_attribute_type(uint64_t v) {
  static const char* const t[] = {"texcoord", "normal", "color", "material_id",
                                  "generic",  nullptr,  nullptr, "unspecified"};
  return pick(t, v);
}
const char* meb_deduplicate_method(uint64_t v) {
  static const char* const t[] = {"none", "default"};
  return pick(t, v);
}
const char* draco_encoder_type(uint64_t v) {
  static const char* const t[] = {"point_cloud", "triangular_mesh"};
  return pick(t, v);
}
const char* draco_mesh_encoder_method(uint64_t v) {
  static const char* const t[] = {"mesh_sequential", "mesh_edgebreaker"};
  return pick(t, v);
}
const char* draco_point_cloud_encoder_method(uint64_t v) {
  static const char* const t[] = {"point_cloud_sequential", "point_cloud_kd_tree"};
  return pick(t, v);
}

}  // namespace names
}  // namespace v3c
