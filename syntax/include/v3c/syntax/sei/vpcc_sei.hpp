// The V-PCC SEI messages of ISO/IEC 23090-5 Annex H (H.20.2.13 to H.20.2.18): attribute
// transformation parameters, occupancy synthesis, geometry smoothing, attribute smoothing, and
// the V-PCC registered SEI message, whose sub-types are all reserved (kept as bytes).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct AttributeTransformationDimension {
  bool atp_scale_params_enabled_flag = false;
  bool atp_offset_params_enabled_flag = false;
  uint32_t atp_attribute_scale = 0;
  int32_t atp_attribute_offset = 0;
  bool operator==(const AttributeTransformationDimension&) const = default;
};

struct AttributeTransformationUpdate {
  uint8_t atp_attribute_idx = 0;
  uint8_t atp_dimension_minus1 = 0;
  std::vector<AttributeTransformationDimension> dimensions;  // by i
  bool operator==(const AttributeTransformationUpdate&) const = default;
};

struct AttributeTransformationParams {
  bool atp_cancel_flag = false;
  uint32_t atp_num_attribute_updates = 0;
  std::vector<AttributeTransformationUpdate> updates;  // by j
  bool atp_persistence_flag = false;
  bool operator==(const AttributeTransformationParams&) const = default;
};

struct OccupancySynthesisInstance {
  uint8_t os_instance_index = 0;  // k
  bool os_instance_cancel_flag = false;
  uint32_t os_method_type = 0;
  uint8_t os_pbf_log2_threshold_minus1 = 0;
  uint8_t os_pbf_passes_count_minus1 = 0;
  uint8_t os_pbf_filter_size_minus1 = 0;
  bool operator==(const OccupancySynthesisInstance&) const = default;
};

struct OccupancySynthesis {
  bool os_persistence_flag = false;
  bool os_reset_flag = false;
  uint8_t os_instances_updated = 0;
  std::vector<OccupancySynthesisInstance> instances;  // by i
  bool operator==(const OccupancySynthesis&) const = default;
};

struct GeometrySmoothingInstance {
  uint8_t gs_instance_index = 0;  // k
  bool gs_instance_cancel_flag = false;
  uint32_t gs_method_type = 0;
  bool gs_filter_eom_points_flag = false;
  uint8_t gs_grid_size_minus2 = 0;
  uint8_t gs_threshold = 0;
  bool operator==(const GeometrySmoothingInstance&) const = default;
};

struct GeometrySmoothing {
  bool gs_persistence_flag = false;
  bool gs_reset_flag = false;
  uint8_t gs_instances_updated = 0;
  std::vector<GeometrySmoothingInstance> instances;  // by i
  bool operator==(const GeometrySmoothing&) const = default;
};

struct AttributeSmoothingInstance {
  uint8_t as_instance_index = 0;  // m
  bool as_instance_cancel_flag = false;
  uint32_t as_method_type = 0;
  bool as_filter_eom_points_flag = false;
  uint8_t as_grid_size_minus2 = 0;
  uint8_t as_threshold = 0;
  uint8_t as_threshold_variation = 0;
  uint8_t as_threshold_difference = 0;
  bool operator==(const AttributeSmoothingInstance&) const = default;
};

struct AttributeSmoothingUpdate {
  uint8_t as_attribute_idx = 0;  // k
  bool as_attribute_smoothing_cancel_flag = false;
  uint8_t as_instances_updated = 0;
  std::vector<AttributeSmoothingInstance> instances;  // by i
  bool operator==(const AttributeSmoothingUpdate&) const = default;
};

struct AttributeSmoothing {
  bool as_persistence_flag = false;
  bool as_reset_flag = false;
  uint32_t as_num_attributes_updated = 0;
  std::vector<AttributeSmoothingUpdate> updates;  // by j
  bool operator==(const AttributeSmoothing&) const = default;
};

struct VpccRegisteredSei {
  std::vector<uint8_t> vpcc_payload_type_byte;  // 0xFF-extended, as in the stream
  uint64_t vpccPayloadType = 0;                 // derived: their sum
  Bytes reserved_sei_message_payload_byte;      // no sub-type is specified
  bool operator==(const VpccRegisteredSei&) const = default;
};

template <class V, class S>
Status attribute_transformation_params(V& v, S& s);

template <class V, class S>
Status occupancy_synthesis(V& v, S& s);

template <class V, class S>
Status geometry_smoothing(V& v, S& s);

template <class V, class S>
Status attribute_smoothing(V& v, S& s);

template <class V, class S>
Status vpcc_registered_sei(V& v, S& s, uint64_t payloadSize);

}  // namespace v3c
