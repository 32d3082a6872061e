// The descriptors of afps.hpp and their instantiations.
#include "v3c/syntax/atlas/afps.hpp"

namespace v3c {

namespace {

// NumPartitionColumns or NumPartitionRows of a uniform spacing, in units of 64 samples.
uint32_t uniform_partitions_minus1(uint32_t frame_size, uint32_t size_minus1) {
  if (frame_size == 0) return 0;
  const uint64_t unit = (uint64_t{size_minus1} + 1) * 64;
  return static_cast<uint32_t>((frame_size + unit - 1) / unit - 1);
}

// The element names of tile_layout under the prefix of each structure.
struct TileNames {
  const char* single_tile_in_atlas_frame_flag;
  const char* uniform_partition_spacing_flag;
  const char* partition_cols_width_minus1;
  const char* partition_rows_height_minus1;
  const char* num_partition_columns_minus1;
  const char* num_partition_rows_minus1;
  const char* partition_column_width_minus1;
  const char* partition_row_height_minus1;
  const char* single_partition_per_tile_flag;
  const char* num_tiles_in_atlas_frame_minus1;
  const char* top_left_partition_idx;
  const char* bottom_right_partition_column_offset;
  const char* bottom_right_partition_row_offset;
  const char* nal_tile_present_flag;
  const char* auxiliary_video_tile_row_width_minus1;
  const char* auxiliary_video_tile_row_height;
  const char* signalled_tile_id_flag;
  const char* signalled_tile_id_length_minus1;
  const char* tile_id;
};
#define V3C_TILE_NAMES(prefix)                                                               \
  TileNames {                                                                                \
    prefix "_single_tile_in_atlas_frame_flag", prefix "_uniform_partition_spacing_flag",     \
        prefix "_partition_cols_width_minus1", prefix "_partition_rows_height_minus1",       \
        prefix "_num_partition_columns_minus1", prefix "_num_partition_rows_minus1",         \
        prefix "_partition_column_width_minus1", prefix "_partition_row_height_minus1",      \
        prefix "_single_partition_per_tile_flag", prefix "_num_tiles_in_atlas_frame_minus1", \
        prefix "_top_left_partition_idx", prefix "_bottom_right_partition_column_offset",    \
        prefix "_bottom_right_partition_row_offset", prefix "_nal_tile_present_flag",        \
        prefix "_auxiliary_video_tile_row_width_minus1",                                     \
        prefix "_auxiliary_video_tile_row_height", prefix "_signalled_tile_id_flag",         \
        prefix "_signalled_tile_id_length_minus1", prefix "_tile_id"                         \
  }
constexpr TileNames kAftiNames = V3C_TILE_NAMES("afti");
constexpr TileNames kAftaiNames = V3C_TILE_NAMES("aftai");
#undef V3C_TILE_NAMES

}  // namespace

// The partition and tile syntax of atlas_frame_tile_information and of
// atlas_frame_tile_attribute_information. `attribute` selects the attribute-tile differences:
// nal_tile_present_flag, no auxiliary video rows, tile ids counted from start_id.
template <class V, class T>
Status tile_layout(V& v, T& t, const TileNames& nm, uint32_t frame_width, uint32_t frame_height,
                   bool auxiliary_video, bool attribute, uint32_t start_id) {
  TRY(v.u(1, nm.single_tile_in_atlas_frame_flag, t.single_tile_in_atlas_frame_flag));
  if (!t.single_tile_in_atlas_frame_flag) {
    TRY(v.u(1, nm.uniform_partition_spacing_flag, t.uniform_partition_spacing_flag));
    if (t.uniform_partition_spacing_flag) {
      TRY(v.ue(nm.partition_cols_width_minus1, t.partition_cols_width_minus1));
      TRY(v.ue(nm.partition_rows_height_minus1, t.partition_rows_height_minus1));
      TRY(v.infer(nm.num_partition_columns_minus1, t.num_partition_columns_minus1,
                  uniform_partitions_minus1(frame_width, t.partition_cols_width_minus1)));
      TRY(v.infer(nm.num_partition_rows_minus1, t.num_partition_rows_minus1,
                  uniform_partitions_minus1(frame_height, t.partition_rows_height_minus1)));
    } else {
      TRY(v.ue(nm.num_partition_columns_minus1, t.num_partition_columns_minus1));
      TRY(v.ue(nm.num_partition_rows_minus1, t.num_partition_rows_minus1));
      TRY(v.resize(t.partition_column_width_minus1, t.num_partition_columns_minus1, 1,
                   "num_partition_columns_minus1"));
      TRY(v.resize(t.partition_row_height_minus1, t.num_partition_rows_minus1, 1,
                   "num_partition_rows_minus1"));
      for (uint32_t i = 0; i < t.num_partition_columns_minus1; ++i)
        TRY(v.ue(Name(nm.partition_column_width_minus1, i), t.partition_column_width_minus1[i]));
      for (uint32_t i = 0; i < t.num_partition_rows_minus1; ++i)
        TRY(v.ue(Name(nm.partition_row_height_minus1, i), t.partition_row_height_minus1[i]));
    }
    const uint64_t partitions = (uint64_t{t.num_partition_columns_minus1} + 1) *
                                (uint64_t{t.num_partition_rows_minus1} + 1);
    if (partitions > (uint64_t{1} << 20)) return v.fail("more atlas partitions than supported");
    TRY(v.u(1, nm.single_partition_per_tile_flag, t.single_partition_per_tile_flag));
    if (!t.single_partition_per_tile_flag) {
      TRY(v.ue(nm.num_tiles_in_atlas_frame_minus1, t.num_tiles_in_atlas_frame_minus1));
      const uint64_t tiles = uint64_t{t.num_tiles_in_atlas_frame_minus1} + 1;
      TRY(v.resize(t.top_left_partition_idx, tiles, 2, "num_tiles_in_atlas_frame_minus1"));
      TRY(v.resize(t.bottom_right_partition_column_offset, tiles, 0,
                   "num_tiles_in_atlas_frame_minus1"));
      TRY(v.resize(t.bottom_right_partition_row_offset, tiles, 0,
                   "num_tiles_in_atlas_frame_minus1"));
      const unsigned bits = ceil_log2(partitions);
      for (uint64_t i = 0; i < tiles; ++i) {
        TRY(v.u(bits, Name(nm.top_left_partition_idx, i), t.top_left_partition_idx[i]));
        TRY(v.ue(Name(nm.bottom_right_partition_column_offset, i),
                 t.bottom_right_partition_column_offset[i]));
        TRY(v.ue(Name(nm.bottom_right_partition_row_offset, i),
                 t.bottom_right_partition_row_offset[i]));
      }
    } else {
      TRY(v.infer(nm.num_tiles_in_atlas_frame_minus1, t.num_tiles_in_atlas_frame_minus1,
                  partitions - 1));
    }
  } else {
    TRY(v.infer(nm.num_tiles_in_atlas_frame_minus1, t.num_tiles_in_atlas_frame_minus1, 0));
    if (attribute) TRY(v.u(1, nm.nal_tile_present_flag, t.nal_tile_present_flag));
  }
  const uint64_t tiles = t.tile_count();
  if (!attribute && auxiliary_video) {
    TRY(v.ue(nm.auxiliary_video_tile_row_width_minus1, t.auxiliary_video_tile_row_width_minus1));
    TRY(v.resize(t.auxiliary_video_tile_row_height, tiles, 1, "num_tiles_in_atlas_frame_minus1"));
    for (uint64_t i = 0; i < tiles; ++i)
      TRY(v.ue(Name(nm.auxiliary_video_tile_row_height, i), t.auxiliary_video_tile_row_height[i]));
  }
  TRY(v.u(1, nm.signalled_tile_id_flag, t.signalled_tile_id_flag));
  if (t.signalled_tile_id_flag) {
    TRY(v.ue(nm.signalled_tile_id_length_minus1, t.signalled_tile_id_length_minus1));
    if (t.signalled_tile_id_length_minus1 > 31) return v.fail("tile id length beyond 32 bits");
  }
  TRY(v.resize(t.tile_id, tiles, t.signalled_tile_id_flag ? 1 : 0,
               "num_tiles_in_atlas_frame_minus1"));
  for (uint64_t i = 0; i < tiles; ++i) {
    if (t.signalled_tile_id_flag) {
      TRY(v.u(t.signalled_tile_id_length_minus1 + 1, Name(nm.tile_id, i), t.tile_id[i]));
    } else {
      TRY(v.infer(Name(nm.tile_id, i), t.tile_id[i], start_id + i));
    }
  }
  return {};
}

template <class V, class T>
Status atlas_frame_tile_information(V& v, T& t, const AtlasSequenceParameterSet& asps) {
  auto scope = v.scope("atlas_frame_tile_information", "ISO/IEC 23090-5 8.3.6.2.2");
  return tile_layout(v, t, kAftiNames, asps.asps_frame_width, asps.asps_frame_height,
                     asps.asps_auxiliary_video_enabled_flag, false, 0);
}

template <class V, class E>
Status afps_vdmc_extension(V& v, E& e, const AtlasSequenceParameterSet& asps,
                           const TileLayout& afti) {
  auto scope = v.scope("afps_vdmc_extension", "ISO/IEC 23090-29 8.3.6.2.3");
  const AspsVdmcExtension& asve = asps.vdmc;
  TRY(v.u(1, "afve_overriden_flag", e.afve_overriden_flag));
  if (e.afve_overriden_flag) {
    TRY(v.u(1, "afve_subdivision_iteration_count_present_flag",
            e.afve_subdivision_iteration_count_present_flag));
  } else {
    TRY(v.infer("afve_subdivision_iteration_count_present_flag",
                e.afve_subdivision_iteration_count_present_flag, 0));
  }
  if (e.afve_subdivision_iteration_count_present_flag) {
    TRY(v.u(3, "afve_subdivision_iteration_count", e.afve_subdivision_iteration_count));
  } else {
    TRY(v.infer("afve_subdivision_iteration_count", e.afve_subdivision_iteration_count,
                asve.asve_subdivision_iteration_count));
  }
  const unsigned count = e.afve_subdivision_iteration_count;
  const bool count_present = e.afve_subdivision_iteration_count_present_flag;
  if (e.afve_overriden_flag && count > 0) {
    TRY(v.u(1, "afve_transform_method_present_flag", e.afve_transform_method_present_flag));
  } else {
    TRY(v.infer("afve_transform_method_present_flag", e.afve_transform_method_present_flag, 0));
  }
  if (e.afve_overriden_flag && !count_present && count > 0) {
    TRY(v.u(1, "afve_subdivision_method_present_flag", e.afve_subdivision_method_present_flag));
  } else {
    TRY(v.infer("afve_subdivision_method_present_flag", e.afve_subdivision_method_present_flag,
                e.afve_overriden_flag && count > 0));
  }
  if (e.afve_overriden_flag && asve.asve_quantization_parameters_present_flag && !count_present) {
    TRY(v.u(1, "afve_quantization_parameters_present_flag",
            e.afve_quantization_parameters_present_flag));
  } else {
    TRY(v.infer("afve_quantization_parameters_present_flag",
                e.afve_quantization_parameters_present_flag,
                e.afve_overriden_flag && asve.asve_quantization_parameters_present_flag));
  }
  if (e.afve_overriden_flag && !e.afve_transform_method_present_flag && !count_present &&
      count > 0) {
    TRY(v.u(1, "afve_transform_parameters_present_flag", e.afve_transform_parameters_present_flag));
  } else {
    TRY(v.infer("afve_transform_parameters_present_flag", e.afve_transform_parameters_present_flag,
                e.afve_overriden_flag && count > 0));
  }
  if (e.afve_subdivision_method_present_flag) {
    if (count > 1)
      TRY(v.u(1, "afve_lod_adaptive_subdivision_flag", e.afve_lod_adaptive_subdivision_flag));
    TRY(v.resize(e.afve_subdivision_method, count, 0, "afve_subdivision_iteration_count"));
    for (unsigned it = 0; it < count; ++it) {
      if (e.afve_lod_adaptive_subdivision_flag || it == 0) {
        TRY(v.u(3, Name("afve_subdivision_method", it), e.afve_subdivision_method[it]));
      } else {
        TRY(v.infer(Name("afve_subdivision_method", it), e.afve_subdivision_method[it],
                    e.afve_subdivision_method[0]));
      }
    }
  }
  if (asve.asve_edge_based_subdivision_flag && count != 0) {
    TRY(v.u(1, "afve_edge_based_subdivision_flag", e.afve_edge_based_subdivision_flag));
    if (e.afve_edge_based_subdivision_flag)
      TRY(v.u(16, "afve_subdivision_min_edge_length", e.afve_subdivision_min_edge_length));
  }
  if (e.afve_quantization_parameters_present_flag)
    TRY(vdmc_quantization_parameters(v, e.quantization, 1, count, asve.displacement_components()));
  if (e.afve_transform_method_present_flag) {
    TRY(v.u(3, "afve_transform_method", e.afve_transform_method));
  } else {
    TRY(v.infer("afve_transform_method", e.afve_transform_method, asve.asve_transform_method));
  }
  if (e.afve_transform_method == VDMC_TRANSFORM_LINEAR_LIFTING &&
      e.afve_transform_parameters_present_flag)
    TRY(vdmc_lifting_transform_parameters(v, e.lifting, 1, count,
                                          asve.asve_directional_lifting_present_flag));
  if (asve.asve_attribute_information_present_flag) {
    const unsigned attributes = asve.attribute_nominal_frame_size_count();
    if (attributes > 1) {
      TRY(v.u(1, "afve_consistent_tiling_across_attributes_flag",
              e.afve_consistent_tiling_across_attributes_flag));
    } else {
      TRY(v.infer("afve_consistent_tiling_across_attributes_flag",
                  e.afve_consistent_tiling_across_attributes_flag, 1));
    }
    TRY(v.resize(e.attribute_tiles, attributes, 0, "asve_attribute_frame_size_count"));
    uint32_t start_id = afti.max_tile_id() + 1;
    auto attribute_tiles = [&](unsigned i) -> Status {
      auto s =
          v.scope(Name("atlas_frame_tile_attribute_information", i), "ISO/IEC 23090-29 8.3.6.2.4");
      TRY(tile_layout(v, e.attribute_tiles[i], kAftaiNames, asve.asve_attribute_frame_width.at(i),
                      asve.asve_attribute_frame_height.at(i), false, true, start_id));
      start_id = e.attribute_tiles[i].max_tile_id() + 1;
      return {};
    };
    if (e.afve_consistent_tiling_across_attributes_flag) {
      if (attributes > 1) {
        TRY(v.ue("afve_reference_attribute_idx", e.afve_reference_attribute_idx));
      } else {
        TRY(v.infer("afve_reference_attribute_idx", e.afve_reference_attribute_idx, 0));
      }
      if (e.afve_reference_attribute_idx >= attributes)
        return v.fail("afve_reference_attribute_idx names no attribute");
      if (attributes > 0) TRY(attribute_tiles(e.afve_reference_attribute_idx));
    } else {
      for (unsigned i = 0; i < attributes; ++i) TRY(attribute_tiles(i));
    }
  }
  {
    auto s = v.scope("atlas_frame_mesh_information", "ISO/IEC 23090-29 8.3.6.2.5");
    TRY(v.u(6, "afmi_num_submeshes_in_atlas_frame_minus1",
            e.afmi_num_submeshes_in_atlas_frame_minus1));
    const unsigned submeshes = e.afmi_num_submeshes_in_atlas_frame_minus1 + 1u;
    TRY(v.u(1, "afmi_signalled_submesh_id_flag", e.afmi_signalled_submesh_id_flag));
    TRY(v.resize(e.afmi_submesh_id, submeshes, 0, "afmi_num_submeshes_in_atlas_frame_minus1"));
    if (e.afmi_signalled_submesh_id_flag) {
      TRY(v.ue("afmi_signalled_submesh_id_delta_length", e.afmi_signalled_submesh_id_delta_length));
      const uint64_t bits =
          uint64_t{e.afmi_signalled_submesh_id_delta_length} + ceil_log2(submeshes);
      if (bits > 32) return v.fail("afmi_submesh_id longer than 32 bits");
      for (unsigned i = 0; i < submeshes; ++i)
        TRY(v.u(static_cast<unsigned>(bits), Name("afmi_submesh_id", i), e.afmi_submesh_id[i]));
    } else {
      for (unsigned i = 0; i < submeshes; ++i)
        TRY(v.infer(Name("afmi_submesh_id", i), e.afmi_submesh_id[i], i));
    }
  }
  const unsigned submeshes = e.afmi_num_submeshes_in_atlas_frame_minus1 + 1u;
  const unsigned coded = asve.asve_projection_texcoord_enable_flag ? submeshes : 0;
  TRY(v.resize(e.afve_projection_texcoord_present_flag, coded, 1, "submeshes"));
  TRY(v.resize(e.afve_projection_texcoord_width, coded, 0, "submeshes"));
  TRY(v.resize(e.afve_projection_texcoord_height, coded, 0, "submeshes"));
  TRY(v.resize(e.afve_projection_texcoord_gutter, coded, 0, "submeshes"));
  for (unsigned i = 0; i < coded; ++i) {
    TRY(v.u(1, Name("afve_projection_texcoord_present_flag", i),
            e.afve_projection_texcoord_present_flag[i]));
    if (e.afve_projection_texcoord_present_flag[i]) {
      TRY(v.ue(Name("afve_projection_texcoord_width", i), e.afve_projection_texcoord_width[i]));
      TRY(v.ue(Name("afve_projection_texcoord_height", i), e.afve_projection_texcoord_height[i]));
      TRY(v.ue(Name("afve_projection_texcoord_gutter", i), e.afve_projection_texcoord_gutter[i]));
    }
  }
  return {};
}

template <class V, class F>
Status atlas_frame_parameter_set_rbsp(V& v, F& f,
                                      ParameterSetLookup<AtlasSequenceParameterSet> asps_by_id) {
  auto scope = v.scope("atlas_frame_parameter_set_rbsp", "ISO/IEC 23090-5 8.3.6.2.1");
  TRY(v.ue("afps_atlas_frame_parameter_set_id", f.afps_atlas_frame_parameter_set_id));
  if (f.afps_atlas_frame_parameter_set_id > 63)
    v.diagnose(Severity::error, "parameter-set-id-range",
               "afps_atlas_frame_parameter_set_id shall be in 0..63");
  TRY(v.ue("afps_atlas_sequence_parameter_set_id", f.afps_atlas_sequence_parameter_set_id));
  const AtlasSequenceParameterSet* asps = asps_by_id(f.afps_atlas_sequence_parameter_set_id);
  if (!asps)
    return v.fail("missing-parameter-set",
                  "afps_atlas_sequence_parameter_set_id " +
                      std::to_string(f.afps_atlas_sequence_parameter_set_id) +
                      " names no atlas sequence parameter set received before");
  TRY(atlas_frame_tile_information(v, f.tiles, *asps));
  TRY(v.u(1, "afps_output_flag_present_flag", f.afps_output_flag_present_flag));
  TRY(v.ue("afps_num_ref_idx_default_active_minus1", f.afps_num_ref_idx_default_active_minus1));
  TRY(v.ue("afps_additional_lt_afoc_lsb_len", f.afps_additional_lt_afoc_lsb_len));
  if (f.afps_additional_lt_afoc_lsb_len > 32)
    return v.fail("afps_additional_lt_afoc_lsb_len beyond 32");
  TRY(v.u(1, "afps_lod_mode_enabled_flag", f.afps_lod_mode_enabled_flag));
  TRY(v.u(1, "afps_raw_3d_offset_bit_count_explicit_mode_flag",
          f.afps_raw_3d_offset_bit_count_explicit_mode_flag));
  TRY(v.u(1, "afps_extension_present_flag", f.afps_extension_present_flag));
  if (f.afps_extension_present_flag) {
    TRY(v.u(1, "afps_miv_extension_present_flag", f.afps_miv_extension_present_flag));
    TRY(v.u(1, "afps_vdmc_extension_present_flag", f.afps_vdmc_extension_present_flag));
    TRY(v.u(6, "afps_extension_6bits", f.afps_extension_6bits));
  }
  if (f.afps_miv_extension_present_flag) {
    v.diagnose(Severity::info, "miv-extension-not-parsed",
               "afps_miv_extension is kept as bits, not parsed; so is what follows it");
    TRY(extension_data_flags(v, "afps_miv_extension_bit", f.afps_miv_extension_bits));
  } else {
    if (f.afps_vdmc_extension_present_flag) TRY(afps_vdmc_extension(v, f.vdmc, *asps, f.tiles));
    if (f.afps_extension_6bits)
      TRY(extension_data_flags(v, "afps_extension_data_flag", f.afps_extension_data_flag));
  }
  return v.rbsp_trailing_bits();
}

template Status afps_vdmc_extension(Reader&, AfpsVdmcExtension&, const AtlasSequenceParameterSet&,
                                    const TileLayout&);
template Status afps_vdmc_extension(Writer&, AfpsVdmcExtension&, const AtlasSequenceParameterSet&,
                                    const TileLayout&);
template Status afps_vdmc_extension(Writer&, const AfpsVdmcExtension&,
                                    const AtlasSequenceParameterSet&, const TileLayout&);
template Status atlas_frame_parameter_set_rbsp(Reader&, AtlasFrameParameterSet&,
                                               ParameterSetLookup<AtlasSequenceParameterSet>);
template Status atlas_frame_parameter_set_rbsp(Writer&, AtlasFrameParameterSet&,
                                               ParameterSetLookup<AtlasSequenceParameterSet>);
template Status atlas_frame_parameter_set_rbsp(Writer&, const AtlasFrameParameterSet&,
                                               ParameterSetLookup<AtlasSequenceParameterSet>);
template Status atlas_frame_tile_information(Reader&, TileLayout&,
                                             const AtlasSequenceParameterSet&);
template Status atlas_frame_tile_information(Writer&, TileLayout&,
                                             const AtlasSequenceParameterSet&);
template Status atlas_frame_tile_information(Writer&, const TileLayout&,
                                             const AtlasSequenceParameterSet&);

}  // namespace v3c
