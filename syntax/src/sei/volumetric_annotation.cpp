// The descriptors of volumetric_annotation.hpp and their instantiations.
#include "v3c/syntax/sei/volumetric_annotation.hpp"

namespace v3c {

template <class V, class U>
Status scene_object_update(V& v, U& o, const SceneObjectInformation& s) {
  const uint32_t k = o.soi_object_idx;
  TRY(v.u(1, Name("soi_object_cancel_flag", k), o.soi_object_cancel_flag));
  if (o.soi_object_cancel_flag) return {};
  if (s.soi_object_label_present_flag) {
    TRY(v.u(1, Name("soi_object_label_update_flag", k), o.soi_object_label_update_flag));
    if (o.soi_object_label_update_flag)
      TRY(v.ue(Name("soi_object_label_idx", k), o.soi_object_label_idx));
  }
  if (s.soi_priority_present_flag) {
    TRY(v.u(1, Name("soi_priority_update_flag", k), o.soi_priority_update_flag));
    if (o.soi_priority_update_flag)
      TRY(v.u(4, Name("soi_priority_value", k), o.soi_priority_value));
  }
  if (s.soi_object_hidden_present_flag)
    TRY(v.u(1, Name("soi_object_hidden_flag", k), o.soi_object_hidden_flag));
  if (s.soi_object_dependency_present_flag) {
    TRY(v.u(1, Name("soi_object_dependency_update_flag", k), o.soi_object_dependency_update_flag));
    if (o.soi_object_dependency_update_flag) {
      TRY(v.u(4, Name("soi_object_num_dependencies", k), o.soi_object_num_dependencies));
      TRY(v.resize(o.soi_object_dependency_idx, o.soi_object_num_dependencies, 0,
                   "soi_object_num_dependencies"));
      for (unsigned j = 0; j < o.soi_object_num_dependencies; ++j)
        TRY(v.u(s.soi_log2_max_object_dependency_idx, Name("soi_object_dependency_idx", k, j),
                o.soi_object_dependency_idx[j]));
    }
  }
  if (s.soi_visibility_cones_present_flag) {
    TRY(v.u(1, Name("soi_visibility_cones_update_flag", k), o.soi_visibility_cones_update_flag));
    if (o.soi_visibility_cones_update_flag) {
      TRY(sei_detail::i_n(v, 16, Name("soi_direction_x", k), o.soi_direction_x));
      TRY(sei_detail::i_n(v, 16, Name("soi_direction_y", k), o.soi_direction_y));
      TRY(sei_detail::i_n(v, 16, Name("soi_direction_z", k), o.soi_direction_z));
      TRY(v.u(16, Name("soi_angle", k), o.soi_angle));
    }
  }
  if (s.soi_3d_bounding_box_present_flag) {
    TRY(v.u(1, Name("soi_3d_bounding_box_update_flag", k), o.soi_3d_bounding_box_update_flag));
    if (o.soi_3d_bounding_box_update_flag) {
      TRY(v.ue(Name("soi_3d_bounding_box_x", k), o.soi_3d_bounding_box_x));
      TRY(v.ue(Name("soi_3d_bounding_box_y", k), o.soi_3d_bounding_box_y));
      TRY(v.ue(Name("soi_3d_bounding_box_z", k), o.soi_3d_bounding_box_z));
      TRY(v.ue(Name("soi_3d_bounding_box_size_x", k), o.soi_3d_bounding_box_size_x));
      TRY(v.ue(Name("soi_3d_bounding_box_size_y", k), o.soi_3d_bounding_box_size_y));
      TRY(v.ue(Name("soi_3d_bounding_box_size_z", k), o.soi_3d_bounding_box_size_z));
    }
  }
  if (s.soi_collision_shape_present_flag) {
    TRY(v.u(1, Name("soi_collision_shape_update_flag", k), o.soi_collision_shape_update_flag));
    if (o.soi_collision_shape_update_flag)
      TRY(v.u(16, Name("soi_collision_shape_id", k), o.soi_collision_shape_id));
  }
  if (s.soi_point_style_present_flag) {
    TRY(v.u(1, Name("soi_point_style_update_flag", k), o.soi_point_style_update_flag));
    if (o.soi_point_style_update_flag) {
      TRY(v.u(8, Name("soi_point_shape_id", k), o.soi_point_shape_id));
      TRY(v.u(16, Name("soi_point_size", k), o.soi_point_size));
    }
  }
  if (s.soi_material_id_present_flag) {
    TRY(v.u(1, Name("soi_material_id_update_flag", k), o.soi_material_id_update_flag));
    if (o.soi_material_id_update_flag) TRY(v.u(16, Name("soi_material_id", k), o.soi_material_id));
  }
  return {};
}

template <class V, class S>
Status scene_object_information(V& v, S& s) {
  auto scope = v.scope("scene_object_information", "ISO/IEC 23090-5 F.2.8.1");
  TRY(v.u(1, "soi_persistence_flag", s.soi_persistence_flag));
  TRY(v.u(1, "soi_reset_flag", s.soi_reset_flag));
  TRY(v.ue("soi_num_object_updates", s.soi_num_object_updates));
  if (s.soi_num_object_updates == 0) return {};
  TRY(v.u(1, "soi_simple_objects_flag", s.soi_simple_objects_flag));
  if (!s.soi_simple_objects_flag) {
    TRY(v.u(1, "soi_object_label_present_flag", s.soi_object_label_present_flag));
    TRY(v.u(1, "soi_priority_present_flag", s.soi_priority_present_flag));
    TRY(v.u(1, "soi_object_hidden_present_flag", s.soi_object_hidden_present_flag));
    TRY(v.u(1, "soi_object_dependency_present_flag", s.soi_object_dependency_present_flag));
    TRY(v.u(1, "soi_visibility_cones_present_flag", s.soi_visibility_cones_present_flag));
    TRY(v.u(1, "soi_3d_bounding_box_present_flag", s.soi_3d_bounding_box_present_flag));
    TRY(v.u(1, "soi_collision_shape_present_flag", s.soi_collision_shape_present_flag));
    TRY(v.u(1, "soi_point_style_present_flag", s.soi_point_style_present_flag));
    TRY(v.u(1, "soi_material_id_present_flag", s.soi_material_id_present_flag));
    TRY(v.u(1, "soi_extension_present_flag", s.soi_extension_present_flag));
  } else {
    TRY(v.infer("soi_object_label_present_flag", s.soi_object_label_present_flag, 0));
    TRY(v.infer("soi_priority_present_flag", s.soi_priority_present_flag, 0));
    TRY(v.infer("soi_object_hidden_present_flag", s.soi_object_hidden_present_flag, 0));
    TRY(v.infer("soi_object_dependency_present_flag", s.soi_object_dependency_present_flag, 0));
    TRY(v.infer("soi_visibility_cones_present_flag", s.soi_visibility_cones_present_flag, 0));
    TRY(v.infer("soi_3d_bounding_box_present_flag", s.soi_3d_bounding_box_present_flag, 0));
    TRY(v.infer("soi_collision_shape_present_flag", s.soi_collision_shape_present_flag, 0));
    TRY(v.infer("soi_point_style_present_flag", s.soi_point_style_present_flag, 0));
    TRY(v.infer("soi_material_id_present_flag", s.soi_material_id_present_flag, 0));
    TRY(v.infer("soi_extension_present_flag", s.soi_extension_present_flag, 0));
  }
  if (s.soi_3d_bounding_box_present_flag) {
    TRY(v.u(5, "soi_3d_bounding_box_scale_log2", s.soi_3d_bounding_box_scale_log2));
    TRY(v.u(5, "soi_3d_bounding_box_precision_minus8", s.soi_3d_bounding_box_precision_minus8));
  }
  TRY(v.u(5, "soi_log2_max_object_idx_updated_minus1", s.soi_log2_max_object_idx_updated_minus1));
  if (s.soi_object_dependency_present_flag)
    TRY(v.u(5, "soi_log2_max_object_dependency_idx", s.soi_log2_max_object_dependency_idx));
  const unsigned idx_bits = s.soi_log2_max_object_idx_updated_minus1 + 1u;
  TRY(v.resize(s.updates, s.soi_num_object_updates, idx_bits + 1, "soi_num_object_updates"));
  for (uint32_t i = 0; i < s.soi_num_object_updates; ++i) {
    auto& o = s.updates[i];
    TRY(v.u(idx_bits, Name("soi_object_idx", i), o.soi_object_idx));
    TRY(scene_object_update(v, o, s));
  }
  return {};
}

template <class V, class S>
Status object_label_information(V& v, S& s) {
  auto scope = v.scope("object_label_information", "ISO/IEC 23090-5 F.2.8.2");
  const auto align = [&v]() -> Status {
    const auto k = static_cast<unsigned>((8 - (v.position() & 7)) & 7);
    uint8_t zeros = 0;
    if (k) TRY(v.fixed(k, "oli_bit_equal_to_zero", zeros, 0));
    return {};
  };
  TRY(v.u(1, "oli_cancel_flag", s.oli_cancel_flag));
  if (s.oli_cancel_flag) return {};
  TRY(v.u(1, "oli_label_language_present_flag", s.oli_label_language_present_flag));
  if (s.oli_label_language_present_flag) {
    TRY(align());
    TRY(sei_detail::st(v, "oli_label_language", s.oli_label_language));
  }
  TRY(v.ue("oli_num_label_updates", s.oli_num_label_updates));
  TRY(v.resize(s.updates, s.oli_num_label_updates, 2, "oli_num_label_updates"));
  for (uint32_t i = 0; i < s.oli_num_label_updates; ++i) {
    auto& u = s.updates[i];
    TRY(v.ue(Name("oli_label_idx", i), u.oli_label_idx));
    TRY(v.u(1, "oli_label_cancel_flag", u.oli_label_cancel_flag));
    if (!u.oli_label_cancel_flag) {
      TRY(align());
      TRY(sei_detail::st(v, Name("oli_label", u.oli_label_idx), u.oli_label));
    }
  }
  TRY(v.u(1, "oli_persistence_flag", s.oli_persistence_flag));
  return {};
}

template <class V, class S>
Status patch_information(V& v, S& s) {
  auto scope = v.scope("patch_information", "ISO/IEC 23090-5 F.2.8.3");
  TRY(v.u(1, "pi_persistence_flag", s.pi_persistence_flag));
  TRY(v.u(1, "pi_reset_flag", s.pi_reset_flag));
  TRY(v.ue("pi_num_tile_updates", s.pi_num_tile_updates));
  if (s.pi_num_tile_updates > 0) {
    TRY(v.u(5, "pi_log2_max_object_idx_tracked_minus1", s.pi_log2_max_object_idx_tracked_minus1));
    TRY(v.u(4, "pi_log2_max_patch_idx_updated_minus1", s.pi_log2_max_patch_idx_updated_minus1));
  }
  const unsigned object_bits = s.pi_log2_max_object_idx_tracked_minus1 + 1u;
  const unsigned patch_bits = s.pi_log2_max_patch_idx_updated_minus1 + 1u;
  TRY(v.resize(s.tiles, s.pi_num_tile_updates, 3, "pi_num_tile_updates"));
  for (uint32_t i = 0; i < s.pi_num_tile_updates; ++i) {
    auto& t = s.tiles[i];
    TRY(v.ue(Name("pi_tile_id", i), t.pi_tile_id));
    const uint32_t j = t.pi_tile_id;
    TRY(v.u(1, Name("pi_tile_cancel_flag", j), t.pi_tile_cancel_flag));
    TRY(v.ue(Name("pi_num_patch_updates", j), t.pi_num_patch_updates));
    TRY(v.resize(t.patches, t.pi_num_patch_updates, patch_bits + 1, "pi_num_patch_updates"));
    for (uint32_t k = 0; k < t.pi_num_patch_updates; ++k) {
      auto& p = t.patches[k];
      TRY(v.u(patch_bits, Name("pi_patch_idx", j, k), p.pi_patch_idx));
      const uint32_t q = p.pi_patch_idx;
      TRY(v.u(1, Name("pi_patch_cancel_flag", j, q), p.pi_patch_cancel_flag));
      if (p.pi_patch_cancel_flag) continue;
      TRY(v.ue(Name("pi_patch_number_of_objects_minus1", j, q),
               p.pi_patch_number_of_objects_minus1));
      TRY(v.resize(p.pi_patch_object_idx, uint64_t{p.pi_patch_number_of_objects_minus1} + 1,
                   object_bits, "pi_patch_number_of_objects_minus1"));
      for (uint32_t n = 0; n <= p.pi_patch_number_of_objects_minus1; ++n)
        TRY(v.u(object_bits, Name("pi_patch_object_idx", j, q, n), p.pi_patch_object_idx[n]));
    }
  }
  return {};
}

template <class V, class S>
Status volumetric_rectangle_information(V& v, S& s) {
  auto scope = v.scope("volumetric_rectangle_information", "ISO/IEC 23090-5 F.2.8.4");
  TRY(v.u(1, "vri_persistence_flag", s.vri_persistence_flag));
  TRY(v.u(1, "vri_reset_flag", s.vri_reset_flag));
  TRY(v.ue("vri_num_rectangles_updates", s.vri_num_rectangles_updates));
  if (s.vri_num_rectangles_updates > 0) {
    TRY(v.u(5, "vri_log2_max_object_idx_tracked_minus1", s.vri_log2_max_object_idx_tracked_minus1));
    TRY(v.u(4, "vri_log2_max_rectangle_idx_updated_minus1",
            s.vri_log2_max_rectangle_idx_updated_minus1));
  }
  const unsigned object_bits = s.vri_log2_max_object_idx_tracked_minus1 + 1u;
  const unsigned rect_bits = s.vri_log2_max_rectangle_idx_updated_minus1 + 1u;
  TRY(v.resize(s.updates, s.vri_num_rectangles_updates, rect_bits + 1,
               "vri_num_rectangles_updates"));
  for (uint32_t k = 0; k < s.vri_num_rectangles_updates; ++k) {
    auto& r = s.updates[k];
    TRY(v.u(rect_bits, Name("vri_rectangle_idx", k), r.vri_rectangle_idx));
    const uint32_t p = r.vri_rectangle_idx;
    TRY(v.u(1, Name("vri_rectangle_cancel_flag", p), r.vri_rectangle_cancel_flag));
    if (r.vri_rectangle_cancel_flag) continue;
    TRY(v.u(1, Name("vri_bounding_box_update_flag", p), r.vri_bounding_box_update_flag));
    if (r.vri_bounding_box_update_flag) {
      TRY(v.ue(Name("vri_bounding_box_top", p), r.vri_bounding_box_top));
      TRY(v.ue(Name("vri_bounding_box_left", p), r.vri_bounding_box_left));
      TRY(v.ue(Name("vri_bounding_box_width", p), r.vri_bounding_box_width));
      TRY(v.ue(Name("vri_bounding_box_height", p), r.vri_bounding_box_height));
    }
    TRY(v.ue(Name("vri_rectangle_number_of_objects_minus1", p),
             r.vri_rectangle_number_of_objects_minus1));
    TRY(v.resize(r.vri_rectangle_object_idx, uint64_t{r.vri_rectangle_number_of_objects_minus1} + 1,
                 object_bits, "vri_rectangle_number_of_objects_minus1"));
    for (uint32_t n = 0; n <= r.vri_rectangle_number_of_objects_minus1; ++n)
      TRY(v.u(object_bits, Name("vri_rectangle_object_idx", p, n), r.vri_rectangle_object_idx[n]));
  }
  return {};
}

template <class V, class S>
Status atlas_object_information(V& v, S& s) {
  auto scope = v.scope("atlas_object_information", "ISO/IEC 23090-5 F.2.8.5");
  TRY(v.u(1, "aoa_persistence_flag", s.aoa_persistence_flag));
  TRY(v.u(1, "aoa_reset_flag", s.aoa_reset_flag));
  TRY(v.u(6, "aoa_num_atlases_minus1", s.aoa_num_atlases_minus1));
  TRY(v.ue("aoa_num_updates", s.aoa_num_updates));
  if (s.aoa_num_updates == 0) return {};
  TRY(v.u(5, "aoa_log2_max_object_idx_tracked_minus1", s.aoa_log2_max_object_idx_tracked_minus1));
  const unsigned atlases = s.aoa_num_atlases_minus1 + 1u;
  TRY(v.resize(s.aoa_atlas_id, atlases, 6, "aoa_num_atlases_minus1"));
  for (unsigned j = 0; j < atlases; ++j) TRY(v.u(6, Name("aoa_atlas_id", j), s.aoa_atlas_id[j]));
  const unsigned object_bits = s.aoa_log2_max_object_idx_tracked_minus1 + 1u;
  TRY(v.resize(s.updates, s.aoa_num_updates, object_bits + atlases, "aoa_num_updates"));
  for (uint32_t i = 0; i < s.aoa_num_updates; ++i) {
    auto& u = s.updates[i];
    TRY(v.u(object_bits, Name("aoa_object_idx", i), u.aoa_object_idx));
    TRY(v.resize(u.aoa_object_in_atlas_present_flag, atlases, 0, "aoa_num_atlases_minus1"));
    for (unsigned j = 0; j < atlases; ++j)
      TRY(v.u(1, Name("aoa_object_in_atlas_present_flag", u.aoa_object_idx, s.aoa_atlas_id[j]),
              u.aoa_object_in_atlas_present_flag[j]));
  }
  return {};
}

template Status atlas_object_information(Measurer&, const AtlasObjectInformation&);
template Status atlas_object_information(Reader&, AtlasObjectInformation&);
template Status atlas_object_information(Writer&, const AtlasObjectInformation&);
template Status object_label_information(Measurer&, const ObjectLabelInformation&);
template Status object_label_information(Reader&, ObjectLabelInformation&);
template Status object_label_information(Writer&, const ObjectLabelInformation&);
template Status patch_information(Measurer&, const PatchInformation&);
template Status patch_information(Reader&, PatchInformation&);
template Status patch_information(Writer&, const PatchInformation&);
template Status scene_object_information(Measurer&, const SceneObjectInformation&);
template Status scene_object_information(Reader&, SceneObjectInformation&);
template Status scene_object_information(Writer&, const SceneObjectInformation&);
template Status volumetric_rectangle_information(Measurer&, const VolumetricRectangleInformation&);
template Status volumetric_rectangle_information(Reader&, VolumetricRectangleInformation&);
template Status volumetric_rectangle_information(Writer&, const VolumetricRectangleInformation&);

}  // namespace v3c
