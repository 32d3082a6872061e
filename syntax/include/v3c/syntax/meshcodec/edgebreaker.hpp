// The MPEG Edgebreaker mesh coding bitstream (ISO/IEC 23090-29 Annex I, I.8.3): the headers and
// parameters as elements, each arithmetic-coded entropy packet as one bytes event. Element order,
// descriptors and conditions follow the V-DMC test model v14.0 (ebBitstream/ebReader.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_names.hpp"
#include "v3c/syntax/meshcodec/varint.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

enum MebAttributeType : uint8_t {
  MEB_ATTR_TEXCOORD = 0,
  MEB_ATTR_NORMAL = 1,
  MEB_ATTR_COLOR = 2,
  MEB_ATTR_MATERIAL_ID = 3,
  MEB_ATTR_GENERIC = 4,
};
inline constexpr uint32_t MEB_DEDUP_DEFAULT = 1;

// MinHandles of I.8.3.7. The syntax table sets it to 10 (explicit handle deltas when fewer handles
// than that); the test model v14.0 that made every known stream uses 0 (MIN_HANDLE, ebBitstream.h)
// and always codes handles in the entropy packet. Its streams only parse with 0.
inline constexpr uint32_t kMebMinHandles = 0;

struct MeshPositionEncodingParameters {
  uint8_t mesh_position_bit_depth_minus1 = 0;
  uint32_t mesh_position_prediction_method = 0;
  bool mesh_position_reverse_unification_flag = false;
};

// fl(32) values are kept as their IEEE 754 bit patterns, so that rewriting is exact.
struct MeshPositionDequantizeParameters {
  uint32_t mesh_position_min[3] = {0, 0, 0};
  uint32_t mesh_position_max[3] = {0, 0, 0};
};

struct MeshAttributesEncodingParameters {
  uint8_t mesh_attribute_bit_depth_minus1 = 0;
  bool mesh_attribute_per_face_flag = false;
  bool mesh_attribute_separate_index_flag = false;
  uint32_t mesh_attribute_reference_index_plus1 = 0;
  uint32_t mesh_attribute_prediction_method = 0;
};

struct MeshAttributesDequantizeParameters {
  std::vector<uint32_t> mesh_attribute_min;  // [NumComponents]
  std::vector<uint32_t> mesh_attribute_max;
};

struct MeshAttributeHeader {
  uint8_t mesh_attribute_type = 0;
  bool mesh_normal_octahedral_flag = false;
  uint8_t mesh_attribute_num_components_minus1 = 0;
  MeshAttributesEncodingParameters encoding;
  bool mesh_attribute_dequantize_flag = false;
  MeshAttributesDequantizeParameters dequantize;
};

struct MeshCodingHeader {
  uint8_t mesh_codec_type = 0;
  uint8_t mesh_vertex_traversal_method = 0;
  MeshPositionEncodingParameters position_encoding;
  bool mesh_position_dequantize_flag = false;
  MeshPositionDequantizeParameters position_dequantize;
  bool mesh_entropy_packet_flag = false;
  uint8_t mesh_attribute_count = 0;
  std::vector<MeshAttributeHeader> attributes;
  uint32_t mesh_deduplicate_method = 0;
  uint8_t mesh_reindex_output = 0;
};

struct MeshPositionDeduplicateInformation {
  uint32_t mesh_position_deduplicate_count = 0;
  std::vector<uint32_t> mesh_position_deduplicate_idx;
};

struct MeshDifferenceInformation {
  uint32_t mesh_add_point_count = 0;
  std::vector<int32_t> mesh_add_point_idx_delta;
  uint32_t mesh_delete_point_count = 0;
  std::vector<int32_t> mesh_delete_point_idx_delta;
  uint32_t mesh_modify_point_count = 0;
  std::vector<int32_t> mesh_modify_triangle_idx_delta;
  std::vector<uint32_t> mesh_modify_idx;
  std::vector<int32_t> mesh_modify_point_idx_delta;
};

struct MeshPositionCodingPayload {
  uint32_t mesh_triangle_count = 0;
  uint32_t mesh_position_start_count = 0;
  uint32_t mesh_position_fine_residuals_count = 0;
  uint32_t mesh_position_coarse_residuals_count = 0;
  uint32_t mesh_clers_count = 0;
  uint32_t mesh_cc_with_boundary_count = 0;
  uint32_t mesh_handles_count = 0;
  // Connectivity (CLERS symbols, handles) and position residuals, arithmetic coded; without
  // mesh_entropy_packet_flag also the attribute residuals.
  uint32_t mesh_geo_entropy_packet_size = 0;
  Bytes mesh_geo_entropy_packet;
  std::vector<int32_t> mesh_handle_first_delta;
  std::vector<int32_t> mesh_handle_second_delta;
  std::vector<uint32_t> mesh_position_start;  // [i * 3 + j]
  MeshPositionDeduplicateInformation deduplicate;
  MeshDifferenceInformation difference;
};

struct MeshNormalOctahedralExtraData {
  uint8_t mesh_normal_octahedral_bit_depth_minus1 = 0;
  bool mesh_normal_octahedral_second_residual_flag = false;
  uint32_t mesh_normal_octahedral_second_residual_count = 0;
};

struct MeshMaterialIdExtraData {
  uint32_t mesh_materialid_d_count = 0;
  uint32_t mesh_materialid_l_count = 0;
  uint32_t mesh_materialid_r_count = 0;
  uint32_t mesh_materialid_f_count = 0;
};

struct MeshAttributeExtraData {
  uint32_t mesh_texcoord_stretch_orientations_count = 0;
  MeshNormalOctahedralExtraData normal_octahedral;
  MeshMaterialIdExtraData material_id;
};

struct MeshAttributeDeduplicateInformation {
  uint32_t mesh_attribute_deduplicate_count = 0;
  std::vector<uint32_t> mesh_attribute_deduplicate_idx;
};

struct MeshAttributePayload {
  uint32_t mesh_attribute_start_count = 0;
  uint32_t mesh_attribute_fine_residuals_count = 0;
  uint32_t mesh_attribute_coarse_residuals_count = 0;
  uint32_t mesh_attribute_entropy_packet_size = 0;
  Bytes mesh_attribute_entropy_packet;
  std::vector<uint32_t> mesh_attribute_start;  // [j * NumComponents + k]
  MeshAttributeExtraData extra;
  uint32_t mesh_attribute_seams_count = 0;
  MeshAttributeDeduplicateInformation deduplicate;
};

struct MeshCoding {
  MeshCodingHeader header;
  MeshPositionCodingPayload position;
  std::vector<MeshAttributePayload> attributes;  // [mesh_attribute_count]
};

// The number of components of an attribute of the given type (0 for a reserved type).
constexpr uint32_t meb_num_components(const MeshAttributeHeader& a) {
  switch (a.mesh_attribute_type) {
    case MEB_ATTR_TEXCOORD:
      return 2;
    case MEB_ATTR_NORMAL:
    case MEB_ATTR_COLOR:
      return 3;
    case MEB_ATTR_MATERIAL_ID:
      return 1;
    case MEB_ATTR_GENERIC:
      return a.mesh_attribute_num_components_minus1 + 1u;
    default:
      return 0;
  }
}

namespace meb {

template <class V, class H>
Status mesh_coding_header(V& v, H& h);

}  // namespace meb

// I.8.3.1. The bitstream starts on a byte boundary.
template <class V, class M>
Status mesh_coding(V& v, M& m);

}  // namespace v3c
