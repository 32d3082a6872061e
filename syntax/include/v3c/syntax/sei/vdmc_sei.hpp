// The V-DMC registered SEI message (payloadType 192, ISO/IEC 23090-29 F.2.1, F.2.2) and its
// sub-types: zippering (F.2.3), submesh SOI relationship indication (F.2.4), submesh distortion
// indication (F.2.5), LoD extraction information (F.2.6), tile submesh mapping (F.2.7) and
// attribute extraction information (F.2.8). Element order, descriptors and conditions follow the
// V-DMC test model v14; the names follow its identifiers (zp_ and tsm_ are this project's
// prefixes for the elements the test model names in camel case).
#pragma once

#include <array>
#include <cstdint>
#include <variant>
#include <vector>

#include "v3c/syntax/out_of_line_variant.hpp"
#include "v3c/syntax/sei/sei_basic.hpp"
#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct ZipperingBorderPoint {  // method 2, [k][p][b]
  int32_t zp_border_point_match_submesh_index_delta = 0;
  int32_t zp_border_point_match_border_index_delta = 0;
  uint32_t zp_border_point_match_submesh_index = 0;  // inferred when zp_delta_flag
  uint32_t zp_border_point_match_border_index = 0;   // inferred when zp_delta_flag
  bool operator==(const ZipperingBorderPoint&) const = default;
};

struct ZipperingSubmesh {  // [k][p]
  uint32_t zp_max_match_distance_per_submesh = 0;
  bool zp_send_distance_per_border_point = false;
  uint32_t zp_number_of_border_points = 0;
  std::vector<uint32_t> zp_distance_per_border_point;            // method 1, by b
  std::vector<uint32_t> zp_max_match_distance_per_submesh_pair;  // method 1, by t - p - 1
  std::vector<ZipperingBorderPoint> border_points;               // method 2, by b
  uint32_t zp_crack_count_per_submesh = 0;                       // method 3
  std::vector<std::array<uint32_t, 3>> zp_boundary_index;        // method 3, by crack c
  bool operator==(const ZipperingSubmesh&) const = default;
};

struct ZipperingInstance {
  uint8_t zp_instance_index = 0;  // k
  bool zp_instance_cancel_flag = false;
  uint32_t zp_method_type = 0;
  uint32_t zp_max_match_distance = 0;
  bool zp_send_distance_per_submesh = false;
  bool zp_send_distance_per_submesh_pair = false;
  bool zp_linear_segmentation_flag = false;
  uint32_t zp_method_for_unmatched_lods = 0;
  uint8_t zp_number_of_submeshes_minus1 = 0;
  bool zp_delta_flag = false;
  std::vector<ZipperingSubmesh> submeshes;  // by p
  bool operator==(const ZipperingInstance&) const = default;
};

struct Zippering {
  bool zp_persistence_flag = false;
  bool zp_reset_flag = false;
  uint8_t zp_instances_updated = 0;
  std::vector<ZipperingInstance> instances;  // by i
  bool operator==(const Zippering&) const = default;
};

struct SubmeshSoiRelationship {  // by i
  uint32_t soi_object_idx = 0;
  uint32_t number_of_submesh_included = 0;
  std::vector<uint64_t> submesh_id;          // by j
  std::vector<uint8_t> completely_included;  // by j
  bool operator==(const SubmeshSoiRelationship&) const = default;
};

struct SubmeshSoiRelationshipIndication {
  bool persistence_association_flag = false;
  uint32_t number_of_active_scene_objects = 0;
  uint32_t submesh_id_length_minus1 = 0;
  std::vector<SubmeshSoiRelationship> objects;
  bool operator==(const SubmeshSoiRelationshipIndication&) const = default;
};

struct SubmeshDistortionMetric {  // [i][j]
  uint8_t distortion_metrics_type = 0;
  std::vector<uint32_t> distortion;  // by subdivision iteration k
  bool operator==(const SubmeshDistortionMetric&) const = default;
};

struct SubmeshDistortion {  // by i
  uint64_t submesh_id = 0;
  uint32_t number_of_vertices_of_original_submesh = 0;
  uint8_t subdivision_iteration_count = 0;
  uint32_t number_of_distortion_indicated_minus1 = 0;
  std::vector<SubmeshDistortionMetric> metrics;  // by j
  bool operator==(const SubmeshDistortion&) const = default;
};

