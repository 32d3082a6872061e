// The descriptors of hevc_sps.hpp and their instantiations.
#include "v3c/syntax/video/hevc_sps.hpp"

namespace v3c {

template <class V, class E>
Status hevc_sps_range_extension(V& v, E& e) {
  auto scope = v.scope("sps_range_extension", "ITU-T H.265 7.3.2.2.2");
  TRY(v.u(1, "transform_skip_rotation_enabled_flag", e.transform_skip_rotation_enabled_flag));
  TRY(v.u(1, "transform_skip_context_enabled_flag", e.transform_skip_context_enabled_flag));
  TRY(v.u(1, "implicit_rdpcm_enabled_flag", e.implicit_rdpcm_enabled_flag));
  TRY(v.u(1, "explicit_rdpcm_enabled_flag", e.explicit_rdpcm_enabled_flag));
  TRY(v.u(1, "extended_precision_processing_flag", e.extended_precision_processing_flag));
  TRY(v.u(1, "intra_smoothing_disabled_flag", e.intra_smoothing_disabled_flag));
  TRY(v.u(1, "high_precision_offsets_enabled_flag", e.high_precision_offsets_enabled_flag));
  TRY(v.u(1, "persistent_rice_adaptation_enabled_flag", e.persistent_rice_adaptation_enabled_flag));
  TRY(v.u(1, "cabac_bypass_alignment_enabled_flag", e.cabac_bypass_alignment_enabled_flag));
  return {};
}

template <class V, class E>
Status hevc_sps_multilayer_extension(V& v, E& e) {
  auto scope = v.scope("sps_multilayer_extension", "ITU-T H.265 F.7.3.2.2.4");
  TRY(v.u(1, "inter_view_mv_vert_constraint_flag", e.inter_view_mv_vert_constraint_flag));
  return {};
}

template <class V, class E>
Status hevc_sps_3d_extension(V& v, E& e) {
  auto scope = v.scope("sps_3d_extension", "ITU-T H.265 I.7.3.2.2.5");
  for (unsigned d = 0; d <= 1; ++d) {
    TRY(v.u(1, Name("iv_di_mc_enabled_flag", d), e.iv_di_mc_enabled_flag[d]));
    TRY(v.u(1, Name("iv_mv_scal_enabled_flag", d), e.iv_mv_scal_enabled_flag[d]));
    if (d == 0) {
      TRY(v.ue(Name("log2_ivmc_sub_pb_size_minus3", d), e.log2_ivmc_sub_pb_size_minus3));
      TRY(v.u(1, Name("iv_res_pred_enabled_flag", d), e.iv_res_pred_enabled_flag));
      TRY(v.u(1, Name("depth_ref_enabled_flag", d), e.depth_ref_enabled_flag));
      TRY(v.u(1, Name("vsp_mc_enabled_flag", d), e.vsp_mc_enabled_flag));
      TRY(v.u(1, Name("dbbp_enabled_flag", d), e.dbbp_enabled_flag));
    } else {
      TRY(v.u(1, Name("tex_mc_enabled_flag", d), e.tex_mc_enabled_flag));
      TRY(v.ue(Name("log2_texmc_sub_pb_size_minus3", d), e.log2_texmc_sub_pb_size_minus3));
      TRY(v.u(1, Name("intra_contour_enabled_flag", d), e.intra_contour_enabled_flag));
      TRY(v.u(1, Name("intra_dc_only_wedge_enabled_flag", d), e.intra_dc_only_wedge_enabled_flag));
      TRY(v.u(1, Name("cqt_cu_part_pred_enabled_flag", d), e.cqt_cu_part_pred_enabled_flag));
      TRY(v.u(1, Name("inter_dc_only_enabled_flag", d), e.inter_dc_only_enabled_flag));
      TRY(v.u(1, Name("skip_intra_enabled_flag", d), e.skip_intra_enabled_flag));
    }
  }
  return {};
}

// `sps` gives chroma_format_idc and the bit depths of the predictor entries.
template <class V, class E, class S>
Status hevc_sps_scc_extension(V& v, E& e, const S& sps) {
  auto scope = v.scope("sps_scc_extension", "ITU-T H.265 7.3.2.2.3");
  TRY(v.u(1, "sps_curr_pic_ref_enabled_flag", e.sps_curr_pic_ref_enabled_flag));
  TRY(v.u(1, "palette_mode_enabled_flag", e.palette_mode_enabled_flag));
  if (e.palette_mode_enabled_flag) {
    TRY(v.ue("palette_max_size", e.palette_max_size));
    if (e.palette_max_size > 64) return v.fail("palette_max_size shall be in 0..64");
    TRY(v.ue("delta_palette_max_predictor_size", e.delta_palette_max_predictor_size));
    if (e.delta_palette_max_predictor_size > 128)
      return v.fail("delta_palette_max_predictor_size shall be in 0..128");
    TRY(v.u(1, "sps_palette_predictor_initializers_present_flag",
            e.sps_palette_predictor_initializers_present_flag));
    if (e.sps_palette_predictor_initializers_present_flag) {
      TRY(v.ue("sps_num_palette_predictor_initializers_minus1",
               e.sps_num_palette_predictor_initializers_minus1));
      // PaletteMaxPredictorSize = palette_max_size + delta_palette_max_predictor_size.
      if (e.sps_num_palette_predictor_initializers_minus1 >=
          e.palette_max_size + e.delta_palette_max_predictor_size)
        return v.fail(
            "sps_num_palette_predictor_initializers_minus1 shall be less than "
            "PaletteMaxPredictorSize");
      const unsigned num_comps = sps.chroma_format_idc == 0 ? 1 : 3;
      const uint64_t n = uint64_t{e.sps_num_palette_predictor_initializers_minus1} + 1;
      for (unsigned comp = 0; comp < num_comps; ++comp) {
        const unsigned bits = comp == 0 ? sps.bit_depth_luma() : sps.bit_depth_chroma();
        TRY(v.resize(e.sps_palette_predictor_initializer[comp], n, bits,
                     "sps_num_palette_predictor_initializers_minus1"));
        for (uint64_t i = 0; i < n; ++i)
          TRY(v.u(bits, Name("sps_palette_predictor_initializer", comp, i),
                  e.sps_palette_predictor_initializer[comp][i]));
      }
    }
  }
  TRY(v.u(2, "motion_vector_resolution_control_idc", e.motion_vector_resolution_control_idc));
  if (e.motion_vector_resolution_control_idc == 3)
    v.diagnose(Severity::error, "reserved-value",
               "motion_vector_resolution_control_idc 3 is reserved");
  TRY(v.u(1, "intra_boundary_filtering_disabled_flag", e.intra_boundary_filtering_disabled_flag));
  return {};
}

template <class V, class S>
Status hevc_seq_parameter_set_rbsp(V& v, S& s, unsigned nuh_layer_id) {
  auto scope = v.scope("seq_parameter_set_rbsp", "ITU-T H.265 7.3.2.2.1");
  TRY(v.u(4, "sps_video_parameter_set_id", s.sps_video_parameter_set_id));
  TRY(v.u(3, nuh_layer_id == 0 ? "sps_max_sub_layers_minus1" : "sps_ext_or_max_sub_layers_minus1",
          s.sps_max_sub_layers_minus1));
  const bool multi_layer = s.multi_layer_ext(nuh_layer_id);
  if (!multi_layer && s.sps_max_sub_layers_minus1 > 6)
    return v.fail("sps_max_sub_layers_minus1 shall be in 0..6");
  if (!multi_layer) {
    TRY(v.u(1, "sps_temporal_id_nesting_flag", s.sps_temporal_id_nesting_flag));
    TRY(hevc_profile_tier_level(v, s.profile_tier_level, true, s.sps_max_sub_layers_minus1));
  }
  TRY(v.ue("sps_seq_parameter_set_id", s.sps_seq_parameter_set_id));
  if (s.sps_seq_parameter_set_id > 15) return v.fail("sps_seq_parameter_set_id shall be in 0..15");
  if (multi_layer) {
    TRY(v.u(1, "update_rep_format_flag", s.update_rep_format_flag));
    if (s.update_rep_format_flag) TRY(v.u(8, "sps_rep_format_idx", s.sps_rep_format_idx));
  } else {
    TRY(v.ue("chroma_format_idc", s.chroma_format_idc));
    if (s.chroma_format_idc > 3) return v.fail("chroma_format_idc shall be in 0..3");
    if (s.chroma_format_idc == 3)
      TRY(v.u(1, "separate_colour_plane_flag", s.separate_colour_plane_flag));
    TRY(v.ue("pic_width_in_luma_samples", s.pic_width_in_luma_samples));
    TRY(v.ue("pic_height_in_luma_samples", s.pic_height_in_luma_samples));
    if (s.pic_width_in_luma_samples == 0 || s.pic_height_in_luma_samples == 0)
      v.diagnose(Severity::error, "picture-size-zero",
                 "pic_width_in_luma_samples and pic_height_in_luma_samples shall not be 0");
    TRY(v.u(1, "conformance_window_flag", s.conformance_window_flag));
    if (s.conformance_window_flag) {
      TRY(v.ue("conf_win_left_offset", s.conf_win_left_offset));
      TRY(v.ue("conf_win_right_offset", s.conf_win_right_offset));
      TRY(v.ue("conf_win_top_offset", s.conf_win_top_offset));
      TRY(v.ue("conf_win_bottom_offset", s.conf_win_bottom_offset));
    }
    TRY(v.ue("bit_depth_luma_minus8", s.bit_depth_luma_minus8));
    if (s.bit_depth_luma_minus8 > 8) return v.fail("bit_depth_luma_minus8 shall be in 0..8");
    TRY(v.ue("bit_depth_chroma_minus8", s.bit_depth_chroma_minus8));
    if (s.bit_depth_chroma_minus8 > 8) return v.fail("bit_depth_chroma_minus8 shall be in 0..8");
  }
  TRY(v.ue("log2_max_pic_order_cnt_lsb_minus4", s.log2_max_pic_order_cnt_lsb_minus4));
  if (s.log2_max_pic_order_cnt_lsb_minus4 > 12)
    return v.fail("log2_max_pic_order_cnt_lsb_minus4 shall be in 0..12");
  if (!multi_layer) {
    TRY(v.u(1, "sps_sub_layer_ordering_info_present_flag",
            s.sps_sub_layer_ordering_info_present_flag));
    const unsigned first =
        s.sps_sub_layer_ordering_info_present_flag ? 0 : s.sps_max_sub_layers_minus1;
    TRY(v.resize(s.sub_layer_ordering, s.sps_max_sub_layers_minus1 + 1u - first, 3,
                 "sps_max_sub_layers_minus1"));
    for (unsigned i = first; i <= s.sps_max_sub_layers_minus1; ++i) {
      auto& o = s.sub_layer_ordering[i - first];
      TRY(v.ue(Name("sps_max_dec_pic_buffering_minus1", i), o.sps_max_dec_pic_buffering_minus1));
      TRY(v.ue(Name("sps_max_num_reorder_pics", i), o.sps_max_num_reorder_pics));
      TRY(v.ue(Name("sps_max_latency_increase_plus1", i), o.sps_max_latency_increase_plus1));
    }
  }
  TRY(v.ue("log2_min_luma_coding_block_size_minus3", s.log2_min_luma_coding_block_size_minus3));
  TRY(v.ue("log2_diff_max_min_luma_coding_block_size", s.log2_diff_max_min_luma_coding_block_size));
  if (s.log2_min_luma_coding_block_size_minus3 + s.log2_diff_max_min_luma_coding_block_size > 3)
    return v.fail("CtbLog2SizeY shall be in 4..6");
  TRY(v.ue("log2_min_luma_transform_block_size_minus2",
           s.log2_min_luma_transform_block_size_minus2));
  TRY(v.ue("log2_diff_max_min_luma_transform_block_size",
           s.log2_diff_max_min_luma_transform_block_size));
  if (s.log2_min_luma_transform_block_size_minus2 + s.log2_diff_max_min_luma_transform_block_size >
      3)
    return v.fail("MaxTbLog2SizeY shall be at most 5");
  TRY(v.ue("max_transform_hierarchy_depth_inter", s.max_transform_hierarchy_depth_inter));
  TRY(v.ue("max_transform_hierarchy_depth_intra", s.max_transform_hierarchy_depth_intra));
  TRY(v.u(1, "scaling_list_enabled_flag", s.scaling_list_enabled_flag));
  if (s.scaling_list_enabled_flag) {
    if (multi_layer) {
      TRY(v.u(1, "sps_infer_scaling_list_flag", s.sps_infer_scaling_list_flag));
    } else {
      TRY(v.infer("sps_infer_scaling_list_flag", s.sps_infer_scaling_list_flag, 0));
    }
    if (s.sps_infer_scaling_list_flag) {
      TRY(v.u(6, "sps_scaling_list_ref_layer_id", s.sps_scaling_list_ref_layer_id));
    } else {
      TRY(v.u(1, "sps_scaling_list_data_present_flag", s.sps_scaling_list_data_present_flag));
      if (s.sps_scaling_list_data_present_flag) TRY(hevc_scaling_list_data(v, s.scaling_list_data));
    }
  }
  TRY(v.u(1, "amp_enabled_flag", s.amp_enabled_flag));
  TRY(v.u(1, "sample_adaptive_offset_enabled_flag", s.sample_adaptive_offset_enabled_flag));
  TRY(v.u(1, "pcm_enabled_flag", s.pcm_enabled_flag));
  if (s.pcm_enabled_flag) {
    TRY(v.u(4, "pcm_sample_bit_depth_luma_minus1", s.pcm_sample_bit_depth_luma_minus1));
    TRY(v.u(4, "pcm_sample_bit_depth_chroma_minus1", s.pcm_sample_bit_depth_chroma_minus1));
    TRY(v.ue("log2_min_pcm_luma_coding_block_size_minus3",
             s.log2_min_pcm_luma_coding_block_size_minus3));
    TRY(v.ue("log2_diff_max_min_pcm_luma_coding_block_size",
             s.log2_diff_max_min_pcm_luma_coding_block_size));
    TRY(v.u(1, "pcm_loop_filter_disabled_flag", s.pcm_loop_filter_disabled_flag));
  }
  TRY(v.ue("num_short_term_ref_pic_sets", s.num_short_term_ref_pic_sets));
  if (s.num_short_term_ref_pic_sets > 64)
    return v.fail("num_short_term_ref_pic_sets shall be in 0..64");
  TRY(v.resize(s.st_ref_pic_set, s.num_short_term_ref_pic_sets, 1, "num_short_term_ref_pic_sets"));
  std::vector<HevcRpsDeltas> deltas;
  for (unsigned i = 0; i < s.num_short_term_ref_pic_sets; ++i)
    TRY(hevc_st_ref_pic_set(v, s.st_ref_pic_set[i], i, s.num_short_term_ref_pic_sets, deltas));
  if constexpr (V::reading) s.rps_deltas = std::move(deltas);
  TRY(v.u(1, "long_term_ref_pics_present_flag", s.long_term_ref_pics_present_flag));
  if (s.long_term_ref_pics_present_flag) {
    TRY(v.ue("num_long_term_ref_pics_sps", s.num_long_term_ref_pics_sps));
    if (s.num_long_term_ref_pics_sps > 32)
      return v.fail("num_long_term_ref_pics_sps shall be in 0..32");
    const unsigned lsb_bits = s.log2_max_pic_order_cnt_lsb_minus4 + 4;
    TRY(v.resize(s.lt_ref_pic_poc_lsb_sps, s.num_long_term_ref_pics_sps, lsb_bits + 1,
                 "num_long_term_ref_pics_sps"));
    TRY(v.resize(s.used_by_curr_pic_lt_sps_flag, s.num_long_term_ref_pics_sps, 0,
                 "num_long_term_ref_pics_sps"));
    for (unsigned i = 0; i < s.num_long_term_ref_pics_sps; ++i) {
      TRY(v.u(lsb_bits, Name("lt_ref_pic_poc_lsb_sps", i), s.lt_ref_pic_poc_lsb_sps[i]));
      TRY(v.u(1, Name("used_by_curr_pic_lt_sps_flag", i), s.used_by_curr_pic_lt_sps_flag[i]));
    }
  }
  TRY(v.u(1, "sps_temporal_mvp_enabled_flag", s.sps_temporal_mvp_enabled_flag));
  TRY(v.u(1, "strong_intra_smoothing_enabled_flag", s.strong_intra_smoothing_enabled_flag));
  TRY(v.u(1, "vui_parameters_present_flag", s.vui_parameters_present_flag));
  // With MultiLayerExtSpsFlag the sub-layer count is the VPS's, which is not parsed here:
  // 7 tells the VUI it is unknown.
  if (s.vui_parameters_present_flag)
    TRY(hevc_vui_parameters(v, s.vui, multi_layer ? 7u : s.sps_max_sub_layers_minus1));
  TRY(v.u(1, "sps_extension_present_flag", s.sps_extension_present_flag));
  if (s.sps_extension_present_flag) {
    TRY(v.u(1, "sps_range_extension_flag", s.sps_range_extension_flag));
    TRY(v.u(1, "sps_multilayer_extension_flag", s.sps_multilayer_extension_flag));
    TRY(v.u(1, "sps_3d_extension_flag", s.sps_3d_extension_flag));
    TRY(v.u(1, "sps_scc_extension_flag", s.sps_scc_extension_flag));
    TRY(v.u(4, "sps_extension_4bits", s.sps_extension_4bits));
  }
  if (s.sps_range_extension_flag) TRY(hevc_sps_range_extension(v, s.range));
  if (s.sps_multilayer_extension_flag) TRY(hevc_sps_multilayer_extension(v, s.multilayer));
  if (s.sps_3d_extension_flag) TRY(hevc_sps_3d_extension(v, s.ext_3d));
  if (s.sps_scc_extension_flag) {
    if (multi_layer)
      return v.fail(
          "sps_scc_extension of an SPS whose chroma format and bit depths are in the VPS is not "
          "supported");
    TRY(hevc_sps_scc_extension(v, s.scc, s));
  }
  if (s.sps_extension_4bits)
    TRY(extension_data_flags(v, "sps_extension_data_flag", s.sps_extension_data_flag));
  return v.rbsp_trailing_bits();
}

template Status hevc_seq_parameter_set_rbsp(Measurer&, HevcSps&, unsigned int);
template Status hevc_seq_parameter_set_rbsp(Reader&, HevcSps&, unsigned int);
template Status hevc_seq_parameter_set_rbsp(Writer&, HevcSps&, unsigned int);
template Status hevc_seq_parameter_set_rbsp(Writer&, const HevcSps&, unsigned int);

}  // namespace v3c
