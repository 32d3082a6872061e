// Parse results against ../shared/streams/MANIFEST.md: unit order and sizes, the VPS fields of
// the V-PCC streams, the NAL units of their atlas sub-bitstreams.
#include <gtest/gtest.h>

#include <map>

#include "support/streams.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c {
namespace {

struct Parsed {
  SampleStreamV3cHeader header;
  std::vector<SampleStreamV3cUnit> units;
  std::vector<uint64_t> offsets;
};

Parsed parse_all(const std::vector<uint8_t>& data) {
  Parsed p;
  StreamParser parser(data, ParseOptions{Depth::full});
  EXPECT_TRUE(parser.read_header().ok());
  p.header = parser.header();
  SampleStreamV3cUnit u;
  Status st;
  while (parser.next(u, st)) {
    EXPECT_TRUE(st.ok() && u.payload_status.ok());
    p.units.push_back(u);
    p.offsets.push_back(parser.unit_offset());
  }
  return p;
}

std::vector<std::pair<uint8_t, uint64_t>> types_and_sizes(const Parsed& p) {
  std::vector<std::pair<uint8_t, uint64_t>> out;
  for (const auto& u : p.units) out.emplace_back(u.unit.header.vuh_unit_type, u.ssvu_v3c_unit_size);
  return out;
}

TEST(Manifest, VpccStreamsHaveTheDocumentedStructure) {
  V3C_REQUIRE_STREAMS();
  const std::map<std::string, size_t> frames{{"bunny_vox9_AI_2f.vpcc", 2},
                                             {"bunny_vox9_RA_4f.vpcc", 4}};
  for (const auto& [name, frame_count] : frames) {
    SCOPED_TRACE(name);
    const auto data = test::read_file(test::streams_dir() / "vpcc" / name);
    ASSERT_FALSE(data.empty());
    EXPECT_EQ(data[0], 0x80);
    const Parsed p = parse_all(data);
    EXPECT_EQ(p.header.ssvh_unit_size_precision_bytes_minus1, 4);
    ASSERT_EQ(p.units.size(), 5u);
    const std::vector<uint8_t> order{V3C_VPS, V3C_AD, V3C_OVD, V3C_GVD, V3C_AVD};
    uint64_t offset = 1;
    for (size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(p.units[i].unit.header.vuh_unit_type, order[i]);
      EXPECT_EQ(p.offsets[i], offset + 5);  // behind the 5-byte size field
      offset += 5 + p.units[i].ssvu_v3c_unit_size;
    }
    EXPECT_EQ(offset, data.size());
    EXPECT_EQ(p.units[0].ssvu_v3c_unit_size, 33u);

    const auto& vps = p.units[0].unit.vps;
    EXPECT_FALSE(vps.ptl.ptl_tier_flag);
    EXPECT_EQ(vps.ptl.ptl_profile_codec_group_idc, 1);
    EXPECT_EQ(vps.ptl.ptl_profile_toolset_idc, 1);
    EXPECT_EQ(vps.ptl.ptl_profile_reconstruction_idc, 1);
    EXPECT_EQ(vps.ptl.ptl_max_decodes_idc, 15);
    EXPECT_EQ(vps.ptl.ptl_level_idc, 30);
    ASSERT_EQ(vps.atlases.size(), 1u);
    EXPECT_EQ(vps.atlases[0].vps_map_count_minus1, 1);
    EXPECT_FALSE(vps.atlases[0].vps_multiple_map_streams_present_flag);
    EXPECT_TRUE(vps.atlases[0].vps_occupancy_video_present_flag);
    EXPECT_TRUE(vps.atlases[0].vps_geometry_video_present_flag);
    EXPECT_TRUE(vps.atlases[0].vps_attribute_video_present_flag);

    // AD payload: header 0x20 (2-byte sizes); ASPS, AFPS, one IDR_N_LP a frame, EOB.
    const auto& ad = p.units[1].unit.nal_stream;
    EXPECT_EQ(ad.header.ssnh_unit_size_precision_bytes_minus1, 1);
    std::vector<uint8_t> nal_types;
    for (const auto& n : ad.nal_units) nal_types.push_back(n.header.nal_unit_type);
    std::vector<uint8_t> expected{36, 37};
    expected.insert(expected.end(), frame_count, 23);
    expected.push_back(41);
    EXPECT_EQ(nal_types, expected);

    // Video payloads: HEVC NAL units behind 4-byte lengths, tiling the unit exactly.
    for (size_t i = 2; i < 5; ++i) {
      const auto& video = p.units[i].unit.video;
      EXPECT_EQ(video.codec, VideoCodec::hevc);
      uint64_t bytes = 4;
      for (const auto& n : video.nal_units) bytes += 4 + n.nal_unit_length;
      EXPECT_EQ(bytes, p.units[i].ssvu_v3c_unit_size);
      ASSERT_GE(video.nal_units.size(), 3u);
      EXPECT_EQ(video.nal_units[0].header.nal_unit_type, 32);  // VPS_NUT first
    }
  }
}

TEST(Manifest, VdmcStreamsHaveTheDocumentedUnits) {
  V3C_REQUIRE_STREAMS();
  // The "V3C units (payload bytes)" column of the MANIFEST table.
  const std::map<std::string, std::vector<std::pair<uint8_t, uint64_t>>> table{
      {"s1_ai_gvd", {{0, 44}, {1, 224}, {7, 4329}, {3, 4094}, {4, 45647}}},
      {"s2_ai_acd", {{0, 41}, {1, 141}, {7, 4329}, {8, 3894}, {4, 45530}}},
      {"s3_ld_inter_gvd", {{0, 44}, {1, 302}, {7, 5546}, {3, 6931}, {4, 77630}}},
      {"s4_ai_lossless", {{0, 38}, {1, 52}, {7, 34065}, {4, 797496}}},
      {"s5_ld_inter_acd", {{0, 41}, {1, 124}, {7, 4024}, {8, 4995}, {4, 60399}}},
      {"s6_ai_3submesh_2tiles", {{0, 44}, {1, 465}, {7, 6501}, {3, 7163}, {4, 38455}}},
      {"s7_ai_draco_basemesh", {{0, 44}, {1, 180}, {7, 3970}, {3, 3111}, {4, 34083}}},
      {"s8_ai_packed_video", {{0, 75}, {1, 180}, {7, 3258}, {5, 37489}}},
      {"s9_ai_lod_patches", {{0, 44}, {1, 196}, {7, 3258}, {3, 3104}, {4, 34083}}},
      {"s10_ai_disp3d_444", {{0, 44}, {1, 259}, {7, 3258}, {3, 3134}, {4, 34152}}},
      {"s11_ra_inter_gvd", {{0, 44}, {1, 444}, {7, 6204}, {3, 8192}, {4, 75924}}},
      {"s12_ai_lodquant_adaptive", {{0, 44}, {1, 180}, {7, 3258}, {3, 8304}, {4, 34186}}},
      {"s13_ai_geometry_only", {{0, 35}, {1, 175}, {7, 3258}, {3, 3105}}},
  };
  for (const auto& [name, units] : table) {
    SCOPED_TRACE(name);
    const auto data = test::read_file(test::streams_dir() / "vdmc" / name / (name + ".vdmc"));
    ASSERT_FALSE(data.empty());
    const Parsed p = parse_all(data);
    EXPECT_EQ(types_and_sizes(p), units);
    // Every V-DMC stream here uses a V-DMC toolset and the typed V-DMC VPS extension.
    const auto& vps = p.units[0].unit.vps;
    EXPECT_TRUE(names::is_vdmc_toolset(vps.ptl.ptl_profile_toolset_idc));
    EXPECT_TRUE(vps.typed_extensions);
    EXPECT_NE(vps.find_extension(VPS_EXT_VDMC), nullptr);
    EXPECT_EQ(vps.find_extension(VPS_EXT_PACKED) != nullptr, name == "s8_ai_packed_video");
    const auto& vdmc = vps.find_extension(VPS_EXT_VDMC)->vdmc.atlases.at(0);
    // s2 and s5 carry arithmetic-coded displacements (an ADD unit), the others do not.
    EXPECT_EQ(vdmc.vps_ext_ac_displacement_present_flag,
              name == "s2_ai_acd" || name == "s5_ld_inter_acd");
  }
}

}  // namespace
}  // namespace v3c
