// The descriptors of hevc_pps.hpp and their instantiations.
#include "v3c/syntax/video/hevc_pps.hpp"

namespace v3c {

template <class V, class E, class P>
Status hevc_pps_range_extension(V& v, E& e, const P& pps) {
  auto scope = v.scope("pps_range_extension", "ITU-T H.265 7.3.2.3.2");
  if (pps.transform_skip_enabled_flag) {
    TRY(v.ue("log2_max_transform_skip_block_size_minus2",
             e.log2_max_transform_skip_block_size_minus2));
    if (e.log2_max_transform_skip_block_size_minus2 > 3)
      return v.fail("log2_max_transform_skip_block_size_minus2 shall be in 0..3");
  }
  TRY(v.u(1, "cross_component_prediction_enabled_flag", e.cross_component_prediction_enabled_flag));
  TRY(v.u(1, "chroma_qp_offset_list_enabled_flag", e.chroma_qp_offset_list_enabled_flag));
  if (e.chroma_qp_offset_list_enabled_flag) {
    TRY(v.ue("diff_cu_chroma_qp_offset_depth", e.diff_cu_chroma_qp_offset_depth));
    TRY(v.ue("chroma_qp_offset_list_len_minus1", e.chroma_qp_offset_list_len_minus1));
    if (e.chroma_qp_offset_list_len_minus1 > 5)
      return v.fail("chroma_qp_offset_list_len_minus1 shall be in 0..5");
    const uint64_t n = uint64_t{e.chroma_qp_offset_list_len_minus1} + 1;
    TRY(v.resize(e.cb_qp_offset_list, n, 2, "chroma_qp_offset_list_len_minus1"));
    TRY(v.resize(e.cr_qp_offset_list, n, 0, "chroma_qp_offset_list_len_minus1"));
    for (uint64_t i = 0; i < n; ++i) {
      TRY(v.se(Name("cb_qp_offset_list", i), e.cb_qp_offset_list[i]));
      TRY(v.se(Name("cr_qp_offset_list", i), e.cr_qp_offset_list[i]));
      if (e.cb_qp_offset_list[i] < -12 || e.cb_qp_offset_list[i] > 12 ||
          e.cr_qp_offset_list[i] < -12 || e.cr_qp_offset_list[i] > 12)
        return v.fail("cb_qp_offset_list and cr_qp_offset_list shall be in -12..12");
    }
  }
  TRY(v.ue("log2_sao_offset_scale_luma", e.log2_sao_offset_scale_luma));
  TRY(v.ue("log2_sao_offset_scale_chroma", e.log2_sao_offset_scale_chroma));
  if (e.log2_sao_offset_scale_luma > 6 || e.log2_sao_offset_scale_chroma > 6)
    return v.fail("log2_sao_offset_scale_luma and _chroma shall be at most 6");
  return {};
}

template <class V, class E>
Status hevc_pps_scc_extension(V& v, E& e) {
  auto scope = v.scope("pps_scc_extension", "ITU-T H.265 7.3.2.3.3");
  TRY(v.u(1, "pps_curr_pic_ref_enabled_flag", e.pps_curr_pic_ref_enabled_flag));
  TRY(v.u(1, "residual_adaptive_colour_transform_enabled_flag",
          e.residual_adaptive_colour_transform_enabled_flag));
  if (e.residual_adaptive_colour_transform_enabled_flag) {
    TRY(v.u(1, "pps_slice_act_qp_offsets_present_flag", e.pps_slice_act_qp_offsets_present_flag));
    TRY(v.se("pps_act_y_qp_offset_plus5", e.pps_act_y_qp_offset_plus5));
    TRY(v.se("pps_act_cb_qp_offset_plus5", e.pps_act_cb_qp_offset_plus5));
    TRY(v.se("pps_act_cr_qp_offset_plus3", e.pps_act_cr_qp_offset_plus3));
    if (e.pps_act_y_qp_offset_plus5 < -7 || e.pps_act_y_qp_offset_plus5 > 17 ||
        e.pps_act_cb_qp_offset_plus5 < -7 || e.pps_act_cb_qp_offset_plus5 > 17 ||
        e.pps_act_cr_qp_offset_plus3 < -9 || e.pps_act_cr_qp_offset_plus3 > 15)
      return v.fail("the ACT QP offsets shall be in -12..12");
  }
  TRY(v.u(1, "pps_palette_predictor_initializers_present_flag",
          e.pps_palette_predictor_initializers_present_flag));
  if (e.pps_palette_predictor_initializers_present_flag) {
    TRY(v.ue("pps_num_palette_predictor_initializers", e.pps_num_palette_predictor_initializers));
    // At most PaletteMaxPredictorSize, itself at most 64 + 128.
    if (e.pps_num_palette_predictor_initializers > 192)
      return v.fail("pps_num_palette_predictor_initializers exceeds PaletteMaxPredictorSize");
    if (e.pps_num_palette_predictor_initializers > 0) {
      TRY(v.u(1, "monochrome_palette_flag", e.monochrome_palette_flag));
      TRY(v.ue("luma_bit_depth_entry_minus8", e.luma_bit_depth_entry_minus8));
      if (e.luma_bit_depth_entry_minus8 > 8)
        return v.fail("luma_bit_depth_entry_minus8 shall be in 0..8");
      if (!e.monochrome_palette_flag) {
        TRY(v.ue("chroma_bit_depth_entry_minus8", e.chroma_bit_depth_entry_minus8));
        if (e.chroma_bit_depth_entry_minus8 > 8)
          return v.fail("chroma_bit_depth_entry_minus8 shall be in 0..8");
      }
      const unsigned num_comps = e.monochrome_palette_flag ? 1 : 3;
      const uint64_t n = e.pps_num_palette_predictor_initializers;
      for (unsigned comp = 0; comp < num_comps; ++comp) {
        const unsigned bits =
            8 + (comp == 0 ? e.luma_bit_depth_entry_minus8 : e.chroma_bit_depth_entry_minus8);
        TRY(v.resize(e.pps_palette_predictor_initializer[comp], n, bits,
                     "pps_num_palette_predictor_initializers"));
        for (uint64_t i = 0; i < n; ++i)
          TRY(v.u(bits, Name("pps_palette_predictor_initializer", comp, i),
                  e.pps_palette_predictor_initializer[comp][i]));
      }
    }
  }
  return {};
}

template <class V, class P>
Status hevc_pic_parameter_set_rbsp(V& v, P& p, ParameterSetLookup<HevcSps> find_sps) {
  auto scope = v.scope("pic_parameter_set_rbsp", "ITU-T H.265 7.3.2.3.1");
  TRY(v.ue("pps_pic_parameter_set_id", p.pps_pic_parameter_set_id));
  if (p.pps_pic_parameter_set_id > 63) return v.fail("pps_pic_parameter_set_id shall be in 0..63");
  TRY(v.ue("pps_seq_parameter_set_id", p.pps_seq_parameter_set_id));
  if (p.pps_seq_parameter_set_id > 15) return v.fail("pps_seq_parameter_set_id shall be in 0..15");
  const HevcSps* sps = find_sps(p.pps_seq_parameter_set_id);
  if (!sps)
    v.diagnose(Severity::warning, "sps-missing",
               "no SPS with id " + std::to_string(p.pps_seq_parameter_set_id) +
                   " precedes the PPS; its constraints are not checked");
  TRY(v.u(1, "dependent_slice_segments_enabled_flag", p.dependent_slice_segments_enabled_flag));
  TRY(v.u(1, "output_flag_present_flag", p.output_flag_present_flag));
  TRY(v.u(3, "num_extra_slice_header_bits", p.num_extra_slice_header_bits));
  TRY(v.u(1, "sign_data_hiding_enabled_flag", p.sign_data_hiding_enabled_flag));
  TRY(v.u(1, "cabac_init_present_flag", p.cabac_init_present_flag));
  TRY(v.ue("num_ref_idx_l0_default_active_minus1", p.num_ref_idx_l0_default_active_minus1));
  TRY(v.ue("num_ref_idx_l1_default_active_minus1", p.num_ref_idx_l1_default_active_minus1));
  if (p.num_ref_idx_l0_default_active_minus1 > 14 || p.num_ref_idx_l1_default_active_minus1 > 14)
    return v.fail("num_ref_idx_l0/l1_default_active_minus1 shall be in 0..14");
  TRY(v.se("init_qp_minus26", p.init_qp_minus26));
  TRY(v.u(1, "constrained_intra_pred_flag", p.constrained_intra_pred_flag));
  TRY(v.u(1, "transform_skip_enabled_flag", p.transform_skip_enabled_flag));
  TRY(v.u(1, "cu_qp_delta_enabled_flag", p.cu_qp_delta_enabled_flag));
  if (p.cu_qp_delta_enabled_flag) {
    TRY(v.ue("diff_cu_qp_delta_depth", p.diff_cu_qp_delta_depth));
    if (sps && p.diff_cu_qp_delta_depth > sps->log2_diff_max_min_luma_coding_block_size)
      v.diagnose(Severity::error, "value-range",
                 "diff_cu_qp_delta_depth exceeds log2_diff_max_min_luma_coding_block_size");
  }
  TRY(v.se("pps_cb_qp_offset", p.pps_cb_qp_offset));
  TRY(v.se("pps_cr_qp_offset", p.pps_cr_qp_offset));
  if (p.pps_cb_qp_offset < -12 || p.pps_cb_qp_offset > 12 || p.pps_cr_qp_offset < -12 ||
      p.pps_cr_qp_offset > 12)
    return v.fail("pps_cb_qp_offset and pps_cr_qp_offset shall be in -12..12");
  TRY(v.u(1, "pps_slice_chroma_qp_offsets_present_flag",
          p.pps_slice_chroma_qp_offsets_present_flag));
  TRY(v.u(1, "weighted_pred_flag", p.weighted_pred_flag));
  TRY(v.u(1, "weighted_bipred_flag", p.weighted_bipred_flag));
  TRY(v.u(1, "transquant_bypass_enabled_flag", p.transquant_bypass_enabled_flag));
  TRY(v.u(1, "tiles_enabled_flag", p.tiles_enabled_flag));
  TRY(v.u(1, "entropy_coding_sync_enabled_flag", p.entropy_coding_sync_enabled_flag));
  if (p.tiles_enabled_flag) {
    TRY(v.ue("num_tile_columns_minus1", p.num_tile_columns_minus1));
    TRY(v.ue("num_tile_rows_minus1", p.num_tile_rows_minus1));
    // 20 tile columns and 22 tile rows are the most any level allows (Table A.8).
    if (p.num_tile_columns_minus1 > 19 || p.num_tile_rows_minus1 > 21)
      return v.fail("num_tile_columns_minus1 or num_tile_rows_minus1 exceeds every level limit");
    TRY(v.u(1, "uniform_spacing_flag", p.uniform_spacing_flag));
    const uint64_t columns = p.uniform_spacing_flag ? 0 : p.num_tile_columns_minus1;
    const uint64_t rows = p.uniform_spacing_flag ? 0 : p.num_tile_rows_minus1;
    TRY(v.resize(p.column_width_minus1, columns, 1, "num_tile_columns_minus1"));
    TRY(v.resize(p.row_height_minus1, rows, 1, "num_tile_rows_minus1"));
    for (uint64_t i = 0; i < columns; ++i)
      TRY(v.ue(Name("column_width_minus1", i), p.column_width_minus1[i]));
    for (uint64_t i = 0; i < rows; ++i)
      TRY(v.ue(Name("row_height_minus1", i), p.row_height_minus1[i]));
    TRY(v.u(1, "loop_filter_across_tiles_enabled_flag", p.loop_filter_across_tiles_enabled_flag));
  }
  TRY(v.u(1, "pps_loop_filter_across_slices_enabled_flag",
          p.pps_loop_filter_across_slices_enabled_flag));
  TRY(v.u(1, "deblocking_filter_control_present_flag", p.deblocking_filter_control_present_flag));
  if (p.deblocking_filter_control_present_flag) {
    TRY(v.u(1, "deblocking_filter_override_enabled_flag",
            p.deblocking_filter_override_enabled_flag));
    TRY(v.u(1, "pps_deblocking_filter_disabled_flag", p.pps_deblocking_filter_disabled_flag));
    if (!p.pps_deblocking_filter_disabled_flag) {
      TRY(v.se("pps_beta_offset_div2", p.pps_beta_offset_div2));
      TRY(v.se("pps_tc_offset_div2", p.pps_tc_offset_div2));
      if (p.pps_beta_offset_div2 < -6 || p.pps_beta_offset_div2 > 6 || p.pps_tc_offset_div2 < -6 ||
          p.pps_tc_offset_div2 > 6)
        return v.fail("pps_beta_offset_div2 and pps_tc_offset_div2 shall be in -6..6");
    }
  }
  TRY(v.u(1, "pps_scaling_list_data_present_flag", p.pps_scaling_list_data_present_flag));
  if (p.pps_scaling_list_data_present_flag) TRY(hevc_scaling_list_data(v, p.scaling_list_data));
  TRY(v.u(1, "lists_modification_present_flag", p.lists_modification_present_flag));
  TRY(v.ue("log2_parallel_merge_level_minus2", p.log2_parallel_merge_level_minus2));
  if (p.log2_parallel_merge_level_minus2 > 4)
    return v.fail("log2_parallel_merge_level_minus2 shall be at most CtbLog2SizeY - 2");
  TRY(v.u(1, "slice_segment_header_extension_present_flag",
          p.slice_segment_header_extension_present_flag));
  TRY(v.u(1, "pps_extension_present_flag", p.pps_extension_present_flag));
  if (p.pps_extension_present_flag) {
    TRY(v.u(1, "pps_range_extension_flag", p.pps_range_extension_flag));
    TRY(v.u(1, "pps_multilayer_extension_flag", p.pps_multilayer_extension_flag));
    TRY(v.u(1, "pps_3d_extension_flag", p.pps_3d_extension_flag));
    TRY(v.u(1, "pps_scc_extension_flag", p.pps_scc_extension_flag));
    TRY(v.u(4, "pps_extension_4bits", p.pps_extension_4bits));
  }
  if (p.pps_range_extension_flag) {
    TRY(hevc_pps_range_extension(v, p.range, p));
    if (sps && sps->chroma_array_type() != 3 && p.range.cross_component_prediction_enabled_flag)
      v.diagnose(Severity::error, "value-range",
                 "cross_component_prediction_enabled_flag shall be 0 unless ChromaArrayType is 3");
  }
  if (p.pps_multilayer_extension_flag || p.pps_3d_extension_flag) {
    v.diagnose(Severity::info, "extension-not-parsed",
               "pps_multilayer_extension and pps_3d_extension are kept as bits, not parsed; so "
               "is what follows them");
    TRY(extension_data_flags(v, "pps_multilayer_3d_extension_bit",
                             p.pps_multilayer_3d_extension_bits));
    return v.rbsp_trailing_bits();
  }
  if (p.pps_scc_extension_flag) {
    TRY(hevc_pps_scc_extension(v, p.scc));
    if (sps && sps->chroma_array_type() != 3 &&
        p.scc.residual_adaptive_colour_transform_enabled_flag)
      v.diagnose(Severity::error, "value-range",
                 "residual_adaptive_colour_transform_enabled_flag shall be 0 unless "
                 "ChromaArrayType is 3");
  }
  if (p.pps_extension_4bits)
    TRY(extension_data_flags(v, "pps_extension_data_flag", p.pps_extension_data_flag));
  return v.rbsp_trailing_bits();
}

template Status hevc_pic_parameter_set_rbsp(Measurer&, HevcPps&, ParameterSetLookup<HevcSps>);
template Status hevc_pic_parameter_set_rbsp(Reader&, HevcPps&, ParameterSetLookup<HevcSps>);
template Status hevc_pic_parameter_set_rbsp(Writer&, HevcPps&, ParameterSetLookup<HevcSps>);
template Status hevc_pic_parameter_set_rbsp(Writer&, const HevcPps&, ParameterSetLookup<HevcSps>);

}  // namespace v3c
