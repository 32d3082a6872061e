// Names of the code points of the static-mesh codecs (data in syntax/src/mesh_codec_names.cpp).
#pragma once

#include <cstdint>

namespace v3c::names {

// MPEG Edgebreaker (ISO/IEC 23090-29 I.8.3.2).
const char* meb_codec_type(uint64_t v);
const char* meb_vertex_traversal_method(uint64_t v);
const char* meb_position_prediction_method(uint64_t v);
const char* meb_attribute_type(uint64_t v);
const char* meb_deduplicate_method(uint64_t v);

// Draco header.
const char* draco_encoder_type(uint64_t v);
const char* draco_mesh_encoder_method(uint64_t v);
const char* draco_point_cloud_encoder_method(uint64_t v);

}  // namespace v3c::names
