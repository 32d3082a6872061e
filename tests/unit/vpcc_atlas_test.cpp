// Hand-built V-PCC atlas structures through Writer, Reader and Writer again (the same bits,
// edge values included): the ASPS V-PCC extension, point local reconstruction, VUI with HRD,
// the atlas adaptation parameter set with camera parameters, and every patch mode of I and P
// tiles; and the failures of a truncated patch and of a reserved patch mode, at their place.
#include <gtest/gtest.h>

#include "support/round_trip.hpp"

#include <deque>
#include <limits>
#include <string>

#include "v3c/syntax/atlas/aaps.hpp"
#include "v3c/syntax/atlas/atlas_tile_layer.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c {
namespace {

constexpr uint32_t kMaxUe = 0xFFFFFFFEu;  // the largest ue(v) the Writer codes
constexpr int32_t kMaxSe = std::numeric_limits<int32_t>::max();

using test::keep;
using test::read_failure;
using test::write;

// Writes s, reads it back into `back`, writes that again: same bytes (a structure may end
// mid-byte: up to 7 bits of padding are left unread).
template <class S, class D>
S round_trip(const S& s, D desc, S back = S{}) {
  return test::round_trip(s, desc, std::move(back), 7);
}

struct Recorder final : Sink {
  struct Seen {
    std::string name;
    uint64_t bit = 0;
    uint64_t len = 0;
  };
  std::vector<Seen> seen;
  void element(const Element& e) override { seen.push_back({to_string(e.name), e.bit, e.len}); }
  const Seen* find(const std::string& name, size_t nth = 0) const {
    for (const auto& s : seen)
      if (s.name == name && nth-- == 0) return &s;
    return nullptr;
  }
};

// --- parameter sets ---------------------------------------------------------------------------

HrdSubLayerParameters sub_layer_parameters(size_t count, uint32_t base) {
  HrdSubLayerParameters s;
  for (size_t j = 0; j < count; ++j) {
    s.hrd_bit_rate_value_minus1.push_back(j == 0 ? kMaxUe : base + static_cast<uint32_t>(j));
    s.hrd_cab_size_value_minus1.push_back(j == 0 ? 0 : kMaxUe);
    s.hrd_cbr_flag.push_back(static_cast<uint8_t>(j & 1));
  }
  return s;
}

// `fixed_rate` takes the other branch of every HRD condition; `box` adds the display box and the
// anchor point, which need the ASPS bit depth.
VuiParameters rich_vui(bool fixed_rate, bool box) {
  VuiParameters p;
  p.vui_timing_info_present_flag = true;
  p.vui_num_units_in_tick = 0xFFFFFFFFu;
  p.vui_time_scale = 1;
  p.vui_poc_proportional_to_timing_flag = true;
  p.vui_num_ticks_poc_diff_one_minus1 = kMaxUe;
  p.vui_hrd_parameters_present_flag = true;
  auto& h = p.hrd;
  h.hrd_nal_parameters_present_flag = true;
  h.hrd_acl_parameters_present_flag = !fixed_rate;
  h.hrd_bit_rate_scale = 15;
  h.hrd_cab_size_scale = 15;
  HrdSubLayer s;
  if (fixed_rate) {
    s.hrd_fixed_atlas_rate_general_flag = true;
    s.hrd_fixed_atlas_rate_within_cas_flag = true;  // inferred
    s.hrd_elemental_duration_in_tc_minus1 = kMaxUe;
    s.hrd_low_delay_flag = false;  // inferred
    s.hrd_cab_cnt_minus1 = 31;
    s.nal = sub_layer_parameters(32, 7);
  } else {
    s.hrd_low_delay_flag = true;
    s.hrd_cab_cnt_minus1 = 0;  // inferred
    s.nal = sub_layer_parameters(1, 0);
    s.acl = sub_layer_parameters(1, 0);
  }
  h.sub_layers = {s};
  p.vui_tile_restrictions_present_flag = true;
  p.vui_fixed_atlas_tile_structure_flag = true;
  p.vui_fixed_video_tile_structure_flag = true;
  p.vui_constrained_tiles_across_v3c_components_idc = 2;
  p.vui_max_num_tiles_per_atlas_minus1 = kMaxUe;
  p.vui_max_coded_video_resolution_present_flag = true;
  p.mcv.mcv_occupancy_resolution_present_flag = true;
  p.mcv.mcv_geometry_resolution_present_flag = !fixed_rate;
  p.mcv.mcv_attribute_resolution_present_flag = true;
  p.mcv.mcv_occupancy_width = kMaxUe;
  p.mcv.mcv_occupancy_height = 1;
  if (!fixed_rate) {
    p.mcv.mcv_geometry_width = 608;
    p.mcv.mcv_geometry_height = 1440;
  }
  p.mcv.mcv_attribute_width = 0;
  p.mcv.mcv_attribute_height = kMaxUe;
  p.vui_coordinate_system_parameters_present_flag = true;
  p.csp.csp_forward_axis = 2;
  p.csp.csp_delta_left_axis_minus1 = 1;
  p.csp.csp_forward_sign = true;
  p.csp.csp_up_sign = true;
  p.vui_unit_in_metres_flag = true;
  if (box) {
    p.vui_display_box_info_present_flag = true;
    p.vui_display_box_origin = {0, 0xFFFFFFFFu, 12345};
    p.vui_display_box_size = {0xFFFFFFFFu, 1, 0};
    p.vui_anchor_point_present_flag = true;
    p.vui_anchor_point = {0xFFFFFFFFu, 0, 77};
  }
  return p;
}

PlrInformation rich_plri() {
  PlrInformation p;
  p.maps.resize(2);
  auto& m0 = p.maps[0];
  m0.plri_map_present_flag = true;
  m0.plri_number_of_modes_minus1 = 15;  // 16 modes, 4-bit mode indices
  for (unsigned i = 0; i < 16; ++i) {
    m0.plri_interpolate_flag.push_back(static_cast<uint8_t>(i & 1));
    m0.plri_filling_flag.push_back(static_cast<uint8_t>((i >> 1) & 1));
    m0.plri_minimum_depth.push_back(static_cast<uint8_t>(i & 3));
    m0.plri_neighbour_minus1.push_back(static_cast<uint8_t>(3 - (i & 3)));
  }
  m0.plri_block_threshold_per_patch_minus1 = 63;
  auto& m1 = p.maps[1];
  m1.plri_map_present_flag = true;
  m1.plri_number_of_modes_minus1 = 2;  // 3 modes, 1-bit mode indices
  m1.plri_interpolate_flag = {1, 0, 1};
  m1.plri_filling_flag = {0, 1, 1};
  m1.plri_minimum_depth = {3, 0, 1};
  m1.plri_neighbour_minus1 = {0, 3, 2};
  m1.plri_block_threshold_per_patch_minus1 = 0;
  return p;
}

// Every branch that matters to the patches: 32-bit geometry, extended projections, eight
// orientations, normal-axis quantizers, patch size quantizers, two maps, raw and EOM patches in
// an auxiliary video, and (if `plr`) point local reconstruction on both maps.
AtlasSequenceParameterSet vpcc_asps(bool plr) {
  AtlasSequenceParameterSet a;
  a.asps_atlas_sequence_parameter_set_id = 15;
  a.asps_frame_width = 4096;
  a.asps_frame_height = 2048;
  a.asps_geometry_3d_bit_depth_minus1 = 31;
  a.asps_geometry_2d_bit_depth_minus1 = 15;
  a.asps_log2_max_atlas_frame_order_cnt_lsb_minus4 = 12;
  a.asps_max_dec_atlas_frame_buffering_minus1 = 3;
  a.asps_num_ref_atlas_frame_lists_in_asps = 1;
  a.ref_lists.resize(1);
  auto& r = a.ref_lists[0];
  r.num_ref_entries = 2;
  r.st_ref_atlas_frame_flag = {1, 1};
  r.abs_delta_afoc_st = {1, 2};
  r.straf_entry_sign_flag = {1, 1};
  r.afoc_lsb_lt = {0, 0};
  a.asps_use_eight_orientations_flag = true;
  a.asps_extended_projection_enabled_flag = true;
  a.asps_max_number_projections_minus1 = 17;
  a.asps_normal_axis_limits_quantization_enabled_flag = true;
  a.asps_normal_axis_max_delta_value_enabled_flag = true;
  a.asps_log2_patch_packing_block_size = 4;
  a.asps_patch_size_quantizer_present_flag = true;
  a.asps_map_count_minus1 = 1;
  a.asps_pixel_deinterleaving_enabled_flag = true;
  a.asps_map_pixel_deinterleaving_flag = {1, 0};
  a.asps_raw_patch_enabled_flag = true;
  a.asps_eom_patch_enabled_flag = true;
  a.asps_auxiliary_video_enabled_flag = true;
  a.asps_plr_enabled_flag = plr;
  if (plr) a.plr = rich_plri();
  a.asps_vui_parameters_present_flag = true;
  a.vui = rich_vui(false, false);
  a.asps_extension_present_flag = true;
  a.asps_vpcc_extension_present_flag = true;
  a.vpcc.asps_vpcc_remove_duplicate_point_enabled_flag = true;
  a.vpcc.asps_vpcc_surface_thickness_minus1 = kMaxUe;
  return a;
}

// A single tile with rows in the auxiliary video; raw offsets of explicit length if `explicit_raw`.
AtlasFrameParameterSet vpcc_afps(bool explicit_raw) {
  AtlasFrameParameterSet f;
  f.afps_atlas_frame_parameter_set_id = 63;
  f.afps_atlas_sequence_parameter_set_id = 15;
  f.tiles.tile_id = {0};
  f.tiles.auxiliary_video_tile_row_width_minus1 = 3;
  f.tiles.auxiliary_video_tile_row_height = {5};
  f.afps_num_ref_idx_default_active_minus1 = 1;
  f.afps_lod_mode_enabled_flag = true;
  f.afps_raw_3d_offset_bit_count_explicit_mode_flag = explicit_raw;
  return f;
}

auto asps_desc() {
  return [](auto& v, auto& a) { return atlas_sequence_parameter_set_rbsp(v, a); };
}

TEST(VpccAtlas, SequenceParameterSetWithVpccExtensionPlrAndVui) {
  const AtlasSequenceParameterSet a = vpcc_asps(true);
  const auto back = round_trip(a, asps_desc());
  EXPECT_TRUE(back.vpcc.asps_vpcc_remove_duplicate_point_enabled_flag);
  EXPECT_EQ(back.vpcc.asps_vpcc_surface_thickness_minus1, kMaxUe);
  ASSERT_EQ(back.plr.maps.size(), 2u);
  EXPECT_EQ(back.plr.maps[0].plri_number_of_modes_minus1, 15);
  EXPECT_EQ(back.plr.maps[0].mode_bits(), 4u);
  EXPECT_EQ(back.plr.maps[1].plri_neighbour_minus1, (std::vector<uint8_t>{0, 3, 2}));
  EXPECT_EQ(back.plr.maps[1].plri_block_threshold_per_patch_minus1, 0);
  ASSERT_EQ(back.vui.hrd.sub_layers.size(), 1u);
  EXPECT_TRUE(back.vui.hrd.sub_layers[0].hrd_low_delay_flag);
  EXPECT_EQ(back.vui.mcv.mcv_geometry_height, 1440u);
  EXPECT_EQ(back.vui.csp.csp_forward_axis, 2);

  // Without pixel deinterleaving and PLR the extension has no surface thickness; a map without
  // PLR has only its flag.
  AtlasSequenceParameterSet b = vpcc_asps(true);
  b.asps_pixel_deinterleaving_enabled_flag = false;
  b.asps_map_pixel_deinterleaving_flag.clear();
  b.asps_plr_enabled_flag = false;
  b.plr = {};
  b.vpcc.asps_vpcc_surface_thickness_minus1 = 0;
  b.asps_vui_parameters_present_flag = false;
  const auto with = write(a, asps_desc());
  const auto without = write(b, asps_desc());
  EXPECT_LT(without.size(), with.size());
  round_trip(b, asps_desc());
  AtlasSequenceParameterSet c = vpcc_asps(true);
  c.plr.maps[1] = PlrMapInformation{};
  round_trip(c, asps_desc());
}

TEST(VpccAtlas, VuiWithHrdMaxCodedResolutionCoordinatesDisplayBoxAndAnchor) {
  for (bool fixed_rate : {false, true}) {
    SCOPED_TRACE(fixed_rate ? "fixed atlas rate" : "low delay");
    const VuiParameters p = rich_vui(fixed_rate, true);
    const auto desc = [](auto& v, auto& s) { return vui_parameters(v, s, 31u); };
    const auto back = round_trip(p, desc);
    EXPECT_EQ(back.vui_display_box_origin[1], 0xFFFFFFFFu);
    EXPECT_EQ(back.vui_anchor_point[2], 77u);
    const auto& s = back.hrd.sub_layers.at(0);
    EXPECT_EQ(s.nal.hrd_bit_rate_value_minus1.size(), fixed_rate ? 32u : 1u);
    EXPECT_EQ(s.acl.hrd_cab_size_value_minus1.size(), fixed_rate ? 0u : 1u);
    EXPECT_EQ(s.hrd_fixed_atlas_rate_within_cas_flag, fixed_rate);
  }
  // The display box is u(v) of asps_geometry_3d_bit_depth_minus1 + 1 bits: 8 bits each here.
  VuiParameters small;
  small.vui_display_box_info_present_flag = true;
  small.vui_display_box_origin = {255, 0, 1};
  const auto bytes = write(small, [](auto& v, auto& s) { return vui_parameters(v, s, 7u); });
  EXPECT_EQ(bytes.size(), 7u);  // 6 flags, 6 x 8 bits, the anchor flag: 55 bits
  // Without the bit depth, a VUI with a display box fails, naming the element.
  BitWriter bw;
  Writer w(&bw);
  const Status st = vui_parameters(w, small);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("vui_display_box_origin"), std::string::npos);
  EXPECT_NE(st.error().message.find("asps_geometry_3d_bit_depth_minus1"), std::string::npos);
}

