// HEVC parameter sets built by hand (ITU-T H.265 7.3.2.2, 7.3.2.3 with the range, SCC,
// multilayer and 3-D extensions): Writer, Reader and Writer again give the same bits; the tools
// and the profile they enable; bad and truncated input fails where it should.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "v3c/syntax/bit_writer.hpp"
#include "v3c/syntax/video/hevc_parameter_sets.hpp"
#include "v3c/syntax/video/hevc_tools.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {
namespace {

const auto kSps = [](auto& v, auto& s) { return hevc_seq_parameter_set_rbsp(v, s, 0); };

template <class T, class Visit>
std::vector<uint8_t> write_rbsp(const T& s, Visit visit) {
  BitWriter out;
  Writer w(&out);
  const Status st = visit(w, s);
  EXPECT_TRUE(st.ok()) << st.describe();
  return out.take();
}

template <class T, class Visit>
Status read_rbsp(const std::vector<uint8_t>& bytes, T& s, Visit visit) {
  BitReader bits(bytes);
  PositionMap map;
  Reader r(bits, map);
  const Status st = visit(r, s);
  if (st.ok()) {
    EXPECT_EQ(bits.bits_left(), 0u) << "bits after rbsp_trailing_bits";
  }
  return st;
}

// Writer, Reader, Writer: the same bits twice; returns what the Reader made.
template <class T, class Visit>
T round_trip(const T& in, Visit visit) {
  const auto first = write_rbsp(in, visit);
  T out;
  const Status st = read_rbsp(first, out, visit);
  EXPECT_TRUE(st.ok()) << st.describe();
  EXPECT_EQ(write_rbsp(out, visit), first);
  return out;
}

HevcProfileInfo scc_profile() {
  HevcProfileInfo p;
  p.profile_idc = 9;
  p.profile_compatibility_flag[9] = true;
  p.progressive_source_flag = true;
  p.frame_only_constraint_flag = true;
  p.max_12bit_constraint_flag = true;
  p.max_10bit_constraint_flag = true;
  p.max_14bit_constraint_flag = true;  // coded for profile 9 only
  return p;
}

// Everything the SPS syntax has before its extensions, with edge values.
HevcSps full_sps() {
  HevcSps s;
  s.sps_video_parameter_set_id = 15;
  s.sps_max_sub_layers_minus1 = 2;
  s.sps_temporal_id_nesting_flag = true;
  auto& ptl = s.profile_tier_level;
  ptl.general = scc_profile();
  ptl.general.tier_flag = true;
  ptl.general_level_idc = 186;
  ptl.sub_layers.resize(2);
  ptl.sub_layers[0].sub_layer_profile_present_flag = true;
  ptl.sub_layers[0].profile.profile_idc = 2;  // Main 10: the reserved_zero_7bits branch
  ptl.sub_layers[0].profile.one_picture_only_constraint_flag = true;
  ptl.sub_layers[1].sub_layer_level_present_flag = true;
  ptl.sub_layers[1].sub_layer_level_idc = 255;
  s.sps_seq_parameter_set_id = 15;
  s.chroma_format_idc = 3;
  s.separate_colour_plane_flag = false;
  s.pic_width_in_luma_samples = 8192;
  s.pic_height_in_luma_samples = 4320;
  s.conformance_window_flag = true;
  s.conf_win_right_offset = 7;
  s.conf_win_bottom_offset = 4;
  s.bit_depth_luma_minus8 = 2;
  s.bit_depth_chroma_minus8 = 8;
  s.log2_max_pic_order_cnt_lsb_minus4 = 12;
  s.sps_sub_layer_ordering_info_present_flag = true;
  s.sub_layer_ordering = {{0, 0, 0}, {3, 2, 1}, {15, 15, 0xFFFFFFFE}};
  s.log2_min_luma_coding_block_size_minus3 = 0;
  s.log2_diff_max_min_luma_coding_block_size = 3;
  s.log2_min_luma_transform_block_size_minus2 = 0;
  s.log2_diff_max_min_luma_transform_block_size = 3;
  s.max_transform_hierarchy_depth_inter = 4;
  s.max_transform_hierarchy_depth_intra = 1;
  s.scaling_list_enabled_flag = true;
  s.sps_scaling_list_data_present_flag = true;
  for (unsigned size_id = 0; size_id < 4; ++size_id) {
    for (unsigned m = 0; m < 6; m += size_id == 3 ? 3 : 1) {
      auto& l = s.scaling_list_data.lists[size_id][m];
      l.scaling_list_pred_mode_flag = (size_id + m) % 2 == 0;
      if (!l.scaling_list_pred_mode_flag) {
        l.scaling_list_pred_matrix_id_delta = size_id == 3 ? m / 3 : m;  // the largest allowed
        continue;
      }
      l.scaling_list_dc_coef_minus8 = m == 0 ? -7 : 247;
      l.scaling_list_delta_coef.assign(size_id == 0 ? 16 : 64, 0);
      l.scaling_list_delta_coef.front() = -128;
      l.scaling_list_delta_coef.back() = 127;
    }
  }
  for (unsigned size_id = 0; size_id < 2; ++size_id)
    for (auto& l : s.scaling_list_data.lists[size_id]) l.scaling_list_dc_coef_minus8 = 8;
  s.amp_enabled_flag = true;
  s.sample_adaptive_offset_enabled_flag = true;
  s.pcm_enabled_flag = true;
  s.pcm_sample_bit_depth_luma_minus1 = 15;
  s.pcm_sample_bit_depth_chroma_minus1 = 7;
  s.log2_min_pcm_luma_coding_block_size_minus3 = 2;
  s.log2_diff_max_min_pcm_luma_coding_block_size = 0;
  s.pcm_loop_filter_disabled_flag = true;
  // Set 0 explicit (-1, -3 | +2), set 1 predicted from it with deltaRps = -1 (-1-1, -3-1 | 2-1,
  // and the reference picture itself at -1): NumDeltaPocs 4, so set 2, predicted from set 1,
  // codes 5 flags.
  s.num_short_term_ref_pic_sets = 3;
  s.st_ref_pic_set.resize(3);
  auto& r0 = s.st_ref_pic_set[0];
  r0.num_negative_pics = 2;
  r0.num_positive_pics = 1;
  r0.delta_poc_s0_minus1 = {0, 1};
  r0.used_by_curr_pic_s0_flag = {1, 0};
  r0.delta_poc_s1_minus1 = {1};
  r0.used_by_curr_pic_s1_flag = {1};
  auto& r1 = s.st_ref_pic_set[1];
  r1.inter_ref_pic_set_prediction_flag = true;
  r1.delta_rps_sign = true;
  r1.abs_delta_rps_minus1 = 0;
  r1.used_by_curr_pic_flag = {1, 0, 1, 1};
  r1.use_delta_flag = {1, 1, 1, 1};
  auto& r2 = s.st_ref_pic_set[2];
  r2.inter_ref_pic_set_prediction_flag = true;
  r2.abs_delta_rps_minus1 = 32767;
  r2.used_by_curr_pic_flag = {0, 0, 1, 0, 1};
  r2.use_delta_flag = {0, 1, 1, 1, 1};
  s.long_term_ref_pics_present_flag = true;
  s.num_long_term_ref_pics_sps = 2;
  s.lt_ref_pic_poc_lsb_sps = {0, 0xFFFF};  // 16 bits: log2_max_pic_order_cnt_lsb_minus4 + 4
  s.used_by_curr_pic_lt_sps_flag = {1, 0};
  s.sps_temporal_mvp_enabled_flag = true;
  s.strong_intra_smoothing_enabled_flag = true;
  s.vui_parameters_present_flag = true;
  auto& u = s.vui;
  u.aspect_ratio_info_present_flag = true;
  u.aspect_ratio_idc = kHevcExtendedSar;
  u.sar_width = 0xFFFF;
  u.sar_height = 1;
  u.video_signal_type_present_flag = true;
  u.colour_description_present_flag = true;
  u.matrix_coeffs = 0;  // GBR
  u.default_display_window_flag = true;
  u.def_disp_win_left_offset = 3;
  u.vui_timing_info_present_flag = true;
  u.vui_num_units_in_tick = 1001;
  u.vui_time_scale = 0xFFFFFFFF;
  u.vui_poc_proportional_to_timing_flag = true;
  u.vui_hrd_parameters_present_flag = true;
  auto& h = u.hrd;
  h.nal_hrd_parameters_present_flag = true;
  h.vcl_hrd_parameters_present_flag = true;
  h.sub_pic_hrd_params_present_flag = true;
  h.tick_divisor_minus2 = 255;
  h.sub_layers.resize(3);  // sps_max_sub_layers_minus1 + 1
  h.sub_layers[0].fixed_pic_rate_general_flag = true;
  h.sub_layers[0].fixed_pic_rate_within_cvs_flag = true;  // inferred
  h.sub_layers[0].elemental_duration_in_tc_minus1 = 2047;
  h.sub_layers[1].low_delay_hrd_flag = true;  // no cpb_cnt_minus1: one CPB
  h.sub_layers[2].cpb_cnt_minus1 = 1;
  for (auto& sl : h.sub_layers) {
    const size_t n = sl.cpb_cnt_minus1 + 1u;
    for (auto* p : {&sl.nal, &sl.vcl}) {
      p->bit_rate_value_minus1.assign(n, 0xFFFFFFFE);
      p->cpb_size_value_minus1.assign(n, 5);
      p->cpb_size_du_value_minus1.assign(n, 6);
      p->bit_rate_du_value_minus1.assign(n, 7);
      p->cbr_flag.assign(n, 1);
    }
  }
  u.bitstream_restriction_flag = true;
  u.min_spatial_segmentation_idc = 4095;
  return s;
}

HevcSps with_extensions(HevcSps s) {
  s.sps_extension_present_flag = true;
  s.sps_range_extension_flag = true;
  s.range.implicit_rdpcm_enabled_flag = true;
  s.range.cabac_bypass_alignment_enabled_flag = true;
  s.sps_scc_extension_flag = true;
  s.scc.sps_curr_pic_ref_enabled_flag = true;
  s.scc.palette_mode_enabled_flag = true;
  s.scc.palette_max_size = 64;
  s.scc.delta_palette_max_predictor_size = 128;
  s.scc.sps_palette_predictor_initializers_present_flag = true;
  s.scc.sps_num_palette_predictor_initializers_minus1 = 1;
  s.scc.sps_palette_predictor_initializer[0] = {0, 1023};   // 10-bit luma
  s.scc.sps_palette_predictor_initializer[1] = {65535, 1};  // 16-bit chroma
  s.scc.sps_palette_predictor_initializer[2] = {32768, 0};
  s.scc.motion_vector_resolution_control_idc = 2;
  s.scc.intra_boundary_filtering_disabled_flag = true;
  return s;
}

TEST(HevcSps, FullSpsWithRangeAndSccExtensionsRoundTrips) {
  const HevcSps in = with_extensions(full_sps());
  const HevcSps out = round_trip(in, kSps);
  EXPECT_EQ(out.profile_tier_level.general.profile_idc, 9);
  EXPECT_TRUE(out.profile_tier_level.general.max_14bit_constraint_flag);
  EXPECT_EQ(out.profile_tier_level.sub_layers[0].profile.profile_idc, 2);
  EXPECT_TRUE(out.profile_tier_level.sub_layers[0].profile.one_picture_only_constraint_flag);
  EXPECT_EQ(out.profile_tier_level.sub_layers[1].sub_layer_level_idc, 255);
  EXPECT_EQ(out.sub_layer_ordering[2].sps_max_latency_increase_plus1, 0xFFFFFFFEu);
  EXPECT_EQ(out.scaling_list_data.lists[2][0].scaling_list_dc_coef_minus8, -7);
  EXPECT_EQ(out.scaling_list_data.lists[2][5].scaling_list_pred_matrix_id_delta, 5u);
  EXPECT_EQ(out.scaling_list_data.lists[3][3].scaling_list_delta_coef.back(), 127);
  ASSERT_EQ(out.st_ref_pic_set[2].used_by_curr_pic_flag.size(), 5u);
  EXPECT_FALSE(out.st_ref_pic_set[2].use_delta_flag[0]);
  EXPECT_TRUE(out.st_ref_pic_set[1].use_delta_flag[0]);  // inferred where used_by_curr_pic_flag
  EXPECT_EQ(out.lt_ref_pic_poc_lsb_sps[1], 0xFFFFu);
  EXPECT_EQ(out.vui.hrd.sub_layers[2].vcl.bit_rate_du_value_minus1[1], 7u);
  EXPECT_EQ(out.vui.vui_time_scale, 0xFFFFFFFFu);
  EXPECT_EQ(out.scc.sps_palette_predictor_initializer[1][0], 65535);
  EXPECT_EQ(out.scc.motion_vector_resolution_control_idc, 2);
  EXPECT_TRUE(out.range.cabac_bypass_alignment_enabled_flag);
}

TEST(HevcSps, SmallestSpsAndOtherBranchesRoundTrip) {
  HevcSps s;  // Main, one sub-layer, 4:2:0, nothing optional
  s.profile_tier_level.general.profile_idc = 1;
  s.profile_tier_level.general.profile_compatibility_flag[1] = true;
  s.profile_tier_level.general.inbld_or_reserved_flag = true;  // general_inbld_flag
  s.sub_layer_ordering.resize(1);
  s.log2_diff_max_min_luma_coding_block_size = 1;
  const HevcSps out = round_trip(s, kSps);
  EXPECT_TRUE(out.profile_tier_level.sub_layers.empty());
  EXPECT_TRUE(out.profile_tier_level.general.inbld_or_reserved_flag);

  // 4:0:0 with the 3-D extension and extension data of a later edition.
  s.chroma_format_idc = 0;
  s.sps_extension_present_flag = true;
  s.sps_3d_extension_flag = true;
  s.ext_3d.iv_di_mc_enabled_flag = {true, false};
  s.ext_3d.iv_mv_scal_enabled_flag = {false, true};
  s.ext_3d.log2_ivmc_sub_pb_size_minus3 = 3;
  s.ext_3d.dbbp_enabled_flag = true;
  s.ext_3d.log2_texmc_sub_pb_size_minus3 = 2;
  s.ext_3d.skip_intra_enabled_flag = true;
  s.sps_extension_4bits = 0xF;
  s.sps_extension_data_flag = {1, 0, 0, 1, 1};
  const HevcSps ext = round_trip(s, kSps);
  EXPECT_EQ(ext.sps_extension_data_flag, s.sps_extension_data_flag);
  EXPECT_EQ(ext.ext_3d.log2_texmc_sub_pb_size_minus3, 2u);
  EXPECT_TRUE(ext.ext_3d.skip_intra_enabled_flag);
}

TEST(HevcSps, MultilayerSpsOfALayerAboveTheBase) {
  // nuh_layer_id 1 with sps_ext_or_max_sub_layers_minus1 7: MultiLayerExtSpsFlag; no
  // profile_tier_level, no representation format, no sub-layer ordering.
  HevcSps s;
  s.sps_max_sub_layers_minus1 = 7;
  s.sps_seq_parameter_set_id = 3;
  s.update_rep_format_flag = true;
  s.sps_rep_format_idx = 255;
  s.scaling_list_enabled_flag = true;
  s.sps_infer_scaling_list_flag = true;
  s.sps_scaling_list_ref_layer_id = 63;
  s.sps_extension_present_flag = true;
  s.sps_multilayer_extension_flag = true;
  s.multilayer.inter_view_mv_vert_constraint_flag = true;
  const auto layer1 = [](auto& v, auto& x) { return hevc_seq_parameter_set_rbsp(v, x, 1); };
  const HevcSps out = round_trip(s, layer1);
  EXPECT_EQ(out.sps_rep_format_idx, 255);
  EXPECT_EQ(out.sps_scaling_list_ref_layer_id, 63);

  // Its chroma format and bit depths are in the VPS: an SCC extension cannot be read.
  s.sps_scc_extension_flag = true;
  BitWriter bits;
  Writer w(&bits);
  EXPECT_FALSE(hevc_seq_parameter_set_rbsp(w, s, 1).ok());
}

HevcPps full_pps() {
  HevcPps p;
  p.pps_pic_parameter_set_id = 63;
  p.pps_seq_parameter_set_id = 15;
  p.num_extra_slice_header_bits = 7;
  p.num_ref_idx_l0_default_active_minus1 = 14;
  p.init_qp_minus26 = -74;  // -(26 + QpBdOffsetY) for 16-bit luma
  p.transform_skip_enabled_flag = true;
  p.cu_qp_delta_enabled_flag = true;
  p.diff_cu_qp_delta_depth = 3;
  p.pps_cb_qp_offset = -12;
  p.pps_cr_qp_offset = 12;
  p.transquant_bypass_enabled_flag = true;
  p.tiles_enabled_flag = true;
  p.num_tile_columns_minus1 = 19;
  p.num_tile_rows_minus1 = 2;
  p.uniform_spacing_flag = false;
  p.column_width_minus1.assign(19, 0);
  p.row_height_minus1 = {4, 5};
  p.loop_filter_across_tiles_enabled_flag = false;
  p.deblocking_filter_control_present_flag = true;
  p.pps_beta_offset_div2 = -6;
  p.pps_tc_offset_div2 = 6;
  p.pps_scaling_list_data_present_flag = true;
  for (unsigned size_id = 0; size_id < 4; ++size_id)
    for (unsigned m = 0; m < 6; m += size_id == 3 ? 3 : 1)
      p.scaling_list_data.lists[size_id][m].scaling_list_pred_matrix_id_delta = 0;
  p.log2_parallel_merge_level_minus2 = 4;
  p.pps_extension_present_flag = true;
  p.pps_range_extension_flag = true;
  p.range.log2_max_transform_skip_block_size_minus2 = 3;
  p.range.cross_component_prediction_enabled_flag = true;
  p.range.chroma_qp_offset_list_enabled_flag = true;
  p.range.chroma_qp_offset_list_len_minus1 = 5;
  p.range.cb_qp_offset_list = {-12, 12, 0, 1, -1, 2};
  p.range.cr_qp_offset_list = {12, -12, 0, -1, 1, -2};
  p.range.log2_sao_offset_scale_chroma = 6;
  p.pps_scc_extension_flag = true;
  p.scc.pps_curr_pic_ref_enabled_flag = true;
  p.scc.residual_adaptive_colour_transform_enabled_flag = true;
  p.scc.pps_slice_act_qp_offsets_present_flag = true;
  p.scc.pps_act_y_qp_offset_plus5 = -7;
  p.scc.pps_act_cb_qp_offset_plus5 = 17;
  p.scc.pps_act_cr_qp_offset_plus3 = -9;
  p.scc.pps_palette_predictor_initializers_present_flag = true;
  p.scc.pps_num_palette_predictor_initializers = 2;
  p.scc.luma_bit_depth_entry_minus8 = 8;
  p.scc.chroma_bit_depth_entry_minus8 = 0;
  p.scc.pps_palette_predictor_initializer[0] = {65535, 0};
  p.scc.pps_palette_predictor_initializer[1] = {255, 1};
  p.scc.pps_palette_predictor_initializer[2] = {0, 128};
  return p;
}

TEST(HevcPps, FullPpsWithRangeAndSccExtensionsRoundTrips) {
  const HevcSps sps = with_extensions(full_sps());
  const auto visit = [&sps](auto& v, auto& p) {
    return hevc_pic_parameter_set_rbsp(
        v, p, [&sps](uint32_t id) { return id == sps.sps_seq_parameter_set_id ? &sps : nullptr; });
  };
  const HevcPps out = round_trip(full_pps(), visit);
  EXPECT_EQ(out.init_qp_minus26, -74);
  EXPECT_EQ(out.column_width_minus1.size(), 19u);
  EXPECT_EQ(out.range.cr_qp_offset_list[1], -12);
  EXPECT_EQ(out.scc.pps_act_cr_qp_offset_plus3, -9);
  EXPECT_EQ(out.scc.pps_palette_predictor_initializer[0][0], 65535);

  // Monochrome palette entries, and the multilayer extension kept as bits.
  HevcPps p = full_pps();
  p.scc.monochrome_palette_flag = true;
  p.scc.chroma_bit_depth_entry_minus8 = 0;
  p.scc.pps_palette_predictor_initializer[1].clear();
  p.scc.pps_palette_predictor_initializer[2].clear();
  EXPECT_TRUE(round_trip(p, visit).scc.pps_palette_predictor_initializer[1].empty());
  p.pps_multilayer_extension_flag = true;
  p.pps_multilayer_3d_extension_bits = {0, 1, 1, 0, 1};
  EXPECT_EQ(round_trip(p, visit).pps_multilayer_3d_extension_bits,
            p.pps_multilayer_3d_extension_bits);
}

TEST(HevcPps, OutOfRangeValuesFail) {
  const auto no_sps = [](auto& v, auto& p) {
    return hevc_pic_parameter_set_rbsp(v, p, [](uint32_t) { return nullptr; });
  };
  for (int k = 0; k < 4; ++k) {
    HevcPps p = full_pps();
    if (k == 0) p.pps_pic_parameter_set_id = 64;
    if (k == 1) p.range.chroma_qp_offset_list_len_minus1 = 6;
    if (k == 2) p.scc.pps_act_y_qp_offset_plus5 = 18;
    if (k == 3) p.pps_beta_offset_div2 = 7;
    BitWriter bits;
    Writer w(&bits);
    EXPECT_FALSE(no_sps(w, p).ok()) << k;
  }
}

VideoNalUnitHeader header(uint8_t type) {
  VideoNalUnitHeader h;
  h.nal_unit_type = type;
  return h;
}

TEST(HevcTools, NamesTheToolsOfHandBuiltParameterSets) {
  const HevcSps sps = with_extensions(full_sps());
  std::vector<uint8_t> sps_nal, pps_nal;
  ASSERT_TRUE(write_hevc_sps_nal_unit(header(HEVC_NAL_SPS), sps, sps_nal).ok());
  ASSERT_TRUE(write_hevc_pps_nal_unit(header(HEVC_NAL_PPS), full_pps(), &sps, pps_nal).ok());
  const std::vector<uint8_t> aud = {0x46, 0x01, 0x50};  // access unit delimiter: not read
  const std::vector<std::span<const uint8_t>> nals = {aud, sps_nal, pps_nal};
  Status st;
  const auto tools = hevc_tools_enabled(nals, st);
  ASSERT_TRUE(st.ok()) << st.describe();
  // In the documented order; sps: implicit_rdpcm, cabac_bypass_alignment, curr_pic_ref,
  // palette, mvrc 2, intra boundary filter disabled; pps: transform skip up to 32x32,
  // cross-component prediction, chroma QP offset lists, SAO offset scale, ACT.
  const std::vector<std::string> want = {"range_extension",
                                         "implicit_rdpcm",
                                         "cabac_bypass_alignment",
                                         "large_transform_skip",
                                         "cross_component_prediction",
                                         "chroma_qp_offset_list",
                                         "sao_offset_scaling",
                                         "scc_extension",
                                         "intra_block_copy",
                                         "palette_mode",
                                         "adaptive_colour_transform",
                                         "motion_vector_resolution_control",
                                         "intra_boundary_filtering_disabled"};
  EXPECT_EQ(tools, want);
  const HevcProfile p = hevc_profile(nals, st);
  ASSERT_TRUE(st.ok());
  EXPECT_TRUE(p.found);
  EXPECT_EQ(p.general_profile_idc, 9);
  EXPECT_STREQ(p.profile_name, "Screen Content Coding Extensions");
  EXPECT_EQ(p.general_level_idc, 186);
  EXPECT_EQ(p.chroma_format_idc, 3u);
  EXPECT_EQ(p.bit_depth_luma, 10u);
  EXPECT_EQ(p.bit_depth_chroma, 16u);

  // A version-1 SPS alone enables nothing.
  HevcSps v1 = full_sps();
  v1.profile_tier_level.general = {};
  v1.profile_tier_level.general.profile_idc = 2;
  std::vector<uint8_t> v1_nal;
  ASSERT_TRUE(write_hevc_sps_nal_unit(header(HEVC_NAL_SPS), v1, v1_nal).ok());
  const std::vector<std::span<const uint8_t>> only = {v1_nal};
  EXPECT_TRUE(hevc_tools_enabled(only, st).empty());
  EXPECT_TRUE(st.ok());
  EXPECT_STREQ(hevc_profile(only, st).profile_name, "Main 10");
}

TEST(HevcNalUnit, EmulationPreventionIsRemovedAndPutBack) {
  const HevcSps sps = with_extensions(full_sps());
  std::vector<uint8_t> nal;
  ASSERT_TRUE(write_hevc_sps_nal_unit(header(HEVC_NAL_SPS), sps, nal).ok());
  size_t epb = 0;
  for (size_t i = 2; i < nal.size(); ++i)
    if (nal[i] == 3 && nal[i - 1] == 0 && nal[i - 2] == 0) ++epb;
  EXPECT_GT(epb, 0u) << "the reserved zero bits of profile_tier_level need some";
  HevcParameterSets sets;
  HevcNalUnitInfo info;
  const Status st = read_hevc_nal_unit(nal, 0, sets, info);
  ASSERT_TRUE(st.ok()) << st.describe();
  ASSERT_NE(info.sps, nullptr);
  EXPECT_EQ(sets.find_sps(15), info.sps);
  std::vector<uint8_t> again;
  ASSERT_TRUE(write_hevc_sps_nal_unit(info.header, *info.sps, again).ok());
  EXPECT_EQ(again, nal);
}

TEST(HevcNalUnit, TruncatedSpsFailsWhereTheDataEnds) {
  const HevcSps sps = with_extensions(full_sps());
  std::vector<uint8_t> nal;
  ASSERT_TRUE(write_hevc_sps_nal_unit(header(HEVC_NAL_SPS), sps, nal).ok());
  const uint64_t offset = 1000;  // file byte of the NAL unit header
  {
    // The header and sps_video_parameter_set_id .. sps_temporal_id_nesting_flag (one byte):
    // profile_tier_level begins at bit 24 of the NAL unit.
    const std::vector<uint8_t> cut(nal.begin(), nal.begin() + 3);
    HevcParameterSets sets;
    HevcNalUnitInfo info;
    const Status st = read_hevc_nal_unit(cut, offset, sets, info);
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.error().bit, 8 * offset + 24);
    EXPECT_NE(st.error().message.find("general_profile_space"), std::string::npos)
        << st.error().message;
    EXPECT_NE(st.error().path.find("profile_tier_level"), std::string::npos) << st.error().path;
  }
  {
    HevcParameterSets sets;
    HevcNalUnitInfo info;
    const std::vector<uint8_t> header_only(nal.begin(), nal.begin() + 2);
    const Status st = read_hevc_nal_unit(header_only, offset, sets, info);
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.error().bit, 8 * offset + 16);
    EXPECT_NE(st.error().message.find("sps_video_parameter_set_id"), std::string::npos);
  }
  // Every shorter NAL unit fails inside the data it has, or lacks its rbsp_trailing_bits.
  for (size_t n = 0; n < nal.size(); ++n) {
    const std::vector<uint8_t> cut(nal.begin(), nal.begin() + static_cast<std::ptrdiff_t>(n));
    HevcParameterSets sets;
    HevcNalUnitInfo info;
    const Status st = read_hevc_nal_unit(cut, offset, sets, info);
    if (st.ok()) {
      ASSERT_NE(info.sps, nullptr) << n;
      EXPECT_NE(info.sps->trailing_bits, TrailingBits::normal) << n;
    } else {
      EXPECT_LE(st.error().bit, 8 * (offset + n)) << n;
      EXPECT_GE(st.error().bit, 8 * offset) << n;
    }
  }
  // One byte too many after the trailing bits.
  std::vector<uint8_t> longer = nal;
  longer.push_back(0x80);
  HevcParameterSets sets;
  HevcNalUnitInfo info;
  EXPECT_FALSE(read_hevc_nal_unit(longer, offset, sets, info).ok());
}

TEST(HevcNalUnit, ArbitraryBytesNeverCrashOrHang) {
  uint32_t x = 12345;
  const auto next = [&x] {
    x = x * 1664525u + 1013904223u;
    return static_cast<uint8_t>(x >> 24);
  };
  HevcParameterSets sets;
  size_t failures = 0;
  for (int k = 0; k < 4000; ++k) {
    std::vector<uint8_t> nal(2 + next() % 64);
    for (auto& b : nal) b = next();
    nal[0] = static_cast<uint8_t>(k % 2 ? HEVC_NAL_SPS << 1 : HEVC_NAL_PPS << 1);
    nal[1] = static_cast<uint8_t>(1 + (k % 3 == 0 ? 8 : 0));  // nuh_layer_id 0 or 1
    HevcNalUnitInfo info;
    if (!read_hevc_nal_unit(nal, 0, sets, info).ok()) ++failures;
  }
  EXPECT_GT(failures, 0u);
}

}  // namespace
}  // namespace v3c
