// Hand-built atlas parameter sets and tile headers through Writer, Reader and Writer again, in
// NAL units of a V3C_AD unit (emulation prevention and parameter-set activation included).
#include <gtest/gtest.h>

#include "support/round_trip.hpp"

#include <deque>

#include "v3c/parser/stream_writer.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/v3c/parameter_set_store.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c {
namespace {

AtlasSequenceParameterSet vdmc_asps() {
  AtlasSequenceParameterSet a;
  a.asps_atlas_sequence_parameter_set_id = 15;
  a.asps_frame_width = 2048;
  a.asps_frame_height = 1088;
  a.asps_geometry_3d_bit_depth_minus1 = 31;
  a.asps_log2_max_atlas_frame_order_cnt_lsb_minus4 = 12;
  a.asps_long_term_ref_atlas_frames_flag = true;
  a.asps_num_ref_atlas_frame_lists_in_asps = 2;
  a.ref_lists.resize(2);
  a.ref_lists[0].num_ref_entries = 3;
  a.ref_lists[0].st_ref_atlas_frame_flag = {1, 0, 1};
  a.ref_lists[0].abs_delta_afoc_st = {0, 0, 7};
  a.ref_lists[0].straf_entry_sign_flag = {1, 0, 0};
  a.ref_lists[0].afoc_lsb_lt = {0, 65535, 0};
  a.ref_lists[1].num_ref_entries = 0;
  a.asps_extended_projection_enabled_flag = true;
  a.asps_max_number_projections_minus1 = 17;
  a.asps_log2_patch_packing_block_size = 7;
  a.asps_map_count_minus1 = 2;
  a.asps_pixel_deinterleaving_enabled_flag = true;
  a.asps_map_pixel_deinterleaving_flag = {1, 0, 1};
  a.asps_extension_present_flag = true;
  a.asps_vdmc_extension_present_flag = true;
  auto& e = a.vdmc;
  e.asve_subdivision_iteration_count = 7;
  e.asve_lod_adaptive_subdivision_flag = true;
  e.asve_edge_based_subdivision_flag = true;
  e.asve_subdivision_method = {0, 1, 2, 3, 4, 5, 7};
  e.asve_subdivision_min_edge_length = 65535;
  e.asve_quantization_parameters_present_flag = true;
  e.asve_inverse_quantization_offset_present_flag = true;
  e.asve_displacement_reference_qp_minus49 = -49;
  e.quantization.vqp_lod_quantization_flag = true;
  e.quantization.vqp_lod_delta_quantization_parameter_value.assign(8, {0, 3, 0});
  e.quantization.vqp_lod_delta_quantization_parameter_sign.assign(8, {0, 1, 0});
  e.quantization.vqp_bit_depth_offset = -3;
  e.asve_transform_method = VDMC_TRANSFORM_LINEAR_LIFTING;
  e.asve_directional_lifting_present_flag = true;
  e.lifting.vltp_adaptive_update_weight_flag = true;
  e.lifting.vltp_lifting_update_weight_numerator = {1, 2, 3, 4, 5, 6, 7};
  e.lifting.vltp_lifting_update_weight_denominator_minus1 = {0, 0, 0, 0, 0, 0, 9};
  e.lifting.vltp_adaptive_prediction_weight_flag = true;
  e.lifting.vltp_lifting_prediction_weight_numerator = {1, 1, 1, 1, 1, 1, 1};
  e.lifting.vltp_lifting_prediction_weight_denominator_minus1 = {1, 1, 1, 1, 1, 1, 1};
  e.lifting.vltp_directional_lifting_scale_denominator_minus1 = 1000;
  e.asve_attribute_information_present_flag = true;
  e.asve_attribute_frame_size_count = 2;
  e.asve_attribute_frame_width = {4096, 64};
  e.asve_attribute_frame_height = {4096, 64};
  e.asve_attribute_subtexture_enabled_flag = {1, 0};
  e.asve_projection_texcoord_enable_flag = true;
  e.asve_projection_texcoord_mapping_attribute_index_present_flag = true;
  e.asve_projection_texcoord_mapping_attribute_index = 127;
  e.asve_projection_texcoord_upscale_factor_minus1 = (uint64_t{1} << 40) - 1;
  e.asve_projection_raw_texcoord_present_flag = true;
  e.asve_projection_raw_texcoord_bit_depth_minus1 = 15;
  e.asve_vdmc_vui_parameters_present_flag = true;
  e.vui.vdmc_vui_one_submesh_per_independent_unit_attribute_flag = {1, 0};
  return a;
}

AtlasFrameParameterSet vdmc_afps() {
  AtlasFrameParameterSet f;
  f.afps_atlas_frame_parameter_set_id = 63;
  f.afps_atlas_sequence_parameter_set_id = 15;
  auto& t = f.tiles;
  t.single_tile_in_atlas_frame_flag = false;
  t.num_partition_columns_minus1 = 2;
  t.num_partition_rows_minus1 = 1;
  t.partition_column_width_minus1 = {3, 4};
  t.partition_row_height_minus1 = {5};
  t.num_tiles_in_atlas_frame_minus1 = 1;
  t.top_left_partition_idx = {0, 5};
  t.bottom_right_partition_column_offset = {1, 0};
  t.bottom_right_partition_row_offset = {0, 0};
  t.signalled_tile_id_flag = true;
  t.signalled_tile_id_length_minus1 = 4;
  t.tile_id = {3, 31};
  f.afps_output_flag_present_flag = true;
  f.afps_additional_lt_afoc_lsb_len = 5;
  f.afps_extension_present_flag = true;
  f.afps_vdmc_extension_present_flag = true;
  auto& e = f.vdmc;
  e.afve_overriden_flag = true;
  e.afve_subdivision_iteration_count = 7;
  e.afve_transform_method_present_flag = true;
  e.afve_subdivision_method_present_flag = true;
  e.afve_quantization_parameters_present_flag = true;
  e.afve_transform_parameters_present_flag = true;
  e.afve_subdivision_method = {1, 1, 1, 1, 1, 1, 1};
  e.afve_edge_based_subdivision_flag = true;
  e.afve_subdivision_min_edge_length = 9;
  e.quantization.vqp_quantization_parameters = {127, 0, 64};
  e.quantization.vqp_log2_lod_inverse_scale = {3, 0, 1};
  e.quantization.vqp_direct_quantization_enabled_flag = true;
  e.afve_transform_method = VDMC_TRANSFORM_LINEAR_LIFTING;
  e.lifting.vltp_skip_update_flag = true;  // the update weights are not coded: all zero
  e.lifting.vltp_lifting_update_weight_numerator.assign(7, 0);
  e.lifting.vltp_lifting_update_weight_denominator_minus1.assign(7, 0);
  e.afve_consistent_tiling_across_attributes_flag = false;
  e.attribute_tiles.resize(2);
  e.attribute_tiles[0].nal_tile_present_flag = true;
  e.attribute_tiles[0].tile_id = {32};
  e.attribute_tiles[1].tile_id = {33};
  e.afmi_num_submeshes_in_atlas_frame_minus1 = 63;
  e.afmi_signalled_submesh_id_flag = true;
  e.afmi_signalled_submesh_id_delta_length = 2;
  for (uint32_t i = 0; i < 64; ++i) e.afmi_submesh_id.push_back(i * 4 + 3);
  e.afve_projection_texcoord_present_flag.assign(64, 0);
  e.afve_projection_texcoord_present_flag[63] = 1;
  e.afve_projection_texcoord_width.assign(64, 0);
  e.afve_projection_texcoord_height.assign(64, 0);
  e.afve_projection_texcoord_gutter.assign(64, 0);
  e.afve_projection_texcoord_width[63] = 1024;
  e.afve_projection_texcoord_gutter[63] = 2;
  return f;
}

using test::parsed_nal;

// Writes the unit (sizes measured), reads it back, writes the copy: same bytes; `stats` gets
// the first Writer's events.
SampleStreamV3cUnit round_trip_unit(V3cUnit u, StatsSink* stats = nullptr) {
  test::UnitRoundTrip how;
  how.write_sink = stats;
  return test::round_trip_unit(std::move(u), how);
}

TEST(AtlasRoundTrip, VdmcParameterSetsAndATileHeader) {
  V3cUnit u;
  u.header.vuh_unit_type = V3C_AD;
  u.header.vuh_atlas_id = 9;
  u.nal_stream.header.ssnh_unit_size_precision_bytes_minus1 = 1;
  u.nal_stream.nal_units.push_back(parsed_nal(36, vdmc_asps()));
  u.nal_stream.nal_units.push_back(parsed_nal(37, vdmc_afps()));
  AtlasTileLayer tile;
  auto& h = tile.header;
  h.ath_atlas_frame_parameter_set_id = 63;
  h.ath_id = 33;  // the attribute tiles make ath_id 6 bits long
  h.ath_type = SKIP_TILE;
  h.ath_atlas_output_flag = true;
  h.ath_atlas_frm_order_cnt_lsb = 65535;
  h.ath_ref_atlas_frame_list_asps_flag = true;
  h.ath_ref_atlas_frame_list_idx = 0;  // list 0 has one long-term entry
  h.ath_additional_afoc_lsb_present_flag = {1};
  h.ath_additional_afoc_lsb_val = {31};
  tile.data.atdu_patch_mode = {};
  u.nal_stream.nal_units.push_back(parsed_nal(17, tile));  // BLA_W_RADL
  u.nal_stream.nal_units.push_back(parsed_nal(38, AccessUnitDelimiter{7}));
  u.nal_stream.nal_units.push_back(parsed_nal(42, FillerData{5}));
  u.nal_stream.nal_units.push_back(parsed_nal(41, EmptyRbsp{}));
  const auto back = round_trip_unit(u);
  ASSERT_EQ(back.unit.nal_stream.nal_units.size(), 6u);
  const auto& a = std::get<AtlasSequenceParameterSet>(back.unit.nal_stream.nal_units[0].structure);
  EXPECT_EQ(a.vdmc.asve_projection_texcoord_upscale_factor_minus1, (uint64_t{1} << 40) - 1);
  EXPECT_EQ(a.vdmc.quantization.vqp_bit_depth_offset, -3);
  const auto& f = std::get<AtlasFrameParameterSet>(back.unit.nal_stream.nal_units[1].structure);
  EXPECT_EQ(f.vdmc.afmi_submesh_id[63], 255u);
  EXPECT_EQ(f.tiles.tile_id[1], 31u);
  const auto& t = std::get<AtlasTileLayer>(back.unit.nal_stream.nal_units[2].structure);
  EXPECT_EQ(t.header.ath_id, 33u);
  EXPECT_EQ(t.header.ath_additional_afoc_lsb_val[0], 31u);
  EXPECT_EQ(std::get<FillerData>(back.unit.nal_stream.nal_units[4].structure).ff_bytes, 5u);
}

TEST(AtlasRoundTrip, EmulationPreventionIsRemovedAndReported) {
  V3cUnit u;
  u.header.vuh_unit_type = V3C_AD;
  AtlasSequenceParameterSet a;  // mostly zero bits: zero bytes in the RBSP
  a.asps_frame_width = 1;
  a.asps_log2_max_atlas_frame_order_cnt_lsb_minus4 = 0;
  a.asps_num_ref_atlas_frame_lists_in_asps = 0;
  a.asps_max_dec_atlas_frame_buffering_minus1 = (1u << 30);  // 30 zeros in its code
  u.nal_stream.nal_units.push_back(parsed_nal(36, a));
  StatsSink stats;
  const auto back = round_trip_unit(u, &stats);
  ASSERT_TRUE(stats.elements().count("nal_units.emulation_prevention_three_byte"));
  EXPECT_GE(stats.elements().at("nal_units.emulation_prevention_three_byte").count, 1u);
  EXPECT_EQ(std::get<AtlasSequenceParameterSet>(back.unit.nal_stream.nal_units[0].structure)
                .asps_max_dec_atlas_frame_buffering_minus1,
            1u << 30);
}

TEST(AtlasRoundTrip, TileOfAMissingFrameParameterSetIsAnError) {
  V3cUnit u;
  u.header.vuh_unit_type = V3C_AD;
  u.nal_stream.nal_units.push_back(parsed_nal(36, AtlasSequenceParameterSet{}));
  AtlasTileLayer tile;
  tile.header.ath_atlas_frame_parameter_set_id = 5;
  u.nal_stream.nal_units.push_back(parsed_nal(1, tile));
  BitWriter bw;
  Writer w(&bw);
  ParameterSetStore sets;
  EXPECT_TRUE(atlas_rbsp(w, u.nal_stream.nal_units[0].structure, 36, sets[0].atlas).ok());
  receive_parameter_set(sets[0].atlas, u.nal_stream.nal_units[0].structure);
  const Status st = atlas_rbsp(w, u.nal_stream.nal_units[1].structure, 1, sets[0].atlas);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("names no atlas frame parameter set"), std::string::npos);
}