TEST(VpccAtlas, AdaptationParameterSetWithCameraParameters) {
  AtlasAdaptationParameterSet a;
  a.aaps_atlas_adaptation_parameter_set_id = 63;
  a.aaps_log2_max_afoc_present_flag = true;
  a.aaps_log2_max_atlas_frame_order_cnt_lsb_minus4 = 12;
  a.aaps_extension_present_flag = true;
  a.aaps_vpcc_extension_present_flag = true;
  a.aaps_extension_6bits = 0x3F;
  a.aaps_extension_data_flag = {1, 0, 0, 1, 0};
  auto& e = a.vpcc;
  e.aaps_vpcc_camera_parameters_present_flag = true;
  auto& c = e.acp;
  c.acp_camera_model = 1;
  c.acp_scale_enabled_flag = true;
  c.acp_offset_enabled_flag = true;
  c.acp_rotation_enabled_flag = true;
  c.acp_scale_on_axis = {0, 1, 0xFFFFFFFFu};
  c.acp_offset_on_axis = {0x80000000u, 0xFFFFFFFFu, 0x7FFFFFFFu};
  c.acp_rotation_qx = 0x8000;
  c.acp_rotation_qy = 0xFFFF;
  c.acp_rotation_qz = 0x7FFF;
  const auto desc = [](auto& v, auto& s) { return atlas_adaptation_parameter_set_rbsp(v, s); };
  const auto back = round_trip(a, desc);
  EXPECT_EQ(back.aaps_extension_data_flag, a.aaps_extension_data_flag);
  EXPECT_EQ(back.vpcc.acp.offset_on_axis(0), std::numeric_limits<int32_t>::min());
  EXPECT_EQ(back.vpcc.acp.offset_on_axis(1), -1);
  EXPECT_EQ(back.vpcc.acp.offset_on_axis(2), std::numeric_limits<int32_t>::max());
  EXPECT_EQ(back.vpcc.acp.rotation_qx(), std::numeric_limits<int16_t>::min());
  EXPECT_EQ(back.vpcc.acp.rotation_qy(), -1);
  EXPECT_EQ(back.vpcc.acp.rotation_qz(), std::numeric_limits<int16_t>::max());
  EXPECT_EQ(back.vpcc.acp.acp_scale_on_axis[2], 0xFFFFFFFFu);

  // The smallest: an id and two zero flags. Another camera model has no camera fields, and is
  // a warning, not an error.
  AtlasAdaptationParameterSet plain;
  EXPECT_EQ(write(plain, desc), (std::vector<uint8_t>{0x90}));  // 1 0 0, stop bit 1, zeros
  AtlasAdaptationParameterSet other;
  other.aaps_extension_present_flag = true;
  other.aaps_vpcc_extension_present_flag = true;
  other.vpcc.aaps_vpcc_camera_parameters_present_flag = true;
  other.vpcc.acp.acp_camera_model = 255;
  const auto bytes = write(other, desc);
  BitReader br(bytes);
  PositionMap map;
  DiagnosticCollector diags;
  Reader r(br, map, &diags);
  AtlasAdaptationParameterSet back2;
  ASSERT_TRUE(desc(r, back2).ok());
  EXPECT_EQ(back2.vpcc.acp.acp_camera_model, 255);
  EXPECT_EQ(diags.count(Severity::error), 0u);
  EXPECT_EQ(diags.count(Severity::warning), 1u);
  // A MIV extension is kept as bits, up to the trailing bits.
  AtlasAdaptationParameterSet miv;
  miv.aaps_extension_present_flag = true;
  miv.aaps_miv_extension_present_flag = true;
  miv.aaps_miv_extension_bits = {0, 1, 1, 0, 1};
  EXPECT_EQ(round_trip(miv, desc).aaps_miv_extension_bits, miv.aaps_miv_extension_bits);
}

