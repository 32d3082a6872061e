// base_mesh_sequence_parameter_set_rbsp (ISO/IEC 23090-29 H.8.1.3.1.1).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/basemesh/base_mesh_profile_tier_level.hpp"
#include "v3c/syntax/basemesh/base_mesh_ref_list_struct.hpp"
#include "v3c/syntax/basemesh/base_mesh_vui_parameters.hpp"
#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

namespace names {
const char* base_mesh_attribute_type(uint64_t v);  // bmsps_mesh_attribute_type_id
}  // namespace names

// bmsps_mesh_attribute_type_id (../shared/reference/V3C-TABLES.md).
enum BaseMeshAttributeType : uint8_t {
  MESH_ATTR_COLOR = 0,
  MESH_ATTR_MATERIALID = 1,
  MESH_ATTR_TRANSPARENCY = 2,
  MESH_ATTR_REFLECTANCE = 3,
  MESH_ATTR_NORMAL = 4,
  MESH_ATTR_TEXCOORD = 5,
  MESH_ATTR_FACEGROUPID = 6,
};

struct BaseMeshAttribute {
  uint8_t bmsps_mesh_attribute_index = 0;
  uint8_t bmsps_mesh_attribute_type_id = 0;
  uint8_t bmsps_mesh_attribute_dimension_minus1 = 0;
  uint8_t bmsps_attribute_bit_depth_minus1 = 0;
  bool bmsps_attribute_msb_align_flag = false;
};

// The sub-layer ordering elements of one sub-layer i.
struct BaseMeshSubLayerOrdering {
  uint32_t bmsps_max_dec_mesh_frame_buffering_minus1 = 0;
  uint32_t bmsps_max_num_reorder_frames = 0;
  uint32_t bmsps_max_latency_increase_plus1 = 0;
};

struct BaseMeshSpsExtension {
  uint8_t bmsps_extension_type = 0;
  uint16_t bmsps_extension_length = 0;  // bytes
  Bytes bmsps_extension_data_byte;
};

struct BaseMeshSequenceParameterSet {
  uint8_t bmsps_sequence_parameter_set_id = 0;
  uint8_t bmsps_max_sub_layers_minus1 = 0;
  bool bmsps_temporal_id_nesting_flag = false;
  BaseMeshProfileTierLevel ptl;
  uint8_t bmsps_intra_mesh_codec_id = 0;
  uint8_t bmsps_inter_mesh_codec_id = 0;
  uint8_t bmsps_geometry_3d_bit_depth_minus1 = 0;
  bool bmsps_geometry_msb_align_flag = false;
  uint8_t bmsps_mesh_attribute_count = 0;
  std::vector<BaseMeshAttribute> attributes;
  uint32_t bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4 = 0;
  bool bmsps_sub_layer_ordering_info_present_flag = false;
  // [i] for i = 0..bmsps_max_sub_layers_minus1; without the ordering info only the last one is
  // signalled (the others hold its values by inference, not visited).
  std::vector<BaseMeshSubLayerOrdering> sub_layer_ordering;
  bool bmsps_long_term_ref_mesh_frames_flag = false;
  uint32_t bmsps_num_ref_mesh_frame_lists_in_bmsps = 0;
  std::vector<BaseMeshRefListStruct> ref_lists;
  uint8_t bmsps_inter_mesh_max_num_neighbours_minus1 = 0;
  bool bmsps_codec_specific_parameters_present_flag = false;
  uint8_t bmsps_mesh_codec_prefix_length_minus1 = 0;
  std::vector<uint8_t> bmsps_mesh_codec_prefix_data;
  bool bmsps_motion_codec_specific_parameters_present_flag = false;
  uint8_t bmsps_motion_codec_prefix_length_minus1 = 0;
  std::vector<uint8_t> bmsps_motion_codec_prefix_data;
  bool bmsps_vui_parameters_present_flag = false;
  BaseMeshVuiParameters vui;
  bool bmsps_extension_present_flag = false;
  uint8_t bmsps_extension_count = 0;
  uint32_t bmsps_extensions_length_minus1 = 0;
  std::vector<BaseMeshSpsExtension> extensions;

  unsigned mfoc_lsb_bits() const {
    return static_cast<unsigned>(bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4) + 4;
  }
};

template <class V, class S>
Status base_mesh_sequence_parameter_set_rbsp(V& v, S& s);

}  // namespace v3c
