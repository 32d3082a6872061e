// asps_vdmc_extension (ISO/IEC 23090-29; 8.3.6.1.3 of the V-DMC test model v14): subdivision,
// displacement quantization and transform, attribute frames, projected texture coordinates.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/vdmc_parameters.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

enum VdmcTransformMethod : uint8_t { VDMC_TRANSFORM_NONE = 0, VDMC_TRANSFORM_LINEAR_LIFTING = 1 };

struct VdmcVuiParameters {
  std::vector<uint8_t> vdmc_vui_one_submesh_per_independent_unit_attribute_flag;
  bool vdmc_vui_one_submesh_per_independent_unit_geometry_flag = false;
};

struct AspsVdmcExtension {
  uint8_t asve_subdivision_iteration_count = 0;
  bool asve_lod_adaptive_subdivision_flag = false;
  bool asve_edge_based_subdivision_flag = false;
  std::vector<uint8_t> asve_subdivision_method;  // [iteration]
  uint16_t asve_subdivision_min_edge_length = 0;
  bool asve_1d_displacement_flag = false;
  bool asve_interpolate_subdivided_normals_flag = false;
  bool asve_quantization_parameters_present_flag = false;
  bool asve_inverse_quantization_offset_present_flag = false;
  int32_t asve_displacement_reference_qp_minus49 = 0;
  VdmcQuantizationParameters quantization;
  uint8_t asve_transform_method = 0;
  bool asve_lifting_offset_present_flag = false;
  bool asve_directional_lifting_present_flag = false;
  VdmcLiftingTransformParameters lifting;
  bool asve_attribute_information_present_flag = false;
  bool asve_consistent_attribute_frame_flag = false;
  uint8_t asve_attribute_frame_size_count = 0;
  std::vector<uint32_t> asve_attribute_frame_width;
  std::vector<uint32_t> asve_attribute_frame_height;
  std::vector<uint8_t> asve_attribute_subtexture_enabled_flag;
  bool asve_displacement_id_present_flag = false;
  bool asve_lod_patches_enable_flag = false;
  bool asve_packing_method = false;
  bool asve_projection_texcoord_enable_flag = false;
  bool asve_projection_texcoord_mapping_attribute_index_present_flag = false;
  uint8_t asve_projection_texcoord_mapping_attribute_index = 0;
  uint8_t asve_projection_texcoord_output_bit_depth_minus1 = 0;
  bool asve_projection_texcoord_bbox_bias_enable_flag = false;
  uint64_t asve_projection_texcoord_upscale_factor_minus1 = 0;
  uint8_t asve_projection_texcoord_log2_downscale_factor = 0;
  bool asve_projection_raw_texcoord_present_flag = false;
  uint8_t asve_projection_raw_texcoord_bit_depth_minus1 = 0;
  bool asve_vdmc_vui_parameters_present_flag = false;
  VdmcVuiParameters vui;

  // Derived: displacement components (DispComponents) and attribute frame sizes signalled.
  unsigned displacement_components() const { return asve_1d_displacement_flag ? 1 : 3; }
  unsigned attribute_nominal_frame_size_count() const {
    return asve_attribute_information_present_flag ? asve_attribute_frame_size_count : 0;
  }
};

template <class V, class E>
Status asps_vdmc_extension(V& v, E& e);

}  // namespace v3c