// --- tiles ------------------------------------------------------------------------------------

constexpr unsigned kIdrNLp = 23;  // an IRAP tile: ath_no_output_of_prior_atlas_frames_flag
constexpr unsigned kTrailR = 1;

AtlasTileHeader tile_header(uint32_t type, const AtlasFrameParameterSet& afps) {
  AtlasTileHeader h;
  h.ath_atlas_frame_parameter_set_id = afps.afps_atlas_frame_parameter_set_id;
  h.ath_atlas_adaptation_parameter_set_id = 63;
  h.ath_type = type;
  h.ath_atlas_frm_order_cnt_lsb = 0xFFFF;  // 16 bits
  h.ath_ref_atlas_frame_list_asps_flag = true;
  h.ath_pos_min_d_quantizer = 2;        // pdu_3d_offset_d: 30 bits
  h.ath_pos_delta_max_d_quantizer = 3;  // pdu_3d_range_d: 13 bits
  h.ath_patch_size_x_info_quantizer = 4;
  h.ath_patch_size_y_info_quantizer = 0;
  if (afps.afps_raw_3d_offset_bit_count_explicit_mode_flag)
    h.ath_raw_3d_offset_axis_bit_count_minus1 = 31;  // rpdu_3d_offset_*: 32 bits
  if (type == P_TILE) {
    h.ath_num_ref_idx_active_override_flag = true;
    h.ath_num_ref_idx_active_minus1 = 1;  // NumRefIdxActive 2: reference indices are coded
  }
  return h;
}

