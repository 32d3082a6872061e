// The volumetric annotation SEI messages (ISO/IEC 23090-5 F.2.8): scene object information,
// object label information, patch information, volumetric rectangle information and atlas
// object information (called atlas_object_association, elements aoa_, in the first edition).
//
// The spec indexes most arrays by an index read from the stream (soi_object_idx[i], pi_tile_id[i],
// ...); the structures keep one entry per update, in stream order, and the events carry the
// spec's subscripts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct SceneObjectUpdate {
  uint32_t soi_object_idx = 0;  // k
  bool soi_object_cancel_flag = false;
  bool soi_object_label_update_flag = false;
  uint32_t soi_object_label_idx = 0;
  bool soi_priority_update_flag = false;
  uint8_t soi_priority_value = 0;
  bool soi_object_hidden_flag = false;
  bool soi_object_dependency_update_flag = false;
  uint8_t soi_object_num_dependencies = 0;
  std::vector<uint32_t> soi_object_dependency_idx;  // by j
  bool soi_visibility_cones_update_flag = false;
  int16_t soi_direction_x = 0;
  int16_t soi_direction_y = 0;
  int16_t soi_direction_z = 0;
  uint16_t soi_angle = 0;
  bool soi_3d_bounding_box_update_flag = false;
  uint32_t soi_3d_bounding_box_x = 0;
  uint32_t soi_3d_bounding_box_y = 0;
  uint32_t soi_3d_bounding_box_z = 0;
  uint32_t soi_3d_bounding_box_size_x = 0;
  uint32_t soi_3d_bounding_box_size_y = 0;
  uint32_t soi_3d_bounding_box_size_z = 0;
  bool soi_collision_shape_update_flag = false;
  uint16_t soi_collision_shape_id = 0;
  bool soi_point_style_update_flag = false;
  uint8_t soi_point_shape_id = 0;
  uint16_t soi_point_size = 0;
  bool soi_material_id_update_flag = false;
  uint16_t soi_material_id = 0;
  bool operator==(const SceneObjectUpdate&) const = default;
};

struct SceneObjectInformation {
  bool soi_persistence_flag = false;
  bool soi_reset_flag = false;
  uint32_t soi_num_object_updates = 0;
  bool soi_simple_objects_flag = false;
  bool soi_object_label_present_flag = false;
  bool soi_priority_present_flag = false;
  bool soi_object_hidden_present_flag = false;
  bool soi_object_dependency_present_flag = false;
  bool soi_visibility_cones_present_flag = false;
  bool soi_3d_bounding_box_present_flag = false;
  bool soi_collision_shape_present_flag = false;
  bool soi_point_style_present_flag = false;
  bool soi_material_id_present_flag = false;
  bool soi_extension_present_flag = false;
  uint8_t soi_3d_bounding_box_scale_log2 = 0;
  uint8_t soi_3d_bounding_box_precision_minus8 = 0;
  uint8_t soi_log2_max_object_idx_updated_minus1 = 0;
  uint8_t soi_log2_max_object_dependency_idx = 0;
  std::vector<SceneObjectUpdate> updates;  // by i
  bool operator==(const SceneObjectInformation&) const = default;
};

struct ObjectLabelUpdate {
  uint32_t oli_label_idx = 0;
  bool oli_label_cancel_flag = false;
  std::string oli_label;
  bool operator==(const ObjectLabelUpdate&) const = default;
};

struct ObjectLabelInformation {
  bool oli_cancel_flag = false;
  bool oli_label_language_present_flag = false;
  std::string oli_label_language;
  uint32_t oli_num_label_updates = 0;
  std::vector<ObjectLabelUpdate> updates;  // by i
  bool oli_persistence_flag = false;
  bool operator==(const ObjectLabelInformation&) const = default;
};

struct PatchInformationPatch {
  uint32_t pi_patch_idx = 0;  // p
  bool pi_patch_cancel_flag = false;
  uint32_t pi_patch_number_of_objects_minus1 = 0;
  std::vector<uint32_t> pi_patch_object_idx;  // by n
  bool operator==(const PatchInformationPatch&) const = default;
};

struct PatchInformationTile {
  uint32_t pi_tile_id = 0;  // j
  bool pi_tile_cancel_flag = false;
  uint32_t pi_num_patch_updates = 0;
  std::vector<PatchInformationPatch> patches;  // by k
  bool operator==(const PatchInformationTile&) const = default;
};

struct PatchInformation {
  bool pi_persistence_flag = false;
  bool pi_reset_flag = false;
  uint32_t pi_num_tile_updates = 0;
  uint8_t pi_log2_max_object_idx_tracked_minus1 = 0;
  uint8_t pi_log2_max_patch_idx_updated_minus1 = 0;
  std::vector<PatchInformationTile> tiles;  // by i
  bool operator==(const PatchInformation&) const = default;
};

struct VolumetricRectangleUpdate {
  uint32_t vri_rectangle_idx = 0;  // p
  bool vri_rectangle_cancel_flag = false;
  bool vri_bounding_box_update_flag = false;
  uint32_t vri_bounding_box_top = 0;
  uint32_t vri_bounding_box_left = 0;
  uint32_t vri_bounding_box_width = 0;
  uint32_t vri_bounding_box_height = 0;
  uint32_t vri_rectangle_number_of_objects_minus1 = 0;
  std::vector<uint32_t> vri_rectangle_object_idx;  // by n
  bool operator==(const VolumetricRectangleUpdate&) const = default;
};

struct VolumetricRectangleInformation {
  bool vri_persistence_flag = false;
  bool vri_reset_flag = false;
  uint32_t vri_num_rectangles_updates = 0;
  uint8_t vri_log2_max_object_idx_tracked_minus1 = 0;
  uint8_t vri_log2_max_rectangle_idx_updated_minus1 = 0;
  std::vector<VolumetricRectangleUpdate> updates;  // by k
  bool operator==(const VolumetricRectangleInformation&) const = default;
};

struct AtlasObjectUpdate {
  uint32_t aoa_object_idx = 0;
  std::vector<uint8_t> aoa_object_in_atlas_present_flag;  // by atlas index j
  bool operator==(const AtlasObjectUpdate&) const = default;
};

struct AtlasObjectInformation {
  bool aoa_persistence_flag = false;
  bool aoa_reset_flag = false;
  uint8_t aoa_num_atlases_minus1 = 0;
  uint32_t aoa_num_updates = 0;
  uint8_t aoa_log2_max_object_idx_tracked_minus1 = 0;
  std::vector<uint8_t> aoa_atlas_id;       // by j
  std::vector<AtlasObjectUpdate> updates;  // by i
  bool operator==(const AtlasObjectInformation&) const = default;
};

template <class V, class S>
Status scene_object_information(V& v, S& s);

template <class V, class S>
Status object_label_information(V& v, S& s);

template <class V, class S>
Status patch_information(V& v, S& s);

template <class V, class S>
Status volumetric_rectangle_information(V& v, S& s);

template <class V, class S>
Status atlas_object_information(V& v, S& s);

}  // namespace v3c
