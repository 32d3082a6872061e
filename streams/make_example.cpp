// Writes a small V-DMC-flavoured V3C sample stream with the project's Writer: a VPS with the
// V-DMC extension, an atlas sub-bitstream, a base-mesh sub-bitstream and an attribute video
// unit carrying a real HEVC stream (given as an Annex-B file).
//
//   v3c_make_example TEXTURE.h265 OUT.v3c
#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "v3c/parser/stream_writer.hpp"

namespace v3c {
namespace {

std::vector<uint8_t> read_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Splits an Annex-B byte stream into NAL units (start codes and trailing zero bytes removed).
std::vector<std::vector<uint8_t>> split_annex_b(const std::vector<uint8_t>& b) {
  std::vector<std::vector<uint8_t>> nals;
  size_t i = 0;
  auto at_start_code = [&](size_t k) {
    return k + 2 < b.size() && b[k] == 0 && b[k + 1] == 0 && b[k + 2] == 1;
  };
  while (i < b.size() && !at_start_code(i)) ++i;
  while (i < b.size()) {
    i += 3;
    size_t end = i;
    while (end < b.size() && !at_start_code(end)) ++end;
    size_t last = end;
    while (last > i && b[last - 1] == 0) --last;  // trailing_zero_8bits, or the 4-byte code's 00
    nals.emplace_back(b.begin() + static_cast<long>(i), b.begin() + static_cast<long>(last));
    i = end;
  }
  return nals;
}

V3cParameterSet example_vps() {
  V3cParameterSet vps;
  vps.ptl.ptl_profile_codec_group_idc = 1;  // HEVC Main10
  vps.ptl.ptl_profile_toolset_idc = 129;    // V-DMC
  vps.ptl.ptl_profile_reconstruction_idc = 3;
  vps.ptl.ptl_attribute_level_idc = 30;
  vps.ptl.ptl_max_decodes_idc = 15;
  vps.ptl.ptl_level_idc = 30;
  vps.atlases.resize(1);
  VpsAtlas& a = vps.atlases[0];
  a.vps_frame_width = 64;
  a.vps_frame_height = 64;
  a.vps_map_absolute_coding_enabled_flag = {1};
  a.vps_map_predictor_index_diff = {0};
  a.vps_attribute_video_present_flag = true;
  a.attribute.ai_attribute_count = 1;
  a.attribute.attributes.resize(1);
  a.attribute.attributes[0].ai_attribute_codec_id = 1;
  a.attribute.attributes[0].ai_attribute_dimension_minus1 = 2;
  a.attribute.attributes[0].ai_attribute_dimension_partitions_minus1 = 0;
  a.attribute.attributes[0].ai_attribute_partition_channels_minus1 = {2};
  a.attribute.attributes[0].ai_attribute_2d_bit_depth_minus1 = 7;
  vps.vps_extension_present_flag = true;
  vps.extensions.resize(1);
  VpsExtension& e = vps.extensions[0];
  e.vps_extension_type = VPS_EXT_VDMC;
  e.vdmc.atlases.resize(1);
  VdmcAtlasExtension& x = e.vdmc.atlases[0];
  x.vps_ext_mesh_geo_3d_bit_depth_minus1 = 9;
  x.vps_ext_mesh_data_attribute_count = 1;
  x.mesh_attributes.resize(1);
  x.mesh_attributes[0].vps_ext_mesh_attribute_bit_depth_minus1 = 11;
  x.mesh_attributes[0].vps_ext_mesh_attribute_type = 5;  // TEXCOORD
  x.vps_ext_consistent_attribute_frame_flag = true;
  x.vps_ext_attribute_frame_width = {64};
  x.vps_ext_attribute_frame_height = {64};
  return vps;
}

NalUnit nal(uint8_t type, std::vector<uint8_t> rbsp) {
  NalUnit n;
  n.header.nal_unit_type = type;
  n.payload = Bytes(std::move(rbsp));
  return n;
}

Status write_example(const char* texture_path, std::FILE* out) {
  const auto annex_b = read_file(texture_path);
  if (annex_b.empty()) return Status(Error{fmt::format("cannot read {}", texture_path), "", 0});

  std::vector<SampleStreamV3cUnit> units(4);
  units[0].unit.header.vuh_unit_type = V3C_VPS;
  units[0].unit.vps = example_vps();

  // Atlas: an access unit delimiter (aframe_type 0, then rbsp_trailing_bits) and the end of
  // the sub-bitstream. Their parameter sets come with the atlas syntax.
  units[1].unit.header.vuh_unit_type = V3C_AD;
  units[1].unit.nal_stream.nal_units = {nal(38, {0x10}), nal(41, {})};
  units[2].unit.header.vuh_unit_type = V3C_BMD;
  units[2].unit.nal_stream.nal_units = {nal(32, {0x10}), nal(34, {})};

  units[3].unit.header.vuh_unit_type = V3C_AVD;
  units[3].unit.video.codec = VideoCodec::hevc;
  for (const auto& bytes : split_annex_b(annex_b)) {
    if (bytes.size() < 2) return Status(Error{"an empty NAL unit in the texture stream", "", 0});
    BitReader br(std::span<const uint8_t>(bytes.data(), 2));
    PositionMap map;
    Reader r(br, map);
    VideoNalUnit n;
    TRY(video_nal_unit_header(r, n.header, VideoCodec::hevc));
    n.payload = Bytes(std::vector<uint8_t>(bytes.begin() + 2, bytes.end()));
    units[3].unit.video.nal_units.push_back(std::move(n));
  }

  SampleStreamV3cHeader header;
  header.ssvh_unit_size_precision_bytes_minus1 = 1;  // 2-byte unit sizes
  StreamWriter writer(out);
  TRY(writer.write_header(header));
  for (auto& u : units) {
    TRY(finalize_sizes(u));
    TRY(writer.write_unit(u));
  }
  return {};
}

}  // namespace
}  // namespace v3c

int main(int argc, char** argv) {
  if (argc != 3) {
    fmt::print(stderr, "usage: v3c_make_example TEXTURE.h265 OUT.v3c\n");
    return 1;
  }
  std::FILE* out = std::fopen(argv[2], "wb");
  if (!out) {
    fmt::print(stderr, "v3c_make_example: cannot write {}\n", argv[2]);
    return 2;
  }
  const v3c::Status st = v3c::write_example(argv[1], out);
  const bool closed = std::fclose(out) == 0;
  if (!st.ok()) {
    fmt::print(stderr, "v3c_make_example: {}\n", st.describe());
    return 3;
  }
  return closed ? 0 : 2;
}