PatchDataUnit edge_pdu(bool plr) {
  PatchDataUnit u;
  u.pdu_2d_pos_x = kMaxUe;
  u.pdu_2d_pos_y = 0;
  u.pdu_2d_size_x_minus1 = 1;   // 2 x 16 samples: 2 blocks
  u.pdu_2d_size_y_minus1 = 40;  // 41 samples: 3 blocks
  u.pdu_3d_offset_u = 0xFFFFFFFFu;
  u.pdu_3d_offset_v = 0;
  u.pdu_3d_offset_d = (1u << 30) - 1;
  u.pdu_3d_range_d = (1u << 13) - 1;
  u.pdu_projection_id = 17;
  u.pdu_orientation_index = 7;
  u.pdu_lod_enabled_flag = true;
  u.pdu_lod_scale_x_minus1 = 0xFFFF;
  u.pdu_lod_scale_y_idc = 0;
  if (plr) {
    // 6 blocks: map 0 (threshold 64) is one patch-level mode, map 1 (threshold 1) per block.
    u.plrd.resize(2);
    u.plrd[0].plrd_level = true;  // inferred
    u.plrd[0].plrd_present_flag = true;
    u.plrd[0].plrd_mode_minus1 = 15;
    u.plrd[1].plrd_level = false;
    u.plrd[1].plrd_present_block_flag = {1, 0, 0, 1, 1, 0};
    u.plrd[1].plrd_block_mode_minus1 = {1, 0, 0, 0, 1, 0};
  }
  return u;
}

RawPatchDataUnit edge_rpdu(bool in_auxiliary_video, uint32_t offset) {
  RawPatchDataUnit u;
  u.rpdu_patch_in_auxiliary_video_flag = in_auxiliary_video;
  u.rpdu_2d_pos_x = 3;
  u.rpdu_2d_pos_y = kMaxUe;
  u.rpdu_2d_size_x_minus1 = 0;
  u.rpdu_2d_size_y_minus1 = 9;
  u.rpdu_3d_offset_u = offset;
  u.rpdu_3d_offset_v = 0;
  u.rpdu_3d_offset_d = offset;
  u.rpdu_points_minus1 = kMaxUe;
  return u;
}

EomPatchDataUnit edge_epdu(bool in_auxiliary_video) {
  EomPatchDataUnit u;
  u.epdu_patch_in_auxiliary_video_flag = in_auxiliary_video;
  u.epdu_2d_pos_x = 1;
  u.epdu_2d_pos_y = 2;
  u.epdu_2d_size_x_minus1 = kMaxUe;
  u.epdu_2d_size_y_minus1 = 0;
  u.epdu_patch_count_minus1 = 2;
  u.associations = {{0, kMaxUe}, {kMaxUe, 0}, {7, 1}};
  return u;
}

struct TileCase {
  AtlasSequenceParameterSet asps;
  AtlasFrameParameterSet afps;
  unsigned nal_unit_type = kIdrNLp;
};

// The tile layer: header, data unit and trailing bits, as atlas_tile_layer_rbsp visits them.
auto tile_desc(const TileCase& c) {
  return [&c](auto& v, auto& l) -> Status {
    const AtlasSequenceParameterSet* asps = nullptr;
    const AtlasFrameParameterSet* afps = nullptr;
    TRY(atlas_tile_header(
        v, l.header, c.nal_unit_type, [&c](uint32_t) { return &c.asps; },
        [&c](uint32_t) { return &c.afps; }, asps, afps));
    const AtlasTileContext ctx{*asps, *afps, l.header, c.nal_unit_type};
    VpccTileState state;
    TRY(atlas_tile_data_unit(v, l.data, ctx, state));
    return v.rbsp_trailing_bits();
  };
}

