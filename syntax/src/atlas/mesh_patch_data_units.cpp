// The descriptors of mesh_patch_data_units.hpp and their instantiations.
#include "v3c/syntax/atlas/mesh_patch_data_units.hpp"

namespace v3c {

template <class V, class M>
Status mesh_patch_data_unit(V& v, M& m, const AtlasTileContext& ctx) {
  auto scope = v.scope("mesh_patch_data_unit", "ISO/IEC 23090-29 8.3.7.3");
  const AspsVdmcExtension& asve = ctx.asps.vdmc;
  const unsigned type = ctx.ath.ath_type;
  TRY(v.ue("mdu_submesh_id", m.mdu_submesh_id));
  if (type == I_TILE_ATTR || type == P_TILE_ATTR) {
    // The model reads the flag of the first attribute whatever attribute the tile carries.
    if (!asve.asve_attribute_subtexture_enabled_flag.empty() &&
        asve.asve_attribute_subtexture_enabled_flag[0]) {
      TRY(v.ue("mdu_attributes_2d_pos_x", m.mdu_attributes_2d_pos_x));
      TRY(v.ue("mdu_attributes_2d_pos_y", m.mdu_attributes_2d_pos_y));
      TRY(v.ue("mdu_attributes_2d_size_x_minus1", m.mdu_attributes_2d_size_x_minus1));
      TRY(v.ue("mdu_attributes_2d_size_y_minus1", m.mdu_attributes_2d_size_y_minus1));
    }
    return {};
  }
  if (asve.asve_displacement_id_present_flag) {
    TRY(v.ue("mdu_displacement_id", m.mdu_displacement_id));
    TRY(v.infer("mdu_lod_idx", m.mdu_lod_idx, 0));
  } else {
    if (asve.asve_lod_patches_enable_flag) {
      TRY(v.ue("mdu_lod_idx", m.mdu_lod_idx));
    } else {
      TRY(v.infer("mdu_lod_idx", m.mdu_lod_idx, 0));
    }
    TRY(v.ue("mdu_geometry_2d_pos_x", m.mdu_geometry_2d_pos_x));
    TRY(v.ue("mdu_geometry_2d_pos_y", m.mdu_geometry_2d_pos_y));
    TRY(v.ue("mdu_geometry_2d_size_x_minus1", m.mdu_geometry_2d_size_x_minus1));
    TRY(v.ue("mdu_geometry_2d_size_y_minus1", m.mdu_geometry_2d_size_y_minus1));
  }
  if (m.mdu_lod_idx == 0) {
    TRY(v.u(1, "mdu_parameters_override_flag", m.mdu_parameters_override_flag));
    const bool override = m.mdu_parameters_override_flag;
    if (override) {
      TRY(v.u(1, "mdu_subdivision_iteration_count_present_flag",
              m.mdu_subdivision_iteration_count_present_flag));
    } else {
      TRY(v.infer("mdu_subdivision_iteration_count_present_flag",
                  m.mdu_subdivision_iteration_count_present_flag, 0));
    }
    const bool count_present = m.mdu_subdivision_iteration_count_present_flag;
    if (count_present) {
      TRY(v.u(3, "mdu_subdivision_iteration_count", m.mdu_subdivision_iteration_count));
    } else {
      TRY(v.infer("mdu_subdivision_iteration_count", m.mdu_subdivision_iteration_count,
                  afps_subdivision_iteration_count(ctx)));
    }
    const unsigned count = m.mdu_subdivision_iteration_count;
    if (count > m.mdu_subdivision_method.size())
      return v.fail("mdu_subdivision_iteration_count " + std::to_string(count) + " is beyond 7");
    if (override && count != 0) {
      TRY(v.u(1, "mdu_transform_method_present_flag", m.mdu_transform_method_present_flag));
    } else {
      TRY(v.infer("mdu_transform_method_present_flag", m.mdu_transform_method_present_flag, 0));
    }
    if (override && !count_present && count != 0) {
      TRY(v.u(1, "mdu_subdivision_method_present_flag", m.mdu_subdivision_method_present_flag));
    } else {
      TRY(v.infer("mdu_subdivision_method_present_flag", m.mdu_subdivision_method_present_flag,
                  override && count != 0));
    }
    if (override && asve.asve_quantization_parameters_present_flag && !count_present) {
      TRY(v.u(1, "mdu_quantization_present_flag", m.mdu_quantization_present_flag));
    } else {
      TRY(v.infer("mdu_quantization_present_flag", m.mdu_quantization_present_flag,
                  override && asve.asve_quantization_parameters_present_flag));
    }
    if (override && !m.mdu_transform_method_present_flag && count != 0) {
      TRY(v.u(1, "mdu_transform_parameters_present_flag", m.mdu_transform_parameters_present_flag));
    } else {
      TRY(v.infer("mdu_transform_parameters_present_flag", m.mdu_transform_parameters_present_flag,
                  override && count != 0));
    }
    if (m.mdu_subdivision_method_present_flag) {
      if (count > 1) {
        TRY(v.u(1, "mdu_lod_adaptive_subdivision_flag", m.mdu_lod_adaptive_subdivision_flag));
      } else {
        TRY(v.infer("mdu_lod_adaptive_subdivision_flag", m.mdu_lod_adaptive_subdivision_flag, 0));
      }
      for (unsigned it = 0; it < count; ++it) {
        if (m.mdu_lod_adaptive_subdivision_flag || it == 0) {
          TRY(v.u(3, Name("mdu_subdivision_method", it), m.mdu_subdivision_method[it]));
        } else {
          TRY(v.infer(Name("mdu_subdivision_method", it), m.mdu_subdivision_method[it],
                      m.mdu_subdivision_method[0]));
        }
      }
    }
    if (asve.asve_edge_based_subdivision_flag && count != 0) {
      TRY(v.u(1, "mdu_edge_based_subdivision_flag", m.mdu_edge_based_subdivision_flag));
      if (m.mdu_edge_based_subdivision_flag)
        TRY(v.u(16, "mdu_subdivision_min_edge_length", m.mdu_subdivision_min_edge_length));
    }
    if (m.mdu_quantization_present_flag) {
      auto* q = boxed_structure<V>(m.quantization);
      if (!q)
        return v.fail(
            "mdu_quantization_present_flag is 1 but the patch holds no quantization parameters");
      TRY(vdmc_quantization_parameters(v, *q, 2, count, asve.displacement_components()));
    }
    if (asve.asve_inverse_quantization_offset_present_flag) {
      TRY(v.u(1, "mdu_inverse_quantization_offset_enable_flag",
              m.mdu_inverse_quantization_offset_enable_flag));
      if (m.mdu_inverse_quantization_offset_enable_flag)
        TRY(iq_offset_values(v, m.iq_offsets, kMduIqOffsetNames, count + 1,
                             asve.displacement_components()));
    }
    TRY(v.u(1, "mdu_displacement_coordinate_system", m.mdu_displacement_coordinate_system));
    if (m.mdu_transform_method_present_flag) {
      TRY(v.u(3, "mdu_transform_method", m.mdu_transform_method));
    } else {
      TRY(v.infer("mdu_transform_method", m.mdu_transform_method, afps_transform_method(ctx)));
    }
    if (m.mdu_transform_method == VDMC_TRANSFORM_LINEAR_LIFTING) {
      if (asve.asve_lifting_offset_present_flag) {
        TRY(v.u(1, "mdu_lifting_offset_present_flag", m.mdu_lifting_offset_present_flag));
        if (m.mdu_lifting_offset_present_flag) {
          TRY(v.resize(m.lifting_offsets, count, 2, "mdu_subdivision_iteration_count"));
          for (unsigned i = 0; i < count; ++i) {
            auto& o = m.lifting_offsets[i];
            TRY(v.se(Name("mdu_lifting_offset_values_numerator", i),
                     o.mdu_lifting_offset_values_numerator));
            TRY(v.ue(Name("mdu_lifting_offset_values_denominator_minus1", i),
                     o.mdu_lifting_offset_values_denominator_minus1));
          }
        }
      }
      if (asve.asve_directional_lifting_present_flag) {
        TRY(v.u(1, "mdu_directional_lifting_present_flag", m.mdu_directional_lifting_present_flag));
        if (m.mdu_directional_lifting_present_flag) {
          TRY(v.se("mdu_directional_lifting_mean_num", m.mdu_directional_lifting_mean_num));
          TRY(v.ue("mdu_directional_lifting_mean_deno_minus1",
                   m.mdu_directional_lifting_mean_deno_minus1));
          TRY(v.ue("mdu_directional_lifting_std_num", m.mdu_directional_lifting_std_num));
          TRY(v.ue("mdu_directional_lifting_std_deno_minus1",
                   m.mdu_directional_lifting_std_deno_minus1));
        }
      }
      if (m.mdu_transform_parameters_present_flag) {
        auto* l = boxed_structure<V>(m.lifting);
        if (!l)
          return v.fail(
              "mdu_transform_parameters_present_flag is 1 but the patch holds no lifting transform "
              "parameters");
        TRY(vdmc_lifting_transform_parameters(v, *l, 2, count,
                                              asve.asve_directional_lifting_present_flag));
      }
    }
  }
  const unsigned bits = 2u * ctx.asps.asps_log2_patch_packing_block_size;
  const unsigned levels =
      asve.asve_displacement_id_present_flag || !asve.asve_lod_patches_enable_flag
          ? m.mdu_subdivision_iteration_count + 1u
          : 1u;
  TRY(v.resize(m.blocks, levels, 1 + bits, "levels of detail"));
  for (unsigned i = 0; i < levels; ++i) {
    TRY(v.ue(Name("mdu_block_count", i), m.blocks[i].mdu_block_count));
    TRY(v.u(bits, Name("mdu_last_pos_in_block", i), m.blocks[i].mdu_last_pos_in_block));
  }
  if (m.mdu_lod_idx == 0 && asve.asve_projection_texcoord_enable_flag) {
    const AfpsVdmcExtension& afve = ctx.afps.vdmc;
    const int submesh = afve.submesh_index(m.mdu_submesh_id);
    if (submesh < 0)
      return v.fail("mdu_submesh_id " + std::to_string(m.mdu_submesh_id) +
                    " names no submesh of the atlas frame parameter set");
    const auto idx = static_cast<size_t>(submesh);
    if (idx < afve.afve_projection_texcoord_present_flag.size() &&
        afve.afve_projection_texcoord_present_flag[idx]) {
      auto* t = boxed_structure<V>(m.texture_projection);
      if (!t)
        return v.fail(
            "the submesh has projected texture coordinates but the patch holds no "
            "texture_projection_information");
      TRY(texture_projection_information(v, *t, ctx.asps));
    }
  }
  return {};
}

template <class V, class S>
Status skip_mesh_patch_data_unit(V& v, S& /*s*/) {
  auto scope = v.scope("skip_mesh_patch_data_unit", "ISO/IEC 23090-29 8.3.7.4");
  return {};
}

template <class V, class D>
Status directional_lifting_deltas(V& v, D& d, const DeltaNames& nm) {
  TRY(v.se(nm.directional_lifting_delta_mean_num, d.directional_lifting_delta_mean_num));
  TRY(v.se(nm.directional_lifting_delta_mean_deno, d.directional_lifting_delta_mean_deno));
  TRY(v.se(nm.directional_lifting_delta_std_num, d.directional_lifting_delta_std_num));
  TRY(v.se(nm.directional_lifting_delta_std_deno, d.directional_lifting_delta_std_deno));
  return {};
}

template <class V, class M>
Status merge_mesh_patch_data_unit(V& v, M& m, const AtlasTileContext& ctx) {
  auto scope = v.scope("merge_mesh_patch_data_unit", "ISO/IEC 23090-29 8.3.7.5");
  const AspsVdmcExtension& asve = ctx.asps.vdmc;
  if (num_ref_idx_active(ctx) > 1) {
    TRY(v.ue("mmdu_ref_index", m.mmdu_ref_index));
  } else {
    TRY(v.infer("mmdu_ref_index", m.mmdu_ref_index, 0));
  }
  // The count is coded here, not taken from the reference patch, only where the offsets need it.
  if (asve.asve_inverse_quantization_offset_present_flag || asve.asve_lifting_offset_present_flag) {
    TRY(v.u(1, "mmdu_subdivision_iteration_count_present_flag",
            m.mmdu_subdivision_iteration_count_present_flag));
  } else {
    TRY(v.infer("mmdu_subdivision_iteration_count_present_flag",
                m.mmdu_subdivision_iteration_count_present_flag, 0));
  }
  if (m.mmdu_subdivision_iteration_count_present_flag) {
    TRY(v.u(3, "mmdu_subdivision_iteration_count", m.mmdu_subdivision_iteration_count));
  } else {
    TRY(v.infer("mmdu_subdivision_iteration_count", m.mmdu_subdivision_iteration_count,
                afps_subdivision_iteration_count(ctx)));
  }
  const unsigned count = m.mmdu_subdivision_iteration_count;
  if (asve.asve_inverse_quantization_offset_present_flag) {
    TRY(v.u(1, "mmdu_inverse_quantization_offset_enable_flag",
            m.mmdu_inverse_quantization_offset_enable_flag));
    if (m.mmdu_inverse_quantization_offset_enable_flag)
      TRY(iq_offset_values(v, m.iq_offsets, kMmduIqOffsetNames, count + 1,
                           asve.displacement_components()));
  }
  if (asve.asve_lifting_offset_present_flag) {
    TRY(v.u(1, "mmdu_lifting_offset_present_flag", m.mmdu_lifting_offset_present_flag));
    if (m.mmdu_lifting_offset_present_flag)
      TRY(lifting_offset_deltas(v, m.lifting_offsets, kMmduDeltaNames, count));
  }
  if (asve.asve_directional_lifting_present_flag) {
    TRY(v.u(1, "mmdu_directional_lifting_present_flag", m.mmdu_directional_lifting_present_flag));
    if (m.mmdu_directional_lifting_present_flag)
      TRY(directional_lifting_deltas(v, m.directional_lifting, kMmduDeltaNames));
  }
  if (asve.asve_projection_texcoord_enable_flag) {
    TRY(v.u(1, "mmdu_texture_projection_present_flag", m.mmdu_texture_projection_present_flag));
    if (m.mmdu_texture_projection_present_flag) {
      auto* t = boxed_structure<V>(m.texture_projection);
      if (!t)
        return v.fail(
            "mmdu_texture_projection_present_flag is 1 but the patch holds no "
            "texture_projection_merge_information");
      TRY(texture_projection_merge_information(v, *t, ctx.asps));
    }
  }
  return {};
}

template <class V, class M>
Status inter_mesh_patch_data_unit(V& v, M& m, const AtlasTileContext& ctx) {
  auto scope = v.scope("inter_mesh_patch_data_unit", "ISO/IEC 23090-29 8.3.7.6");
  const AspsVdmcExtension& asve = ctx.asps.vdmc;
  if (num_ref_idx_active(ctx) > 1) {
    TRY(v.ue("imdu_ref_index", m.imdu_ref_index));
  } else {
    TRY(v.infer("imdu_ref_index", m.imdu_ref_index, 0));
  }
  TRY(v.se("imdu_patch_index", m.imdu_patch_index));
  if (!asve.asve_displacement_id_present_flag) {
    if (asve.asve_lod_patches_enable_flag) {
      TRY(v.ue("imdu_lod_idx", m.imdu_lod_idx));
    } else {
      TRY(v.infer("imdu_lod_idx", m.imdu_lod_idx, 0));
    }
    TRY(v.se("imdu_2d_delta_pos_x", m.imdu_2d_delta_pos_x));
    TRY(v.se("imdu_2d_delta_pos_y", m.imdu_2d_delta_pos_y));
    TRY(v.se("imdu_2d_delta_size_x", m.imdu_2d_delta_size_x));
    TRY(v.se("imdu_2d_delta_size_y", m.imdu_2d_delta_size_y));
  } else {
    TRY(v.infer("imdu_lod_idx", m.imdu_lod_idx, 0));
  }
  if (m.imdu_lod_idx == 0) {
    TRY(v.u(1, "imdu_subdivision_iteration_count_present_flag",
            m.imdu_subdivision_iteration_count_present_flag));
    if (m.imdu_subdivision_iteration_count_present_flag) {
      TRY(v.u(3, "imdu_subdivision_iteration_count", m.imdu_subdivision_iteration_count));
    } else {
      TRY(v.infer("imdu_subdivision_iteration_count", m.imdu_subdivision_iteration_count,
                  afps_subdivision_iteration_count(ctx)));
    }
    const unsigned count = m.imdu_subdivision_iteration_count;
    if (asve.asve_inverse_quantization_offset_present_flag) {
      TRY(v.u(1, "imdu_inverse_quantization_offset_enable_flag",
              m.imdu_inverse_quantization_offset_enable_flag));
      if (m.imdu_inverse_quantization_offset_enable_flag)
        TRY(iq_offset_values(v, m.iq_offsets, kImduIqOffsetNames, count + 1,
                             asve.displacement_components()));
    }
    if (count != 0) {
      TRY(v.u(1, "imdu_transform_parameters_present_flag",
              m.imdu_transform_parameters_present_flag));
    } else {
      TRY(v.infer("imdu_transform_parameters_present_flag",
                  m.imdu_transform_parameters_present_flag, 0));
    }
    TRY(v.u(1, "imdu_transform_method_present_flag", m.imdu_transform_method_present_flag));
    if (m.imdu_transform_method_present_flag) {
      TRY(v.u(3, "imdu_transform_method", m.imdu_transform_method));
    } else {
      TRY(v.infer("imdu_transform_method", m.imdu_transform_method, afps_transform_method(ctx)));
    }
    const bool lifting = m.imdu_transform_method == VDMC_TRANSFORM_LINEAR_LIFTING;
    if (lifting && asve.asve_lifting_offset_present_flag) {
      TRY(v.u(1, "imdu_lifting_offset_present_flag", m.imdu_lifting_offset_present_flag));
      if (m.imdu_lifting_offset_present_flag)
        TRY(lifting_offset_deltas(v, m.lifting_offsets, kImduDeltaNames, count));
    }
    if (lifting && asve.asve_directional_lifting_present_flag) {
      TRY(v.u(1, "imdu_directional_lifting_present_flag", m.imdu_directional_lifting_present_flag));
      if (m.imdu_directional_lifting_present_flag)
        TRY(directional_lifting_deltas(v, m.directional_lifting, kImduDeltaNames));
    }
    if (lifting && m.imdu_transform_parameters_present_flag && count != 0) {
      auto* l = boxed_structure<V>(m.lifting);
      if (!l)
        return v.fail(
            "imdu_transform_parameters_present_flag is 1 but the patch holds no lifting transform "
            "parameters");
      TRY(vdmc_lifting_transform_parameters(v, *l, 2, count,
                                            asve.asve_directional_lifting_present_flag));
    }
    if (asve.asve_projection_texcoord_enable_flag) {
      TRY(v.u(1, "imdu_texture_projection_present_flag", m.imdu_texture_projection_present_flag));
      if (m.imdu_texture_projection_present_flag) {
        auto* t = boxed_structure<V>(m.texture_projection);
        if (!t)
          return v.fail(
              "imdu_texture_projection_present_flag is 1 but the patch holds no "
              "texture_projection_inter_information");
        TRY(texture_projection_inter_information(v, *t, ctx.asps));
      }
    }
  }
  const unsigned levels =
      asve.asve_displacement_id_present_flag || !asve.asve_lod_patches_enable_flag
          ? m.imdu_subdivision_iteration_count + 1u
          : 1u;
  TRY(v.resize(m.blocks, levels, 2, "levels of detail"));
  for (unsigned i = 0; i < levels; ++i) {
    TRY(v.se(Name("imdu_delta_block_count", i), m.blocks[i].imdu_delta_block_count));
    TRY(v.se(Name("imdu_delta_last_pos_in_block", i), m.blocks[i].imdu_delta_last_pos_in_block));
  }
  return {};
}

template Status inter_mesh_patch_data_unit(Measurer&, const InterMeshPatchDataUnit&,
                                           const AtlasTileContext&);
template Status inter_mesh_patch_data_unit(Reader&, InterMeshPatchDataUnit&,
                                           const AtlasTileContext&);
template Status inter_mesh_patch_data_unit(Writer&, const InterMeshPatchDataUnit&,
                                           const AtlasTileContext&);
template Status merge_mesh_patch_data_unit(Measurer&, const MergeMeshPatchDataUnit&,
                                           const AtlasTileContext&);
template Status merge_mesh_patch_data_unit(Reader&, MergeMeshPatchDataUnit&,
                                           const AtlasTileContext&);
template Status merge_mesh_patch_data_unit(Writer&, const MergeMeshPatchDataUnit&,
                                           const AtlasTileContext&);
template Status mesh_patch_data_unit(Measurer&, const MeshPatchDataUnit&, const AtlasTileContext&);
template Status mesh_patch_data_unit(Reader&, MeshPatchDataUnit&, const AtlasTileContext&);
template Status mesh_patch_data_unit(Writer&, const MeshPatchDataUnit&, const AtlasTileContext&);
template Status skip_mesh_patch_data_unit(Measurer&, const SkipMeshPatchDataUnit&);
template Status skip_mesh_patch_data_unit(Reader&, SkipMeshPatchDataUnit&);
template Status skip_mesh_patch_data_unit(Writer&, const SkipMeshPatchDataUnit&);

}  // namespace v3c
