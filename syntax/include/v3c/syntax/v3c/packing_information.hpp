// packing_information (ISO/IEC 23090-5 8.3.4.7) and the packed video VPS extension (8.3.4.9).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/v3c/names.hpp"
#include "v3c/syntax/v3c/video_component_information.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct PackedAttribute {
  uint8_t pin_attribute_type_id = 0;
  uint8_t pin_attribute_2d_bit_depth_minus1 = 0;
  bool pin_attribute_msb_align_flag = false;
  bool pin_attribute_map_absolute_coding_persistence_flag = false;
  uint8_t pin_attribute_dimension_minus1 = 0;
  uint8_t pin_attribute_dimension_partitions_minus1 = 0;
  std::vector<uint32_t> pin_attribute_partition_channels_minus1;
};

struct PackedRegion {
  uint8_t pin_region_tile_id = 0;
  uint8_t pin_region_type_id_minus2 = 0;
  uint16_t pin_region_top_left_x = 0;
  uint16_t pin_region_top_left_y = 0;
  uint16_t pin_region_width_minus1 = 0;
  uint16_t pin_region_height_minus1 = 0;
  uint16_t pin_region_unpack_top_left_x = 0;
  uint16_t pin_region_unpack_top_left_y = 0;
  bool pin_region_rotation_flag = false;
  uint8_t pin_region_map_index = 0;
  bool pin_region_auxiliary_data_flag = false;
  uint8_t pin_region_attr_index = 0;
  uint8_t pin_region_attr_partition_index = 0;
};

struct PackingInformation {
  uint8_t pin_codec_id = 0;
  bool pin_occupancy_present_flag = false;
  bool pin_geometry_present_flag = false;
  bool pin_attribute_present_flag = false;
  uint8_t pin_occupancy_2d_bit_depth_minus1 = 0;
  bool pin_occupancy_msb_align_flag = false;
  uint8_t pin_lossy_occupancy_compression_threshold = 0;
  uint8_t pin_geometry_2d_bit_depth_minus1 = 0;
  bool pin_geometry_msb_align_flag = false;
  uint8_t pin_geometry_3d_coordinates_bit_depth_minus1 = 0;
  uint8_t pin_attribute_count = 0;
  std::vector<PackedAttribute> attributes;
  uint32_t pin_regions_count_minus1 = 0;
  std::vector<PackedRegion> regions;
};

struct VpsPackedVideoExtension {
  std::vector<bool> vps_packed_video_present_flag;  // by atlas index k
  std::vector<PackingInformation> packing;          // by atlas index k
};

template <class V, class P>
Status packing_information(V& v, P& p, unsigned j);

template <class V, class E, class Atlases>
Status vps_packed_video_extension(V& v, E& e, const Atlases& atlases);

}  // namespace v3c