AtlasTileLayer intra_tile(const TileCase& c) {
  AtlasTileLayer l;
  l.header = tile_header(I_TILE, c.afps);
  l.data.atdu_patch_mode = {VpccPatchMode::I_INTRA, VpccPatchMode::I_RAW, VpccPatchMode::I_EOM,
                            VpccPatchMode::I_INTRA, VpccPatchMode::I_END};
  const bool explicit_raw = c.afps.afps_raw_3d_offset_bit_count_explicit_mode_flag;
  l.data.vpcc = {edge_pdu(c.asps.asps_plr_enabled_flag),
                 edge_rpdu(true, explicit_raw ? 0xFFFFFFFFu : 0xFFFFu), edge_epdu(false),
                 edge_pdu(c.asps.asps_plr_enabled_flag)};
  return l;
}

TEST(VpccAtlas, IntraTileWithEveryIModeAndPlr) {
  for (bool explicit_raw : {true, false}) {
    SCOPED_TRACE(explicit_raw ? "explicit raw offset bits" : "inferred raw offset bits");
    const TileCase c{vpcc_asps(true), vpcc_afps(explicit_raw), kIdrNLp};
    const AtlasTileLayer l = intra_tile(c);
    const auto back = round_trip(l, tile_desc(c));
    ASSERT_EQ(back.data.vpcc.size(), 4u);
    const auto* pdu = std::get_if<PatchDataUnit>(&back.data.vpcc[0]);
    ASSERT_NE(pdu, nullptr);
    EXPECT_EQ(pdu->pdu_3d_offset_u, 0xFFFFFFFFu);
    EXPECT_EQ(pdu->pdu_projection_id, 17);
    ASSERT_EQ(pdu->plrd.size(), 2u);
    EXPECT_EQ(pdu->plrd[1].plrd_present_block_flag.size(), 6u);
    EXPECT_EQ(pdu->plrd[0].plrd_mode_minus1, 15);
    const auto* rpdu = std::get_if<RawPatchDataUnit>(&back.data.vpcc[1]);
    ASSERT_NE(rpdu, nullptr);
    EXPECT_TRUE(rpdu->rpdu_patch_in_auxiliary_video_flag);
    EXPECT_EQ(rpdu->rpdu_points_minus1, kMaxUe);
    const auto* epdu = std::get_if<EomPatchDataUnit>(&back.data.vpcc[2]);
    ASSERT_NE(epdu, nullptr);
    EXPECT_EQ(epdu->associations.size(), 3u);
    EXPECT_EQ(epdu->associations[1].epdu_associated_patch_idx, kMaxUe);
  }
}

TEST(VpccAtlas, InterTileWithEveryPMode) {
  // Without PLR, a P tile needs nothing from its reference frames to parse.
  TileCase c{vpcc_asps(false), vpcc_afps(false), kTrailR};
  c.afps.tiles.auxiliary_video_tile_row_height = {0};  // no auxiliary video rows: no flags
  AtlasTileLayer l;
  l.header = tile_header(P_TILE, c.afps);
  using M = VpccPatchMode;
  l.data.atdu_patch_mode = {M::P_SKIP,  M::P_MERGE, M::P_MERGE, M::P_MERGE, M::P_INTER,
                            M::P_INTRA, M::P_RAW,   M::P_EOM,   M::P_END};
  MergePatchDataUnit m2d;
  m2d.mpdu_ref_index = 1;
  m2d.mpdu_override_2d_params_flag = true;
  m2d.mpdu_2d_pos_x = -kMaxSe;
  m2d.mpdu_2d_pos_y = kMaxSe;
  m2d.mpdu_2d_delta_size_x = -1;
  m2d.mpdu_2d_delta_size_y = 0;
  MergePatchDataUnit m3d;
  m3d.mpdu_override_3d_params_flag = true;
  m3d.mpdu_3d_offset_u = kMaxSe;
  m3d.mpdu_3d_offset_v = -kMaxSe;
  m3d.mpdu_3d_offset_d = 1;
  m3d.mpdu_3d_range_d = -1;
  MergePatchDataUnit none;  // neither 2-D nor 3-D parameters overridden
  InterPatchDataUnit i;
  i.ipdu_ref_index = 1;
  i.ipdu_patch_index = -kMaxSe;
  i.ipdu_2d_pos_x = kMaxSe;
  i.ipdu_2d_pos_y = -1;
  i.ipdu_2d_delta_size_x = 1;
  i.ipdu_2d_delta_size_y = -kMaxSe;
  i.ipdu_3d_offset_u = 0;
  i.ipdu_3d_offset_v = 2;
  i.ipdu_3d_offset_d = -3;
  i.ipdu_3d_range_d = kMaxSe;
  l.data.vpcc = {SkipPatchDataUnit{}, m2d, m3d, none, i, edge_pdu(false), edge_rpdu(false, 0xFFFFu),
                 edge_epdu(false)};
  const auto back = round_trip(l, tile_desc(c));
  ASSERT_EQ(back.data.vpcc.size(), 8u);
  EXPECT_NE(std::get_if<SkipPatchDataUnit>(&back.data.vpcc[0]), nullptr);
  EXPECT_EQ(std::get<MergePatchDataUnit>(back.data.vpcc[1]).mpdu_2d_pos_x, -kMaxSe);
  EXPECT_EQ(std::get<MergePatchDataUnit>(back.data.vpcc[2]).mpdu_3d_range_d, -1);
  EXPECT_FALSE(std::get<MergePatchDataUnit>(back.data.vpcc[3]).mpdu_override_3d_params_flag);
  EXPECT_EQ(std::get<InterPatchDataUnit>(back.data.vpcc[4]).ipdu_patch_index, -kMaxSe);
  EXPECT_EQ(std::get<InterPatchDataUnit>(back.data.vpcc[4]).ipdu_ref_index, 1);

  // With one active reference the reference indices are not coded: they are inferred to be 0.
  AtlasTileLayer one = l;
  one.header.ath_num_ref_idx_active_minus1 = 0;
  for (auto& p : one.data.vpcc) {
    if (auto* m = std::get_if<MergePatchDataUnit>(&p)) m->mpdu_ref_index = 0;
    if (auto* ip = std::get_if<InterPatchDataUnit>(&p)) ip->ipdu_ref_index = 0;
  }
  const auto one_back = round_trip(one, tile_desc(c));
  EXPECT_EQ(std::get<MergePatchDataUnit>(one_back.data.vpcc[1]).mpdu_ref_index, 0);

  // Writing a patch whose structure does not match its mode fails, naming both.
  AtlasTileLayer wrong = l;
  wrong.data.vpcc[4] = edge_pdu(false);
  BitWriter bw;
  Writer w(&bw);
  const Status st = tile_desc(c)(w, wrong);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("P_INTER"), std::string::npos) << st.error().message;
  EXPECT_NE(st.error().message.find("inter_patch_data_unit"), std::string::npos);
  EXPECT_NE(st.error().message.find("holds a patch_data_unit"), std::string::npos);
}