// A NAL sample stream of 1-byte sizes: an AFPS naming the missing ASPS 0 (it fails), then the same
// AFPS again (it fails alike, read at the next size field), then a size field of 255 bytes with
// 2 left. The first failure is the stream's; the later two are nal-unit-failed diagnostics.
TEST(AtlasRoundTrip, NalUnitsAfterAFailedOneAreRead) {
  // nal_unit_header of NAL_AFPS (37): 0 100101 000000 001; RBSP: afps_atlas_frame_parameter_set_id
  // ue(v) '1', afps_atlas_sequence_parameter_set_id ue(v) '1', then bits that are never reached.
  const std::vector<uint8_t> bytes = {0x00,                    // ssnh: 1-byte ssnu_nal_unit_size
                                      0x03, 0x4a, 0x01, 0xc0,  // NAL unit 0
                                      0x03, 0x4a, 0x01, 0xc0,  // NAL unit 1
                                      0xff, 0x4a, 0x01};       // NAL unit 2: 255 bytes announced
  DiagnosticCollector diags;
  BitReader bits(bytes);
  PositionMap map;
  Reader r(bits, map, &diags);
  NalSampleStream stream;
  ParameterSetStore sets;
  const Status st = nal_sub_bitstream(r, stream, V3C_AD, Depth::full, &sets[0]);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("names no atlas sequence parameter set"), std::string::npos)
      << st.describe();
  EXPECT_EQ(st.error().bit, 8u * 4 + 2);  // after the two ue(v) of NAL unit 0
  ASSERT_EQ(stream.nal_units.size(), 3u);
  EXPECT_FALSE(stream.nal_units[0].status.ok());
  EXPECT_FALSE(stream.nal_units[1].status.ok());
  // Each missing ASPS is a missing-parameter-set diagnostic where its AFPS fails, too.
  const auto& kept = diags.kept();
  ASSERT_EQ(kept.size(), 4u);
  EXPECT_EQ(kept[0].code, "missing-parameter-set");
  EXPECT_EQ(kept[0].bit, 8u * 4 + 2);
  EXPECT_EQ(kept[0].path, "nal_units[0].atlas_frame_parameter_set_rbsp");
  for (const size_t k : {size_t{1}, size_t{2}}) {
    EXPECT_EQ(kept[k].bit, 8u * 8 + 2);  // the same place in NAL unit 1
    EXPECT_EQ(kept[k].path, "nal_units[1].atlas_frame_parameter_set_rbsp");
  }
  EXPECT_EQ(kept[1].code, "missing-parameter-set");
  EXPECT_EQ(kept[2].code, "nal-unit-failed");
  EXPECT_EQ(kept[3].code, "nal-unit-failed");
  EXPECT_NE(kept[3].message.find("runs past the end"), std::string::npos) << kept[3].message;
}

}  // namespace
}  // namespace v3c
