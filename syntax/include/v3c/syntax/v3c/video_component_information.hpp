// occupancy_information (ISO/IEC 23090-5 8.3.4.3), geometry_information (8.3.4.4) and
// attribute_information (8.3.4.5): the video components of one atlas.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/v3c/names.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct OccupancyInformation {
  uint8_t oi_occupancy_codec_id = 0;
  uint8_t oi_lossy_occupancy_compression_threshold = 0;
  uint8_t oi_occupancy_2d_bit_depth_minus1 = 0;
  bool oi_occupancy_msb_align_flag = false;
};

struct GeometryInformation {
  uint8_t gi_geometry_codec_id = 0;
  uint8_t gi_geometry_2d_bit_depth_minus1 = 0;
  bool gi_geometry_msb_align_flag = false;
  uint8_t gi_geometry_3d_coordinates_bit_depth_minus1 = 0;
  uint8_t gi_auxiliary_geometry_codec_id = 0;
};

// ai_attribute_type_id (ISO/IEC 23090-5 Table 7).
enum AttributeTypeId : uint8_t {
  ATTR_TEXTURE = 0,
  ATTR_MATERIAL_ID = 1,
  ATTR_TRANSPARENCY = 2,
  ATTR_REFLECTANCE = 3,
  ATTR_NORMAL = 4,
};

struct AttributeEntry {
  uint8_t ai_attribute_type_id = 0;
  uint8_t ai_attribute_codec_id = 0;
  uint8_t ai_auxiliary_attribute_codec_id = 0;
  bool ai_attribute_map_absolute_coding_persistence_flag = true;
  uint8_t ai_attribute_dimension_minus1 = 0;
  uint8_t ai_attribute_dimension_partitions_minus1 = 0;
  std::vector<uint32_t> ai_attribute_partition_channels_minus1;
  uint8_t ai_attribute_2d_bit_depth_minus1 = 0;
  bool ai_attribute_msb_align_flag = false;
};

struct AttributeInformation {
  uint8_t ai_attribute_count = 0;
  std::vector<AttributeEntry> attributes;
};

template <class V, class O>
Status occupancy_information(V& v, O& o, unsigned j);

template <class V, class G>
Status geometry_information(V& v, G& g, unsigned j, bool auxiliary_video);

// The partition channel loop shared by attribute_information and packing_information:
// channels[k] for k < m is coded unless the remaining dimensions force it to 0; channels[m]
// takes what is left. `d` is the dimension count minus 1, `m` the partition count minus 1.
template <class V, class C>
Status partition_channels(V& v, const char* name, C& channels, unsigned j, unsigned i, int64_t d,
                          unsigned m);

template <class V, class A>
Status attribute_information(V& v, A& a, unsigned j, bool auxiliary_video,
                             unsigned map_count_minus1);

}  // namespace v3c