// Inter, merge and skip patches with point local reconstruction: the block count comes from the
// reference patch, through the tile state; so does the derived placement.
TEST(VpccAtlas, PredictedPatchesWithPlrThroughTheTileState) {
  const AtlasSequenceParameterSet asps = vpcc_asps(true);
  const AtlasFrameParameterSet afps = vpcc_afps(false);
  const AtlasTileHeader ath = tile_header(P_TILE, afps);
  const AtlasTileContext ctx{asps, afps, ath, kTrailR};
  const auto known = [](int64_t x, int64_t y, int64_t w, int64_t h) {
    VpccPatch2d r;
    r.pos_x = x;
    r.pos_y = y;
    r.size_x = w;
    r.size_y = h;
    r.known = true;
    return r;
  };
  const std::vector<VpccPatch2d> ref0{known(0, 0, 16, 16), known(32, 16, 64, 48),
                                      known(0, 64, 16, 1), known(16, 16, 32, 32)};
  const std::vector<VpccPatch2d> ref1{known(0, 0, 160, 16), known(48, 48, 16, 16)};
  using M = VpccPatchMode;
  const std::vector<unsigned> modes{M::P_INTER, M::P_MERGE, M::P_MERGE, M::P_SKIP, M::P_INTRA};

  InterPatchDataUnit
      i;  // ref 0, RefPatchIdx 0 + 1: 64x48 grown by 16 and shrunk by 1: 5 x 3 blocks
  i.ipdu_patch_index = 1;
  i.ipdu_2d_pos_x = 2;
  i.ipdu_2d_pos_y = -1;
  i.ipdu_2d_delta_size_x = 1;
  i.ipdu_2d_delta_size_y = -1;
  i.plrd.resize(2);
  i.plrd[0].plrd_level = true;  // inferred: 15 blocks <= 64
  i.plrd[1].plrd_level = false;
  i.plrd[1].plrd_present_block_flag.assign(15, 0);
  i.plrd[1].plrd_block_mode_minus1.assign(15, 0);
  i.plrd[1].plrd_present_block_flag[14] = 1;
  i.plrd[1].plrd_block_mode_minus1[14] = 1;
  MergePatchDataUnit m2d;  // ref 1, patch 1: 16x16 grown to 32x16: 2 blocks
  m2d.mpdu_ref_index = 1;
  m2d.mpdu_override_2d_params_flag = true;
  m2d.mpdu_2d_delta_size_x = 1;
  m2d.plrd.resize(2);
  m2d.plrd[0].plrd_level = true;
  m2d.plrd[0].plrd_present_flag = false;
  m2d.plrd[1].plrd_level = true;
  m2d.plrd[1].plrd_present_flag = true;
  m2d.plrd[1].plrd_mode_minus1 = 1;
  MergePatchDataUnit m3d;  // ref 0, patch 2 unchanged in 2-D: 16x1, one block
  m3d.mpdu_override_3d_params_flag = true;
  m3d.mpdu_3d_offset_d = -5;
  m3d.mpdu_override_plr_flag = true;
  m3d.plrd.resize(2);
  m3d.plrd[0].plrd_level = true;
  m3d.plrd[1].plrd_level = true;  // inferred: 1 block <= 1
  std::vector<VpccPatch> patches{i, m2d, m3d, SkipPatchDataUnit{}, edge_pdu(true)};
  std::get<PatchDataUnit>(patches[4]).pdu_2d_pos_x = 7;

  VpccTileState last;
  const auto desc = [&](auto& v, auto& ps) -> Status {
    VpccTileState s;
    s.references = {&ref0, &ref1};
    if constexpr (std::remove_reference_t<decltype(v)>::reading) ps.resize(modes.size());
    for (size_t p = 0; p < modes.size(); ++p) {
      auto scope = v.scope(Name("patch_information_data", p));
      TRY(vpcc_patch_information_data(v, ps[p], static_cast<unsigned>(p), modes[p], ctx, s));
    }
    last = s;
    return {};
  };
  const auto back = round_trip(patches, desc);
  EXPECT_EQ(std::get<InterPatchDataUnit>(back[0]).plrd[1].plrd_present_block_flag.size(), 15u);
  EXPECT_EQ(std::get<MergePatchDataUnit>(back[1]).plrd[1].plrd_mode_minus1, 1);

  ASSERT_EQ(last.patches.size(), 5u);
  const VpccPatch2d& pi = last.patches[0];
  EXPECT_TRUE(pi.known);
  EXPECT_EQ(pi.pos_x, 32 + 2 * 16);
  EXPECT_EQ(pi.pos_y, 16 - 16);
  EXPECT_EQ(pi.size_x, 64 + 16);
  EXPECT_EQ(pi.size_y, 48 - 1);
  EXPECT_EQ(last.patches[1].size_x, 32);
  EXPECT_EQ(last.patches[2].size_y, 1);
  EXPECT_EQ(last.patches[3].pos_x, 16);  // skip: ref 0, patch 3
  EXPECT_EQ(last.patches[4].pos_x, 7 * 16);
  EXPECT_EQ(last.patches[4].size_x, 2 * 16);
  EXPECT_EQ(last.patches[4].size_y, 41);
  // PredPatchIdx: 2 after the inter patch, the merge index, then + 3 for the skip patch.
  EXPECT_EQ(last.pred_patch_idx, 2 + 3);

  // Derived again from the parsed patches, the placements are the same.
  VpccTileState again;
  again.references = {&ref0, &ref1};
  for (size_t p = 0; p < back.size(); ++p) {
    const VpccPatch2d& r = vpcc_derive_patch_2d(again, back[p], static_cast<unsigned>(p), ctx);
    EXPECT_EQ(r.pos_x, last.patches[p].pos_x) << p;
    EXPECT_EQ(r.size_y, last.patches[p].size_y) << p;
  }

  // Without the reference frames (the form the tile data unit calls), the PLR data of an inter
  // patch cannot be sized: a clear failure.
  BitWriter bw;
  Writer w(&bw);
  const Status st = vpcc_patch_information_data(w, patches[0], 0, M::P_INTER, ctx);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("reference"), std::string::npos) << st.error().message;
}