struct SubmeshDistortionIndication {
  uint32_t number_of_submesh_indicated_minus1 = 0;
  uint32_t submesh_id_length_minus1 = 0;
  std::vector<SubmeshDistortion> submeshes;
  bool operator==(const SubmeshDistortionIndication&) const = default;
};

struct LodExtractionSubmesh {
  uint32_t lei_submesh_id = 0;
  uint8_t lei_subdivision_iteration_count = 0;
  std::vector<uint32_t> lei_mcts_idx;        // by level of detail i
  std::vector<uint32_t> lei_subpicture_idx;  // by level of detail i
  bool operator==(const LodExtractionSubmesh&) const = default;
};

struct LodExtractionInformation {
  uint8_t lei_extractable_unit_type_idx = 0;  // 0 MCTS, 1 subpicture
  uint8_t lei_number_of_submesh_minus1 = 0;
  std::vector<LodExtractionSubmesh> submeshes;
  bool operator==(const LodExtractionInformation&) const = default;
};

struct TileSubmeshMappingTile {
  uint64_t tsm_tile_id = 0;
  bool tsm_tile_type_flag = false;  // 0 geometry, 1 attribute
  uint8_t tsm_num_submeshes_minus1 = 0;
  uint32_t tsm_submesh_id_length_minus1 = 0;
  std::vector<uint64_t> tsm_submesh_id;
  uint32_t tsm_num_codec_tiles_in_tile_minus1 = 0;
  std::vector<uint32_t> tsm_codec_tile_idx;
  bool tsm_codec_tile_idx_reset_flag = false;
  bool operator==(const TileSubmeshMappingTile&) const = default;
};

struct TileSubmeshMapping {
  bool tsm_persistence_mapping_flag = false;
  uint32_t tsm_number_tiles_minus1 = 0;
  uint32_t tsm_tile_id_length_minus1 = 0;
  bool tsm_codec_tile_signal_flag = false;
  bool tsm_geo_codec_tile_alignment_flag = false;
  bool tsm_attr_codec_tile_alignment_flag = false;
  std::vector<TileSubmeshMappingTile> tiles;
  bool operator==(const TileSubmeshMapping&) const = default;
};

struct AttributeExtractionSubmesh {
  uint32_t aei_submesh_id = 0;
  std::vector<uint8_t> aei_extraction_info_present_flag;  // by attribute
  std::vector<uint32_t> aei_mcts_idx;                     // by attribute
  std::vector<uint32_t> aei_subpicture_idx;               // by attribute
  bool operator==(const AttributeExtractionSubmesh&) const = default;
};

struct AttributeExtractionInformation {
  bool aei_cancel_flag = false;
  uint8_t aei_extractable_unit_type_idx = 0;
  uint8_t aei_number_of_submesh_minus1 = 0;
  uint8_t aei_attribute_count = 0;
  std::vector<AttributeExtractionSubmesh> submeshes;
  bool operator==(const AttributeExtractionInformation&) const = default;
};

using VdmcSeiPayload =
    OutOfLineVariant<Zippering, SubmeshSoiRelationshipIndication, SubmeshDistortionIndication,
                     LodExtractionInformation, TileSubmeshMapping, AttributeExtractionInformation,
                     ReservedSeiMessage>;

struct VdmcRegisteredSei {
  std::vector<uint8_t> vdmc_payload_type_byte;  // 0xFF-extended, as in the stream
  uint64_t vdmcPayloadType = 0;                 // derived: their sum
  VdmcSeiPayload payload;
  bool operator==(const VdmcRegisteredSei&) const = default;
};

template <class V, class S>
Status zippering(V& v, S& s);

template <class V, class S>
Status submesh_distortion_indication(V& v, S& s);

template <class V, class S>
Status tile_submesh_mapping(V& v, S& s);

template <class V, class S>
Status attribute_extraction_information(V& v, S& s);

template <class V, class S>
Status vdmc_registered_sei(V& v, S& s, uint64_t payloadSize);

}  // namespace v3c
