// The V-DMC VPS extension (ISO/IEC 23090-29; 8.3.4.11 and 8.3.4.12 in the V-DMC test model v14):
// mesh sub-bitstream codec, mesh attribute information and displacement information per atlas.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/v3c/names.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct DisplacementInformation {
  uint8_t di_displacement_codec_id = 0;
  bool di_1d_displacement_flag = false;
  uint16_t di_reserved_zero_15bits = 0;
};

struct VdmcMeshAttribute {
  uint8_t vps_ext_mesh_attribute_index = 0;
  uint8_t vps_ext_mesh_attribute_bit_depth_minus1 = 0;
  bool vps_ext_mesh_attribute_msb_align_flag = false;
  uint8_t vps_ext_mesh_attribute_type = 0;
};

struct VdmcAtlasExtension {
  uint8_t vps_ext_mesh_data_substream_codec_id = 0;
  uint8_t vps_ext_mesh_geo_3d_bit_depth_minus1 = 0;
  bool vps_ext_mesh_geo_3d_msb_align_flag = false;
  uint8_t vps_ext_mesh_data_attribute_count = 0;
  std::vector<VdmcMeshAttribute> mesh_attributes;
  bool vps_ext_ac_displacement_present_flag = false;
  DisplacementInformation displacement;
  bool vps_ext_consistent_attribute_frame_flag = false;
  std::vector<uint32_t> vps_ext_attribute_frame_width;
  std::vector<uint32_t> vps_ext_attribute_frame_height;
};

struct VpsVdmcExtension {
  std::vector<VdmcAtlasExtension> atlases;  // by atlas index k
};

template <class V, class D>
Status displacement_information(V& v, D& d, unsigned j);

// `nominal_frame_sizes[k]`: how many attribute frame sizes atlas k signals (one per attribute
// video, or one in all when vps_ext_consistent_attribute_frame_flag is set).
template <class V, class E, class Atlases, class CountFn>
Status vps_vdmc_extension(V& v, E& e, const Atlases& atlases, CountFn nominal_frame_sizes) {
  auto scope = v.scope("vps_vdmc_extension", "ISO/IEC 23090-29 8.3.4.11");
  TRY(v.resize(e.atlases, atlases.size(), 0, "vps_atlas_count_minus1"));
  for (size_t k = 0; k < atlases.size(); ++k) {
    const unsigned j = atlases[k].vps_atlas_id;
    auto& a = e.atlases[k];
    TRY(v.u(8, Name("vps_ext_mesh_data_substream_codec_id", j),
            a.vps_ext_mesh_data_substream_codec_id));
    TRY(v.u(5, Name("vps_ext_mesh_geo_3d_bit_depth_minus1", j),
            a.vps_ext_mesh_geo_3d_bit_depth_minus1));
    TRY(v.u(1, Name("vps_ext_mesh_geo_3d_msb_align_flag", j),
            a.vps_ext_mesh_geo_3d_msb_align_flag));
    TRY(v.u(8, Name("vps_ext_mesh_data_attribute_count", j), a.vps_ext_mesh_data_attribute_count));
    TRY(v.resize(a.mesh_attributes, a.vps_ext_mesh_data_attribute_count, 17,
                 "vps_ext_mesh_data_attribute_count"));
    for (unsigned i = 0; i < a.vps_ext_mesh_data_attribute_count; ++i) {
      auto& m = a.mesh_attributes[i];
      TRY(v.u(7, Name("vps_ext_mesh_attribute_index", j, i), m.vps_ext_mesh_attribute_index));
      TRY(v.u(5, Name("vps_ext_mesh_attribute_bit_depth_minus1", j, i),
              m.vps_ext_mesh_attribute_bit_depth_minus1));
      TRY(v.u(1, Name("vps_ext_mesh_attribute_msb_align_flag", j, i),
              m.vps_ext_mesh_attribute_msb_align_flag));
      TRY(v.u(4, Name("vps_ext_mesh_attribute_type", j, i), m.vps_ext_mesh_attribute_type,
              names::mesh_attribute_type));
    }
    TRY(v.u(1, Name("vps_ext_ac_displacement_present_flag", j),
            a.vps_ext_ac_displacement_present_flag));
    if (a.vps_ext_ac_displacement_present_flag) TRY(displacement_information(v, a.displacement, j));
    TRY(v.u(1, Name("vps_ext_consistent_attribute_frame_flag", j),
            a.vps_ext_consistent_attribute_frame_flag));
    const unsigned n = nominal_frame_sizes(k, a.vps_ext_consistent_attribute_frame_flag);
    TRY(v.resize(a.vps_ext_attribute_frame_width, n, 2, "attribute frame sizes"));
    TRY(v.resize(a.vps_ext_attribute_frame_height, n, 0, "attribute frame sizes"));
    for (unsigned i = 0; i < n; ++i) {
      TRY(v.ue(Name("vps_ext_attribute_frame_width", j, i), a.vps_ext_attribute_frame_width[i]));
      TRY(v.ue(Name("vps_ext_attribute_frame_height", j, i), a.vps_ext_attribute_frame_height[i]));
    }
  }
  return {};
}

}  // namespace v3c
