// The descriptors of packing_information.hpp and their instantiations.
#include "v3c/syntax/v3c/packing_information.hpp"
#include "v3c/syntax/v3c/v3c_parameter_set.hpp"

namespace v3c {

template <class V, class P>
Status packing_information(V& v, P& p, unsigned j) {
  auto scope = v.scope(Name("packing_information", j), "ISO/IEC 23090-5 8.3.4.7");
  TRY(v.u(8, Name("pin_codec_id", j), p.pin_codec_id));
  TRY(v.u(1, Name("pin_occupancy_present_flag", j), p.pin_occupancy_present_flag));
  TRY(v.u(1, Name("pin_geometry_present_flag", j), p.pin_geometry_present_flag));
  TRY(v.u(1, Name("pin_attribute_present_flag", j), p.pin_attribute_present_flag));
  if (p.pin_occupancy_present_flag) {
    TRY(v.u(5, Name("pin_occupancy_2d_bit_depth_minus1", j), p.pin_occupancy_2d_bit_depth_minus1));
    TRY(v.u(1, Name("pin_occupancy_msb_align_flag", j), p.pin_occupancy_msb_align_flag));
    TRY(v.u(8, Name("pin_lossy_occupancy_compression_threshold", j),
            p.pin_lossy_occupancy_compression_threshold));
  }
  if (p.pin_geometry_present_flag) {
    TRY(v.u(5, Name("pin_geometry_2d_bit_depth_minus1", j), p.pin_geometry_2d_bit_depth_minus1));
    TRY(v.u(1, Name("pin_geometry_msb_align_flag", j), p.pin_geometry_msb_align_flag));
    TRY(v.u(5, Name("pin_geometry_3d_coordinates_bit_depth_minus1", j),
            p.pin_geometry_3d_coordinates_bit_depth_minus1));
  }
  if (p.pin_attribute_present_flag) {
    TRY(v.u(7, Name("pin_attribute_count", j), p.pin_attribute_count));
    TRY(v.resize(p.attributes, p.pin_attribute_count, 17, "pin_attribute_count"));
    for (unsigned i = 0; i < p.pin_attribute_count; ++i) {
      auto& a = p.attributes[i];
      TRY(v.u(4, Name("pin_attribute_type_id", j, i), a.pin_attribute_type_id,
              names::attribute_type));
      TRY(v.u(5, Name("pin_attribute_2d_bit_depth_minus1", j, i),
              a.pin_attribute_2d_bit_depth_minus1));
      TRY(v.u(1, Name("pin_attribute_msb_align_flag", j, i), a.pin_attribute_msb_align_flag));
      TRY(v.u(1, Name("pin_attribute_map_absolute_coding_persistence_flag", j, i),
              a.pin_attribute_map_absolute_coding_persistence_flag));
      TRY(v.u(6, Name("pin_attribute_dimension_minus1", j, i), a.pin_attribute_dimension_minus1));
      if (a.pin_attribute_dimension_minus1 == 0) {
        TRY(v.infer(Name("pin_attribute_dimension_partitions_minus1", j, i),
                    a.pin_attribute_dimension_partitions_minus1, 0));
      } else {
        TRY(v.u(6, Name("pin_attribute_dimension_partitions_minus1", j, i),
                a.pin_attribute_dimension_partitions_minus1));
      }
      TRY(partition_channels(
          v, "pin_attribute_partition_channels_minus1", a.pin_attribute_partition_channels_minus1,
          j, i, a.pin_attribute_dimension_minus1, a.pin_attribute_dimension_partitions_minus1));
    }
  }
  TRY(v.ue(Name("pin_regions_count_minus1", j), p.pin_regions_count_minus1));
  TRY(v.resize(p.regions, uint64_t{p.pin_regions_count_minus1} + 1, 107,
               "pin_regions_count_minus1"));
  for (unsigned i = 0; i <= p.pin_regions_count_minus1; ++i) {
    auto& r = p.regions[i];
    TRY(v.u(8, Name("pin_region_tile_id", j, i), r.pin_region_tile_id));
    TRY(v.u(2, Name("pin_region_type_id_minus2", j, i), r.pin_region_type_id_minus2));
    TRY(v.u(16, Name("pin_region_top_left_x", j, i), r.pin_region_top_left_x));
    TRY(v.u(16, Name("pin_region_top_left_y", j, i), r.pin_region_top_left_y));
    TRY(v.u(16, Name("pin_region_width_minus1", j, i), r.pin_region_width_minus1));
    TRY(v.u(16, Name("pin_region_height_minus1", j, i), r.pin_region_height_minus1));
    TRY(v.u(16, Name("pin_region_unpack_top_left_x", j, i), r.pin_region_unpack_top_left_x));
    TRY(v.u(16, Name("pin_region_unpack_top_left_y", j, i), r.pin_region_unpack_top_left_y));
    TRY(v.u(1, Name("pin_region_rotation_flag", j, i), r.pin_region_rotation_flag));
    const unsigned type = r.pin_region_type_id_minus2 + 2u;
    if (type == 4 /* V3C_AVD */ || type == 3 /* V3C_GVD */) {
      TRY(v.u(4, Name("pin_region_map_index", j, i), r.pin_region_map_index));
      TRY(v.u(1, Name("pin_region_auxiliary_data_flag", j, i), r.pin_region_auxiliary_data_flag));
    }
    if (type == 4) {
      TRY(v.u(7, Name("pin_region_attr_index", j, i), r.pin_region_attr_index));
      const unsigned k = r.pin_region_attr_index;
      if (k >= p.attributes.size()) {
        v.diagnose(Severity::error, "pin-region-attr-index",
                   "pin_region_attr_index " + std::to_string(k) + " names no packed attribute");
      } else if (p.attributes[k].pin_attribute_dimension_minus1 > 0) {
        TRY(v.u(5, Name("pin_region_attr_partition_index", j, i),
                r.pin_region_attr_partition_index));
      }
    }
  }
  return {};
}

template <class V, class E, class Atlases>
Status vps_packed_video_extension(V& v, E& e, const Atlases& atlases) {
  auto scope = v.scope("vps_packed_video_extension", "ISO/IEC 23090-5 8.3.4.9");
  TRY(v.resize(e.vps_packed_video_present_flag, atlases.size(), 1, "vps_atlas_count_minus1"));
  TRY(v.resize(e.packing, atlases.size(), 0, "vps_atlas_count_minus1"));
  for (size_t k = 0; k < atlases.size(); ++k) {
    const unsigned j = atlases[k].vps_atlas_id;
    bool flag = e.vps_packed_video_present_flag[k];
    TRY(v.u(1, Name("vps_packed_video_present_flag", j), flag));
    if constexpr (V::reading) e.vps_packed_video_present_flag[k] = flag;
    if (flag) TRY(packing_information(v, e.packing[k], j));
  }
  return {};
}

template Status packing_information(Measurer&, PackingInformation&, unsigned int);
template Status packing_information(Measurer&, const PackingInformation&, unsigned int);
template Status packing_information(Reader&, PackingInformation&, unsigned int);
template Status packing_information(Writer&, PackingInformation&, unsigned int);
template Status packing_information(Writer&, const PackingInformation&, unsigned int);
template Status vps_packed_video_extension(Measurer&, VpsPackedVideoExtension&,
                                           const std::vector<VpsAtlas, std::allocator<VpsAtlas> >&);
template Status vps_packed_video_extension(Measurer&, const VpsPackedVideoExtension&,
                                           const std::vector<VpsAtlas, std::allocator<VpsAtlas> >&);
template Status vps_packed_video_extension(Reader&, VpsPackedVideoExtension&,
                                           const std::vector<VpsAtlas, std::allocator<VpsAtlas> >&);
template Status vps_packed_video_extension(Writer&, VpsPackedVideoExtension&,
                                           const std::vector<VpsAtlas, std::allocator<VpsAtlas> >&);
template Status vps_packed_video_extension(Writer&, const VpsPackedVideoExtension&,
                                           const std::vector<VpsAtlas, std::allocator<VpsAtlas> >&);

}  // namespace v3c