// Across tile layers: an inter patch with point local reconstruction finds its reference patch
// in the frame its tile's reference list names (AFOC - 1 here), through the atlas frames the
// layers share, reading and writing alike; without that frame it fails clearly.
TEST(VpccAtlas, InterPatchWithPlrPredictsFromTheReferenceAtlasFrame) {
  const TileCase c{vpcc_asps(true), vpcc_afps(false), kIdrNLp};
  AtlasTileLayer f0 = intra_tile(c);  // patch 0: 2 x 3 blocks
  f0.header.ath_atlas_frm_order_cnt_lsb = 0xFFFF;
  AtlasTileLayer f1;
  f1.header = tile_header(P_TILE, c.afps);
  f1.header.ath_atlas_frm_order_cnt_lsb = 0;  // wraps: AFOC 0x10000, its first reference 0xFFFF
  f1.data.atdu_patch_mode = {VpccPatchMode::P_INTER, VpccPatchMode::P_END};
  InterPatchDataUnit i;
  i.ipdu_ref_index = 0;
  i.ipdu_patch_index = 0;
  i.ipdu_2d_delta_size_y = 16;  // 3 blocks high grown by 16 samples: 2 x 4 = 8 blocks
  i.plrd.resize(2);
  i.plrd[0].plrd_level = true;  // inferred: 8 blocks <= 64
  i.plrd[0].plrd_present_flag = true;
  i.plrd[0].plrd_mode_minus1 = 3;
  i.plrd[1].plrd_level = false;
  i.plrd[1].plrd_present_block_flag = {1, 0, 0, 0, 0, 0, 0, 1};
  i.plrd[1].plrd_block_mode_minus1 = {1, 0, 0, 0, 0, 0, 0, 0};
  f1.data.vpcc = {i};

  const auto find_asps = [&c](uint32_t) { return &c.asps; };
  const auto find_afps = [&c](uint32_t) { return &c.afps; };
  AtlasFrameCounter written;
  std::vector<std::vector<uint8_t>> layers;
  for (const auto* l : {&f0, &f1}) {
    BitWriter bw;
    Writer w(&bw);
    const unsigned type = l == &f0 ? kIdrNLp : kTrailR;
    const Status st = atlas_tile_layer_rbsp(w, *l, type, find_asps, find_afps, written);
    ASSERT_TRUE(st.ok()) << st.describe();
    layers.push_back(bw.take());
  }
  AtlasFrameCounter read;
  std::vector<AtlasTileLayer> back(2);
  for (size_t k = 0; k < 2; ++k) {
    BitReader br(layers[k]);
    PositionMap map;
    DiagnosticCollector diags;
    Reader r(br, map, &diags);
    const Status st =
        atlas_tile_layer_rbsp(r, back[k], k == 0 ? kIdrNLp : kTrailR, find_asps, find_afps, read);
    ASSERT_TRUE(st.ok()) << st.describe();
    EXPECT_EQ(diags.count(Severity::error), 0u);
  }
  const auto& ib = std::get<InterPatchDataUnit>(back[1].data.vpcc[0]);
  EXPECT_EQ(ib.plrd[1].plrd_present_block_flag.size(), 8u);
  EXPECT_EQ(ib.plrd[0].plrd_mode_minus1, 3);

  // The P tile alone, with no earlier frame: its reference patch is unknown.
  AtlasFrameCounter fresh;
  BitReader br(layers[1]);
  PositionMap map;
  Reader r(br, map);
  AtlasTileLayer alone;
  const Status st = atlas_tile_layer_rbsp(r, alone, kTrailR, find_asps, find_afps, fresh);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("reference"), std::string::npos) << st.error().message;
}

