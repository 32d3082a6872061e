// The descriptors of asps_vdmc_extension.hpp and their instantiations.
#include "v3c/syntax/atlas/asps_vdmc_extension.hpp"

namespace v3c {

template <class V, class P>
Status vdmc_vui_parameters(V& v, P& p, unsigned attribute_videos) {
  auto scope = v.scope("vdmc_vui_parameters");
  TRY(v.resize(p.vdmc_vui_one_submesh_per_independent_unit_attribute_flag, attribute_videos, 1,
               "attribute videos"));
  for (unsigned d = 0; d < attribute_videos; ++d)
    TRY(v.u(1, Name("vdmc_vui_one_submesh_per_independent_unit_attribute_flag", d),
            p.vdmc_vui_one_submesh_per_independent_unit_attribute_flag[d]));
  TRY(v.u(1, "vdmc_vui_one_submesh_per_independent_unit_geometry_flag",
          p.vdmc_vui_one_submesh_per_independent_unit_geometry_flag));
  return {};
}

template <class V, class E>
Status asps_vdmc_extension(V& v, E& e) {
  auto scope = v.scope("asps_vdmc_extension", "ISO/IEC 23090-29 8.3.6.1.3");
  TRY(v.u(3, "asve_subdivision_iteration_count", e.asve_subdivision_iteration_count));
  const unsigned count = e.asve_subdivision_iteration_count;
  if (count > 1) {
    TRY(v.u(1, "asve_lod_adaptive_subdivision_flag", e.asve_lod_adaptive_subdivision_flag));
  } else {
    TRY(v.infer("asve_lod_adaptive_subdivision_flag", e.asve_lod_adaptive_subdivision_flag, 0));
  }
  TRY(v.u(1, "asve_edge_based_subdivision_flag", e.asve_edge_based_subdivision_flag));
  TRY(v.resize(e.asve_subdivision_method, count, 0, "asve_subdivision_iteration_count"));
  for (unsigned it = 0; it < count; ++it) {
    if (e.asve_lod_adaptive_subdivision_flag || it == 0) {
      TRY(v.u(3, Name("asve_subdivision_method", it), e.asve_subdivision_method[it]));
    } else {
      TRY(v.infer(Name("asve_subdivision_method", it), e.asve_subdivision_method[it],
                  e.asve_subdivision_method[0]));
    }
  }
  if (e.asve_edge_based_subdivision_flag && count != 0)
    TRY(v.u(16, "asve_subdivision_min_edge_length", e.asve_subdivision_min_edge_length));
  TRY(v.u(1, "asve_1d_displacement_flag", e.asve_1d_displacement_flag));
  TRY(v.u(1, "asve_interpolate_subdivided_normals_flag",
          e.asve_interpolate_subdivided_normals_flag));
  TRY(v.u(1, "asve_quantization_parameters_present_flag",
          e.asve_quantization_parameters_present_flag));
  if (e.asve_quantization_parameters_present_flag) {
    TRY(v.u(1, "asve_inverse_quantization_offset_present_flag",
            e.asve_inverse_quantization_offset_present_flag));
    TRY(v.se("asve_displacement_reference_qp_minus49", e.asve_displacement_reference_qp_minus49));
    TRY(vdmc_quantization_parameters(v, e.quantization, 0, count, e.displacement_components()));
  }
  if (count != 0) {
    TRY(v.u(3, "asve_transform_method", e.asve_transform_method));
  } else {
    TRY(v.infer("asve_transform_method", e.asve_transform_method, 0));
  }
  TRY(v.u(1, "asve_lifting_offset_present_flag", e.asve_lifting_offset_present_flag));
  TRY(v.u(1, "asve_directional_lifting_present_flag", e.asve_directional_lifting_present_flag));
  if (e.asve_transform_method == VDMC_TRANSFORM_LINEAR_LIFTING)
    TRY(vdmc_lifting_transform_parameters(v, e.lifting, 0, count,
                                          e.asve_directional_lifting_present_flag));
  TRY(v.u(1, "asve_attribute_information_present_flag", e.asve_attribute_information_present_flag));
  if (e.asve_attribute_information_present_flag) {
    TRY(v.u(1, "asve_consistent_attribute_frame_flag", e.asve_consistent_attribute_frame_flag));
    if (!e.asve_consistent_attribute_frame_flag) {
      TRY(v.u(7, "asve_attribute_frame_size_count", e.asve_attribute_frame_size_count));
    } else {
      TRY(v.infer("asve_attribute_frame_size_count", e.asve_attribute_frame_size_count, 1));
    }
    const unsigned n = e.asve_attribute_frame_size_count;
    TRY(v.resize(e.asve_attribute_frame_width, n, 3, "asve_attribute_frame_size_count"));
    TRY(v.resize(e.asve_attribute_frame_height, n, 0, "asve_attribute_frame_size_count"));
    TRY(v.resize(e.asve_attribute_subtexture_enabled_flag, n, 0,
                 "asve_attribute_frame_size_count"));
    for (unsigned i = 0; i < n; ++i) {
      TRY(v.ue(Name("asve_attribute_frame_width", i), e.asve_attribute_frame_width[i]));
      TRY(v.ue(Name("asve_attribute_frame_height", i), e.asve_attribute_frame_height[i]));
      TRY(v.u(1, Name("asve_attribute_subtexture_enabled_flag", i),
              e.asve_attribute_subtexture_enabled_flag[i]));
    }
  }
  TRY(v.u(1, "asve_displacement_id_present_flag", e.asve_displacement_id_present_flag));
  TRY(v.u(1, "asve_lod_patches_enable_flag", e.asve_lod_patches_enable_flag));
  TRY(v.u(1, "asve_packing_method", e.asve_packing_method));
  TRY(v.u(1, "asve_projection_texcoord_enable_flag", e.asve_projection_texcoord_enable_flag));
  if (e.asve_projection_texcoord_enable_flag) {
    TRY(v.u(1, "asve_projection_texcoord_mapping_attribute_index_present_flag",
            e.asve_projection_texcoord_mapping_attribute_index_present_flag));
    if (e.asve_projection_texcoord_mapping_attribute_index_present_flag)
      TRY(v.u(7, "asve_projection_texcoord_mapping_attribute_index",
              e.asve_projection_texcoord_mapping_attribute_index));
    TRY(v.u(5, "asve_projection_texcoord_output_bit_depth_minus1",
            e.asve_projection_texcoord_output_bit_depth_minus1));
    TRY(v.u(1, "asve_projection_texcoord_bbox_bias_enable_flag",
            e.asve_projection_texcoord_bbox_bias_enable_flag));
    TRY(v.u(40, "asve_projection_texcoord_upscale_factor_minus1",
            e.asve_projection_texcoord_upscale_factor_minus1));
    TRY(v.u(6, "asve_projection_texcoord_log2_downscale_factor",
            e.asve_projection_texcoord_log2_downscale_factor));
    TRY(v.u(1, "asve_projection_raw_texcoord_present_flag",
            e.asve_projection_raw_texcoord_present_flag));
    if (e.asve_projection_raw_texcoord_present_flag)
      TRY(v.u(4, "asve_projection_raw_texcoord_bit_depth_minus1",
              e.asve_projection_raw_texcoord_bit_depth_minus1));
  }
  TRY(v.u(1, "asve_vdmc_vui_parameters_present_flag", e.asve_vdmc_vui_parameters_present_flag));
  if (e.asve_vdmc_vui_parameters_present_flag)
    TRY(vdmc_vui_parameters(v, e.vui, e.attribute_nominal_frame_size_count()));
  return {};
}

template Status asps_vdmc_extension(Measurer&, const AspsVdmcExtension&);
template Status asps_vdmc_extension(Reader&, AspsVdmcExtension&);
template Status asps_vdmc_extension(Writer&, AspsVdmcExtension&);
template Status asps_vdmc_extension(Writer&, const AspsVdmcExtension&);

}  // namespace v3c
