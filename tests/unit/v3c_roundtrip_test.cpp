// Hand-built V3C structures through Writer, Reader and Writer again: the same bits, edge values
// of every field included, and the Measurer agrees with the Writer.
#include <gtest/gtest.h>

#include "support/round_trip.hpp"

#include <deque>

#include "v3c/parser/stream_writer.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c {
namespace {

using test::keep;
using test::round_trip;
using test::write;

SampleStreamV3cUnit unit_of(const V3cUnit& u) {
  SampleStreamV3cUnit s;
  s.unit = u;
  EXPECT_TRUE(finalize_sizes(s).ok());
  return s;
}

auto unit_desc(const SampleStreamV3cHeader& h, const UnitContext& ctx) {
  return [&h, &ctx](auto& v, auto& s) { return sample_stream_v3c_unit(v, s, h, ctx); };
}

TEST(V3cRoundTrip, UnitHeaderOfEveryTypeWithEdgeValues) {
  for (uint8_t type = 0; type < 32; ++type) {
    V3cUnitHeader h;
    h.vuh_unit_type = type;
    if (has_parameter_set_id(type)) h.vuh_v3c_parameter_set_id = 15;
    if (has_atlas_id(type)) h.vuh_atlas_id = 63;
    if (type == V3C_AVD) {
      h.vuh_attribute_index = 127;
      h.vuh_attribute_partition_index = 31;
    }
    if (type == V3C_AVD || type == V3C_GVD) {
      h.vuh_map_index = 15;
      h.vuh_auxiliary_video_flag = true;
    }
    const auto bytes = write(h, [](auto& v, auto& s) { return v3c_unit_header(v, s); });
    EXPECT_EQ(bytes.size(), 4u) << "unit type " << int{type};
    const auto back = round_trip(h, [](auto& v, auto& s) { return v3c_unit_header(v, s); });
    EXPECT_EQ(back, h);
  }
}

TEST(V3cRoundTrip, ReservedHeaderBitsAreKept) {
  V3cUnitHeader h;
  h.vuh_unit_type = V3C_AD;
  h.vuh_reserved_zero_bits = 0x1ffff;
  const auto bytes = write(h, [](auto& v, auto& s) { return v3c_unit_header(v, s); });
  BitReader br(bytes);
  PositionMap map;
  DiagnosticCollector diags;
  Reader r(br, map, &diags);
  V3cUnitHeader back;
  ASSERT_TRUE(v3c_unit_header(r, back).ok());
  EXPECT_EQ(back.vuh_reserved_zero_bits, 0x1ffffu);
  EXPECT_EQ(diags.count(Severity::warning), 1u);
}

V3cParameterSet rich_vps() {
  V3cParameterSet vps;
  auto& p = vps.ptl;
  p.ptl_tier_flag = true;
  p.ptl_profile_codec_group_idc = 127;
  p.ptl_profile_toolset_idc = 1;
  p.ptl_profile_reconstruction_idc = 255;
  p.ptl_max_decodes_idc = 15;
  p.ptl_level_idc = 255;
  p.ptl_num_sub_profiles = 2;
  p.ptl_extended_sub_profile_flag = true;
  p.ptl_sub_profile_idc = {0, ~uint64_t{0}};
  p.ptl_toolset_constraints_present_flag = true;
  p.ptci.ptc_max_map_count_minus1 = 15;
  p.ptci.ptc_attribute_max_dimension_minus1 = 63;
  p.ptci.ptc_num_reserved_constraint_bytes = 3;
  p.ptci.ptc_reserved_constraint_byte = {0, 0x55, 0xff};
  vps.vps_v3c_parameter_set_id = 15;
  vps.vps_atlas_count_minus1 = 1;
  vps.atlases.resize(2);
  auto& a0 = vps.atlases[0];
  a0.vps_atlas_id = 0;
  a0.vps_frame_width = 0xFFFFFFFEu;  // the largest ue(v)
  a0.vps_frame_height = 1;
  a0.vps_map_count_minus1 = 3;
  a0.vps_multiple_map_streams_present_flag = true;
  a0.vps_map_absolute_coding_enabled_flag = {1, 0, 1, 0};
  a0.vps_map_predictor_index_diff = {0, 7, 0, 0};
  a0.vps_auxiliary_video_present_flag = true;
  a0.vps_occupancy_video_present_flag = true;
  a0.vps_geometry_video_present_flag = true;
  a0.vps_attribute_video_present_flag = true;
  a0.occupancy = {255, 255, 31, true};
  a0.geometry = {255, 31, true, 31, 255};
  a0.attribute.ai_attribute_count = 2;
  a0.attribute.attributes.resize(2);
  auto& t = a0.attribute.attributes[0];
  t.ai_attribute_type_id = 15;
  t.ai_attribute_codec_id = 255;
  t.ai_auxiliary_attribute_codec_id = 255;
  t.ai_attribute_map_absolute_coding_persistence_flag = false;
  t.ai_attribute_dimension_minus1 = 5;             // 6 channels
  t.ai_attribute_dimension_partitions_minus1 = 2;  // in 3 partitions: 3 + 2 + 1
  t.ai_attribute_partition_channels_minus1 = {2, 1, 0};
  t.ai_attribute_2d_bit_depth_minus1 = 31;
  t.ai_attribute_msb_align_flag = true;
  auto& t2 = a0.attribute.attributes[1];
  t2.ai_attribute_dimension_minus1 = 2;  // 3 channels in 3 partitions: each inferred as 1
  t2.ai_attribute_dimension_partitions_minus1 = 2;
  t2.ai_attribute_partition_channels_minus1 = {0, 0, 0};
  auto& a1 = vps.atlases[1];
  a1.vps_atlas_id = 63;
  a1.vps_map_absolute_coding_enabled_flag = {1};
  a1.vps_map_predictor_index_diff = {0};
  return vps;
}

TEST(V3cRoundTrip, ParameterSetWithEveryBranch) {
  V3cUnit u;
  u.header.vuh_unit_type = V3C_VPS;
  u.vps = rich_vps();
  const auto s = unit_of(u);
  SampleStreamV3cHeader h;
  h.ssvh_unit_size_precision_bytes_minus1 = 7;
  UnitContext ctx;
  const auto back = round_trip(s, unit_desc(h, ctx));
  const auto& b = back.unit.vps;
  EXPECT_EQ(b.atlases[0].vps_frame_width, 0xFFFFFFFEu);
  EXPECT_EQ(b.atlases[0].vps_map_predictor_index_diff[1], 7u);
  EXPECT_EQ(b.atlases[0].attribute.attributes[0].ai_attribute_partition_channels_minus1,
            (std::vector<uint32_t>{2, 1, 0}));
  EXPECT_EQ(b.atlases[1].vps_atlas_id, 63);
  EXPECT_EQ(b.ptl.ptl_sub_profile_idc[1], ~uint64_t{0});
}

TEST(V3cRoundTrip, VdmcParameterSetWithTypedExtensions) {
  V3cUnit u;
  u.header.vuh_unit_type = V3C_VPS;
  auto& vps = u.vps;
  vps.ptl.ptl_profile_toolset_idc = 129;
  vps.ptl.ptl_attribute_tier_flag = true;
  vps.ptl.ptl_attribute_level_idc = 90;
  vps.ptl.ptl_toolset_constraints_present_flag = true;
  vps.ptl.ptci.ptc_num_reserved_constraint_bytes = 2;
  vps.ptl.ptci.ptc_no_subdivision_flag = true;
  vps.ptl.ptci.ptc_no_packed_video_flag = true;
  vps.ptl.ptci.ptc_reserved_constraint_byte = {0x80};
  vps.atlases.resize(1);
  vps.atlases[0].vps_atlas_id = 5;
  vps.atlases[0].vps_frame_width = 256;
  vps.atlases[0].vps_frame_height = 128;
  vps.atlases[0].vps_map_absolute_coding_enabled_flag = {1};
  vps.atlases[0].vps_map_predictor_index_diff = {0};
  vps.vps_extension_present_flag = true;
  vps.extensions.resize(3);
  auto& packed = vps.extensions[0];
  packed.vps_extension_type = VPS_EXT_PACKED;
  packed.packed.vps_packed_video_present_flag = {true};
  packed.packed.packing.resize(1);
  auto& pi = packed.packed.packing[0];
  pi.pin_codec_id = 1;
  pi.pin_occupancy_present_flag = true;
  pi.pin_geometry_present_flag = true;
  pi.pin_attribute_present_flag = true;
  pi.pin_attribute_count = 2;
  pi.attributes.resize(2);
  pi.attributes[0].pin_attribute_partition_channels_minus1 = {0};
  pi.attributes[1].pin_attribute_dimension_minus1 = 2;
  pi.attributes[1].pin_attribute_dimension_partitions_minus1 = 1;
  pi.attributes[1].pin_attribute_partition_channels_minus1 = {1, 0};
  pi.pin_regions_count_minus1 = 2;
  pi.regions.resize(3);
  pi.regions[0].pin_region_type_id_minus2 = 2;  // AVD
  pi.regions[0].pin_region_attr_index = 1;      // a 3-channel attribute: partition index coded
  pi.regions[0].pin_region_attr_partition_index = 31;
  pi.regions[0].pin_region_width_minus1 = 65535;
  pi.regions[1].pin_region_type_id_minus2 = 1;  // GVD
  pi.regions[1].pin_region_map_index = 15;
  pi.regions[2].pin_region_type_id_minus2 = 0;  // OVD
  pi.regions[2].pin_region_rotation_flag = true;
  auto& vdmc = vps.extensions[1];
  vdmc.vps_extension_type = VPS_EXT_VDMC;
  vdmc.vdmc.atlases.resize(1);
  auto& va = vdmc.vdmc.atlases[0];
  va.vps_ext_mesh_data_substream_codec_id = 255;
  va.vps_ext_mesh_geo_3d_bit_depth_minus1 = 31;
  va.vps_ext_mesh_data_attribute_count = 2;
  va.mesh_attributes.resize(2);
  va.mesh_attributes[1].vps_ext_mesh_attribute_type = 15;
  va.vps_ext_ac_displacement_present_flag = true;
  va.displacement.di_1d_displacement_flag = true;
  va.vps_ext_consistent_attribute_frame_flag = false;  // one size per packed attribute: 2
  va.vps_ext_attribute_frame_width = {1024, 0};
  va.vps_ext_attribute_frame_height = {2048, 1};
  auto& other = vps.extensions[2];
  other.vps_extension_type = VPS_EXT_MIV;
  other.vps_extension_data_byte = Bytes(std::vector<uint8_t>{1, 2, 3, 0});
  const auto s = unit_of(u);
  EXPECT_EQ(s.unit.vps.vps_extension_count, 3);
  SampleStreamV3cHeader h;
  UnitContext ctx;
  const auto back = round_trip(s, unit_desc(h, ctx));
  const auto& b = back.unit.vps;
  EXPECT_TRUE(b.typed_extensions);
  ASSERT_EQ(b.extensions.size(), 3u);
  EXPECT_EQ(b.extensions[0].packed.packing[0].regions[0].pin_region_attr_partition_index, 31);
  EXPECT_EQ(b.extensions[1].vdmc.atlases[0].vps_ext_attribute_frame_height[0], 2048u);
  EXPECT_EQ(b.extensions[2].vps_extension_data_byte.size(), 4u);
  EXPECT_TRUE(b.ptl.ptci.ptc_no_packed_video_flag);
}

TEST(V3cRoundTrip, FirstEditionExtensionBytes) {
  V3cUnit u;
  u.header.vuh_unit_type = V3C_VPS;
  u.vps = rich_vps();
  u.vps.vps_extension_present_flag = true;
  u.vps.typed_extensions = false;
  u.vps.vps_extension_count = 0x80;  // vps_extension_8bits
  u.vps.vps_extension_length_minus1 = 3;
  u.vps.vps_extension_data_byte = Bytes(std::vector<uint8_t>{0xde, 0xad, 0xbe, 0xef});
  const auto s = unit_of(u);
  SampleStreamV3cHeader h;
  h.ssvh_unit_size_precision_bytes_minus1 = 2;
  UnitContext ctx;
  const auto back = round_trip(s, unit_desc(h, ctx));
  EXPECT_FALSE(back.unit.vps.typed_extensions);
  EXPECT_EQ(back.unit.vps.vps_extension_data_byte, u.vps.vps_extension_data_byte);
}

TEST(V3cRoundTrip, NalSampleStreamsOfEverySubBitstream) {
  for (uint8_t type : {V3C_AD, V3C_CAD, V3C_BMD, V3C_ADD}) {
    V3cUnit u;
    u.header.vuh_unit_type = type;
    u.nal_stream.header.ssnh_unit_size_precision_bytes_minus1 = 3;
    for (uint8_t nut : {uint8_t{0}, uint8_t{36}, uint8_t{63}}) {
      NalUnit n;
      n.header.nal_unit_type = nut;
      n.header.nal_layer_id = 63;
      n.header.nal_temporal_id_plus1 = 7;
      n.payload = Bytes(std::vector<uint8_t>(nut, 0xA5));
      u.nal_stream.nal_units.push_back(n);
    }
    const auto s = unit_of(u);
    SampleStreamV3cHeader h;
    h.ssvh_unit_size_precision_bytes_minus1 = 3;
    UnitContext ctx;
    const auto back = round_trip(s, unit_desc(h, ctx));
    ASSERT_EQ(back.unit.nal_stream.nal_units.size(), 3u);
    EXPECT_EQ(back.unit.nal_stream.nal_units[2].payload.size(), 63u);
  }
}

TEST(V3cRoundTrip, VideoUnitsOfEachCodec) {
  for (uint8_t group : {uint8_t{0}, uint8_t{1}, uint8_t{3}}) {
    V3cParameterSet vps;
    vps.ptl.ptl_profile_codec_group_idc = group;
    V3cUnit u;
    u.header.vuh_unit_type = V3C_GVD;
    u.video.codec = video_codec_of(&vps);
    for (uint8_t nut : {uint8_t{1}, uint8_t{19}, uint8_t{31}}) {
      VideoNalUnit n;
      n.header.nal_unit_type = nut;
      n.header.nuh_temporal_id_plus1 = 1;
      n.payload = Bytes(std::vector<uint8_t>(nut, 0x5A));
      u.video.nal_units.push_back(n);
    }
    const auto s = unit_of(u);
    SampleStreamV3cHeader h;
    UnitContext ctx;
    ctx.vps_by_id = [&](unsigned) { return &vps; };
    const auto back = round_trip(s, unit_desc(h, ctx));
    EXPECT_EQ(back.unit.video.codec, u.video.codec);
    EXPECT_EQ(back.unit.video.nal_units[1].header.nal_unit_type, 19);
  }
}

TEST(V3cRoundTrip, OpaquePayloadOfAReservedUnitType) {
  V3cUnit u;
  u.header.vuh_unit_type = 31;
  u.opaque_payload = true;
  u.payload = Bytes(std::vector<uint8_t>{9, 8, 7});
  const auto s = unit_of(u);
  EXPECT_EQ(s.ssvu_v3c_unit_size, 7u);
  SampleStreamV3cHeader h;
  UnitContext ctx;
  const auto bytes = write(s, unit_desc(h, ctx));
  BitReader br(bytes);
  PositionMap map;
  DiagnosticCollector diags;
  Reader r(br, map, &diags);
  SampleStreamV3cUnit back;
  ASSERT_TRUE(sample_stream_v3c_unit(r, back, h, ctx).ok());
  EXPECT_TRUE(back.unit.opaque_payload);
  EXPECT_EQ(back.unit.payload, u.payload);
  ASSERT_EQ(diags.count(Severity::error), 1u);
  EXPECT_EQ(diags.kept()[0].code, "reserved-unit-type");
}

}  // namespace
}  // namespace v3c