TEST(VpccAtlas, TruncatedPatchFailsAtTheElementThatDoesNotFit) {
  const TileCase c{vpcc_asps(true), vpcc_afps(true), kIdrNLp};
  const AtlasTileLayer l = intra_tile(c);
  BitWriter bw;
  Recorder rec;
  Writer w(&bw, 0, &rec);
  ASSERT_TRUE(tile_desc(c)(w, l).ok());
  auto bytes = bw.take();
  // Patch 3 is a patch_data_unit: cut the tile in the middle of its 32-bit pdu_3d_offset_u.
  const auto* e = rec.find("pdu_3d_offset_u", 1);
  ASSERT_NE(e, nullptr);
  ASSERT_EQ(e->len, 32u);
  bytes.resize(static_cast<size_t>((e->bit + 16) / 8));
  const Status st = read_failure<AtlasTileLayer>(bytes, tile_desc(c));
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().bit, e->bit);
  EXPECT_NE(st.error().path.find("patch_information_data[3].patch_data_unit"), std::string::npos)
      << st.error().path;
  EXPECT_NE(st.error().message.find("pdu_3d_offset_u"), std::string::npos) << st.error().message;

  // Cut inside the EOM associations instead.
  const auto* a = rec.find("epdu_points[2]");
  ASSERT_NE(a, nullptr);
  bytes = keep(write(l, tile_desc(c)));
  bytes.resize(static_cast<size_t>(a->bit / 8));
  const Status st2 = read_failure<AtlasTileLayer>(bytes, tile_desc(c));
  ASSERT_FALSE(st2.ok());
  EXPECT_LE(st2.error().bit, a->bit);
  EXPECT_GE(st2.error().bit, rec.find("epdu_associated_patch_idx[1]")->bit);
  EXPECT_NE(st2.error().path.find("patch_information_data[2].eom_patch_data_unit"),
            std::string::npos)
      << st2.error().path;
}

TEST(VpccAtlas, ReservedPatchModeFailsNamingTheMode) {
  struct Case {
    uint32_t tile_type;
    uint32_t mode;
    const char* tile_name;
  };
  for (const Case k : {Case{I_TILE, 3, "I_TILE"}, Case{I_TILE, 13, "I_TILE"},
                       Case{I_TILE, 15, "I_TILE"}, Case{P_TILE, 6, "P_TILE"}}) {
    SCOPED_TRACE(std::string(k.tile_name) + " mode " + std::to_string(k.mode));
    TileCase c{vpcc_asps(false), vpcc_afps(false), k.tile_type == I_TILE ? kIdrNLp : kTrailR};
    const AtlasTileLayer l = [&] {
      AtlasTileLayer t;
      t.header = tile_header(k.tile_type, c.afps);
      return t;
    }();
    // The tile header as the Writer codes it, then the reserved mode and a few bits.
    BitWriter bw;
    Writer w(&bw);
    const AtlasSequenceParameterSet* asps = nullptr;
    const AtlasFrameParameterSet* afps = nullptr;
    AtlasTileHeader h = l.header;
    ASSERT_TRUE(atlas_tile_header(
                    w, h, c.nal_unit_type, [&c](uint32_t) { return &c.asps; },
                    [&c](uint32_t) { return &c.afps; }, asps, afps)
                    .ok());
    bw.write_ue(k.mode);
    const uint64_t after_mode = bw.position();
    bw.write(0xFFFF, 16);
    bw.write(1, 1);
    bw.write(0, static_cast<unsigned>((8 - (bw.position() & 7)) & 7));
    const Status st = read_failure<AtlasTileLayer>(bw.take(), tile_desc(c));
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.error().bit, after_mode);
    const std::string& m = st.error().message;
    EXPECT_NE(m.find("atdu_patch_mode " + std::to_string(k.mode)), std::string::npos) << m;
    EXPECT_NE(m.find("reserved"), std::string::npos) << m;
    EXPECT_NE(m.find(k.tile_name), std::string::npos) << m;
    EXPECT_NE(st.error().path.find("patch_information_data[0]"), std::string::npos)
        << st.error().path;
  }
}

TEST(VpccAtlas, OrientationsThatTransposeThePatchInTheAtlas) {
  VpccPatch2d r;
  r.size_x = 48;
  r.size_y = 16;
  for (uint8_t o = 0; o < 8; ++o) {
    r.orientation = o;
    const bool transposed = o == 1 || o == 2 || o == 4 || o == 6;  // SWAP, ROT90, ROT270, MROT90
    EXPECT_EQ(r.atlas_size_x(), transposed ? 16 : 48) << int{o};
    EXPECT_EQ(r.atlas_size_y(), transposed ? 48 : 16) << int{o};
  }
  // A predicted patch keeps the orientation of its reference patch.
  const AtlasSequenceParameterSet asps = vpcc_asps(false);
  const AtlasFrameParameterSet afps = vpcc_afps(false);
  const AtlasTileHeader ath = tile_header(P_TILE, afps);
  const AtlasTileContext ctx{asps, afps, ath, kTrailR};
  PatchDataUnit pdu = edge_pdu(false);
  pdu.pdu_orientation_index = 1;
  VpccTileState first;
  const std::vector<VpccPatch2d> ref{vpcc_derive_patch_2d(first, pdu, 0, ctx)};
  EXPECT_TRUE(ref[0].transposed());
  VpccTileState s;
  s.references = {&ref};
  EXPECT_TRUE(vpcc_derive_patch_2d(s, SkipPatchDataUnit{}, 0, ctx).transposed());
  EXPECT_FALSE(vpcc_derive_patch_2d(s, SkipPatchDataUnit{}, 1, ctx).known);  // no patch 1
}

TEST(VpccAtlas, PatchesStayLean) {
  // Streams may carry millions of patches.
  EXPECT_LE(sizeof(VpccPatch), 72u);
  EXPECT_LE(sizeof(PatchDataUnit), 64u);
  EXPECT_LE(sizeof(VpccPatch2d), 40u);
}

}  // namespace
}  // namespace v3c
