// Our Reader against the reference decoder of the V-DMC test model v14, on the 13 streams of
// ../shared/streams/vdmc/: each stream is parsed (depth full) and its element events compared
// with the model's traces:
//   a) the sample-stream level (<name>_v3c_dec_bitstream.txt): the precision field, the reserved
//      bits, every unit's size field and the unit count and types;
//   b) every v3c_unit_header against the v3cUnitHeader block of the HLS trace;
//   c) every VPS, extensions and alignment bits included, against its v3cParameterSet block;
//   d) every V3C_AD, V3C_BMD and V3C_ADD unit, against its v3cUnitPayload block: the
//      sample-stream NAL header, every NAL unit's size and header, and every RBSP (for the atlas:
//      ASPS, AFPS, atlas tile layers with their tile headers and every patch), trailing and
//      alignment bits included (tm_trace_<sub-bitstream>.cpp say how the model traces each).
// Values, descriptors, names (through the tables below) and end positions are compared in order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "support/streams.hpp"
#include "support/tm_trace.hpp"
#include "tm_trace_sub_bitstreams.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/v3c/names.hpp"

namespace {

namespace fs = std::filesystem;
using v3c::test::tm::compare_nal_sub_bitstream;
using v3c::test::tm::CompareOptions;
using v3c::test::tm::Comparison;
using v3c::test::tm::NameRule;
using v3c::test::tm::RecordedElement;
using v3c::test::tm::RecordedGroup;
using v3c::test::tm::RecordingSink;
using v3c::test::tm::report;
using v3c::test::tm::SubBitstreamTraceRules;
using v3c::test::tm::Trace;
using v3c::test::tm::TraceBlock;
using v3c::test::tm::TraceElement;

// The trace rules of the NAL sub-bitstream a unit type carries; nullptr for the other types.
const SubBitstreamTraceRules* sub_bitstream_rules(uint64_t unit_type) {
  switch (unit_type) {
    case v3c::V3C_AD:
      return &v3c::test::tm::atlas_trace_rules();
    case v3c::V3C_BMD:
      return &v3c::test::tm::base_mesh_trace_rules();
    case v3c::V3C_ADD:
      return &v3c::test::tm::displacement_trace_rules();
    default:
      return nullptr;
  }
}

const std::vector<std::string> kStreams = {"s1_ai_gvd",
                                           "s2_ai_acd",
                                           "s3_ld_inter_gvd",
                                           "s4_ai_lossless",
                                           "s5_ld_inter_acd",
                                           "s6_ai_3submesh_2tiles",
                                           "s7_ai_draco_basemesh",
                                           "s8_ai_packed_video",
                                           "s9_ai_lod_patches",
                                           "s10_ai_disp3d_444",
                                           "s11_ra_inter_gvd",
                                           "s12_ai_lodquant_adaptive",
                                           "s13_ai_geometry_only"};

// Trace names (by innermost trace scope) to ours (base names, alternatives separated by '|').
constexpr NameRule kSampleStreamNames[] = {
    {"sampleStreamV3CHeader", "SsvhUnitSizePrecisionBytesMinus1",
     "ssvh_unit_size_precision_bytes_minus1"},
    {"sampleStreamV3CHeader", "zero", "ssvh_reserved_zero_5bits"},
    {"sampleStreamV3CUnit", "Size", "ssvu_v3c_unit_size"},
};

constexpr NameRule kUnitHeaderNames[] = {
    {"v3cUnitHeader", "v3cUnitType", "vuh_unit_type"},
    {"v3cUnitHeader", "ActiveVpsId", "vuh_v3c_parameter_set_id"},
    {"v3cUnitHeader", "AtlasId", "vuh_atlas_id"},
    {"v3cUnitHeader", "AttributeIndex", "vuh_attribute_index"},
    {"v3cUnitHeader", "AttributePartitionIndex", "vuh_attribute_partition_index"},
    {"v3cUnitHeader", "MapIndex", "vuh_map_index"},
    {"v3cUnitHeader", "AuxiliaryVideoFlag", "vuh_auxiliary_video_flag"},
    // The descriptor comparison pins the width: u(12), u(17), u(23) or u(27).
    {"v3cUnitHeader", "zero",
     "vuh_reserved_zero_12bits|vuh_reserved_zero_17bits|vuh_reserved_zero_23bits|"
     "vuh_reserved_zero_27bits"},
};

constexpr NameRule kVpsNames[] = {
    // profile_tier_level (8.3.4.2), with the V-DMC fields in place of the 16 reserved bits.
    {"profileTierLevel", "TierFlag", "ptl_tier_flag"},
    {"profileTierLevel", "ProfileCodecGroupIdc", "ptl_profile_codec_group_idc"},
    {"profileTierLevel", "ProfileToolsetIdc", "ptl_profile_toolset_idc"},
    {"profileTierLevel", "ProfileReconstructionIdc", "ptl_profile_reconstruction_idc"},
    {"profileTierLevel", "AttributeTierFlag", "ptl_attribute_tier_flag"},
    {"profileTierLevel", "AttributeLevelIdc", "ptl_attribute_level_idc"},
    {"profileTierLevel", "ptl_reserved_zero_7bits", "ptl_reserved_zero_7bits"},
    {"profileTierLevel", "MaxDecodesIdc", "ptl_max_decodes_idc"},
    {"profileTierLevel", "ptl_reserved_0xfff_12bits", "ptl_reserved_0xfff_12bits"},
    {"profileTierLevel", "LevelIdc", "ptl_level_idc"},
    {"profileTierLevel", "NumSubProfiles", "ptl_num_sub_profiles"},
    {"profileTierLevel", "ExtendedSubProfileFlag", "ptl_extended_sub_profile_flag"},
    {"profileTierLevel", "ToolConstraintsPresentFlag", "ptl_toolset_constraints_present_flag"},
    // v3c_parameter_set (8.3.4.1)
    {"v3cParameterSet", "V3CParameterSetId", "vps_v3c_parameter_set_id"},
    {"v3cParameterSet", "zero", "vps_reserved_zero_8bits"},
    {"v3cParameterSet", "AtlasCountMinus1", "vps_atlas_count_minus1"},
    {"v3cParameterSet", "AtlasId", "vps_atlas_id"},
    {"v3cParameterSet", "FrameWidth", "vps_frame_width"},
    {"v3cParameterSet", "FrameHeight", "vps_frame_height"},
    {"v3cParameterSet", "MapCountMinus1", "vps_map_count_minus1"},
    {"v3cParameterSet", "AuxiliaryVideoPresentFlag", "vps_auxiliary_video_present_flag"},
    {"v3cParameterSet", "OccupancyVideoPresentFlag", "vps_occupancy_video_present_flag"},
    {"v3cParameterSet", "GeometryVideoPresentFlag", "vps_geometry_video_present_flag"},
    {"v3cParameterSet", "AttributeVideoPresentFlag", "vps_attribute_video_present_flag"},
    {"v3cParameterSet", "ExtensionPresentFlag", "vps_extension_present_flag"},
    {"v3cParameterSet", "ExtensionCount", "vps_extension_count"},
    {"v3cParameterSet", "ExtensionLengthMinus1", "vps_extension_length_minus1"},
    {"v3cParameterSet", "ExtensionType", "vps_extension_type"},
    {"v3cParameterSet", "ExtensionLength", "vps_extension_length"},
    // geometry_information (8.3.4.4)
    {"geometryInformation", "GeometryCodecId", "gi_geometry_codec_id"},
    {"geometryInformation", "Geometry2dBitdepthMinus1", "gi_geometry_2d_bit_depth_minus1"},
    {"geometryInformation", "GeometryMSBAlignFlag", "gi_geometry_msb_align_flag"},
    {"geometryInformation", "Geometry3dCoordinatesBitdepthMinus1",
     "gi_geometry_3d_coordinates_bit_depth_minus1"},
    // attribute_information (8.3.4.5)
    {"attributeInformation", "AttributeCount", "ai_attribute_count"},
    {"attributeInformation", "AttributeTypeId", "ai_attribute_type_id"},
    {"attributeInformation", "AttributeCodecId", "ai_attribute_codec_id"},
    {"attributeInformation", "AttributeDimensionMinus1", "ai_attribute_dimension_minus1"},
    {"attributeInformation", "Attribute2dBitdepthMinus1", "ai_attribute_2d_bit_depth_minus1"},
    {"attributeInformation", "AttributeMSBAlignFlag", "ai_attribute_msb_align_flag"},
    // vps_packed_video_extension (8.3.4.9); its packing_information is not traced by the model.
    {"vpsPackedVideoExtension", "PackedVideoPresentFlag", "vps_packed_video_present_flag"},
    // vps_vdmc_extension and displacement_information (ISO/IEC 23090-29)
    {"vpsVdmcExtension", "VpsExtMeshDataSubstreamCodecId", "vps_ext_mesh_data_substream_codec_id"},
    {"vpsVdmcExtension", "VpsExtMeshGeo3dBitdepthMinus1", "vps_ext_mesh_geo_3d_bit_depth_minus1"},
    {"vpsVdmcExtension", "VpsExtMeshGeo3dMSBAlignFlag", "vps_ext_mesh_geo_3d_msb_align_flag"},
    {"vpsVdmcExtension", "VpsExtMeshDataAttributeCount", "vps_ext_mesh_data_attribute_count"},
    {"vpsVdmcExtension", "VpsExtMeshAttributeIndex", "vps_ext_mesh_attribute_index"},
    {"vpsVdmcExtension", "VpsExtMeshAttributeBitdepthMinus1",
     "vps_ext_mesh_attribute_bit_depth_minus1"},
    {"vpsVdmcExtension", "VpsExtMeshAttributeMSBAlignFlag",
     "vps_ext_mesh_attribute_msb_align_flag"},
    {"vpsVdmcExtension", "VpsExtMeshAttributeType", "vps_ext_mesh_attribute_type"},
    {"vpsVdmcExtension", "VpsExtACDisplacementPresentFlag", "vps_ext_ac_displacement_present_flag"},
    {"vpsVdmcExtension", "VpsExtConsistentAttributeFrameFlag",
     "vps_ext_consistent_attribute_frame_flag"},
    {"vpsVdmcExtension", "VpsExtAttributeFrameWidth", "vps_ext_attribute_frame_width"},
    {"vpsVdmcExtension", "VpsExtAttributeFrameHeight", "vps_ext_attribute_frame_height"},
    {"displacementInformation", "DisplacementCodecId", "di_displacement_codec_id"},
    {"displacementInformation", "1dDisplacementFlag", "di_1d_displacement_flag"},
    {"displacementInformation", "DisplacementReservedBits", "di_reserved_zero_15bits"},
    // Alignment: the model traces one line per bit, coded_elements() splits ours to match.
    {"lengthAlignment", "zero", "alignment_zero_bit"},
    {"byteAlignment", "one", "alignment_bit_equal_to_one"},
    {"byteAlignment", "zero", "alignment_bit_equal_to_zero"},
};

std::vector<RecordedElement> within(const std::vector<RecordedElement>& all,
                                    std::string_view scope) {
  std::vector<RecordedElement> out;
  for (const auto& e : all)
    if (e.within(scope)) out.push_back(e);
  return out;
}

std::string unit_type_name(uint64_t type) {
  const char* n = v3c::names::v3c_unit_type(type);
  return n ? n : "reserved type " + std::to_string(type);
}

struct ParsedStream {
  RecordingSink sink;
  std::vector<uint64_t> types;        // vuh_unit_type by unit
  std::vector<uint64_t> unit_starts;  // bit of each unit's v3c_unit_header
  unsigned precision_minus1 = 0;
};

class TmTraceTest : public ::testing::TestWithParam<std::string> {};

// The trace's packingInformation scopes that hold no element (the model reads those bits
// without tracing them) and our packing_information[j] elements at the same place: ours are
// removed from `vps` after checking that they cover exactly the bits the scope spans.
void drop_untraced_packing_information(
    const TraceBlock& block, std::vector<RecordedElement>& vps,
    const std::function<uint64_t(const RecordedElement&)>& origin, const std::string& context) {
  std::vector<std::string> ours;  // distinct packing_information paths, in order
  for (const auto& e : vps) {
    if (!e.within("packing_information")) continue;
    std::string p = e.path_to("packing_information");
    if (std::find(ours.begin(), ours.end(), p) == ours.end()) ours.push_back(std::move(p));
  }
  const auto scopes = block.scopes_named("packingInformation");
  for (size_t k = 0; k < scopes.size(); ++k) {
    const auto& s = *scopes[k];
    if (s.element_count() != 0) continue;  // traced: compared like the rest
    if (k >= ours.size()) {
      ADD_FAILURE() << context << ": the trace has an untraced packingInformation (line " << s.line
                    << ") but we read no packing_information number " << k;
      continue;
    }
    std::vector<RecordedElement> gap;
    std::vector<RecordedElement> kept;
    for (auto& e : vps) (e.path_to("packing_information") == ours[k] ? gap : kept).push_back(e);
    ASSERT_FALSE(gap.empty());
    for (size_t i = 1; i < gap.size(); ++i)
      EXPECT_EQ(gap[i].bit, gap[i - 1].end())
          << context << ": our " << ours[k] << " elements are not contiguous at " << gap[i].name;
    const uint64_t first = gap.front().bit - origin(gap.front());
    const uint64_t last = gap.back().end() - origin(gap.back());
    EXPECT_TRUE(first == s.open && last == s.close)
        << context << ": the untraced packingInformation spans "
        << v3c::test::tm::position_string(s.open) << " to "
        << v3c::test::tm::position_string(s.close) << " (trace line " << s.line << "), our "
        << ours[k] << " spans " << v3c::test::tm::position_string(first) << " to "
        << v3c::test::tm::position_string(last) << " (" << gap.size() << " elements)";
    vps = std::move(kept);
  }
}

TEST_P(TmTraceTest, MatchesReferenceDecoderTrace) {
  V3C_REQUIRE_STREAMS();
  const std::string& name = GetParam();
  const fs::path dir = v3c::test::streams_dir() / "vdmc" / name;
  const fs::path stream_path = dir / (name + ".vdmc");
  const fs::path v3c_path = dir / (name + "_v3c_dec_bitstream.txt");
  const fs::path hls_path = dir / (name + "_hls_dec_bitstream.txt");
  for (const auto& p : {stream_path, v3c_path, hls_path})
    ASSERT_TRUE(fs::is_regular_file(p)) << name << ": missing " << p;

  // Parse the stream, recording every element event.
  ParsedStream parsed;
  const auto bytes = v3c::test::read_file(stream_path);
  {
    v3c::StreamParser parser(bytes, v3c::ParseOptions{v3c::Depth::full}, &parsed.sink);
    const v3c::Status hs = parser.read_header();
    ASSERT_TRUE(hs.ok()) << name << ": " << hs.describe();
    parsed.precision_minus1 = parser.header().ssvh_unit_size_precision_bytes_minus1;
    v3c::SampleStreamV3cUnit unit;
    v3c::Status st;
    while (parser.next(unit, st)) {
      ASSERT_TRUE(st.ok()) << name << " unit " << parser.unit_index() << ": " << st.describe();
      EXPECT_TRUE(unit.payload_status.ok())
          << name << " unit " << parser.unit_index() << ": " << unit.payload_status.describe();
      parsed.types.push_back(unit.unit.header.vuh_unit_type);
      parsed.unit_starts.push_back(parser.unit_offset() * 8);
    }
  }
  const auto units = parsed.sink.units();
  ASSERT_EQ(units.size(), parsed.types.size()) << name;

  const Trace ss_trace = v3c::test::tm::read_trace(v3c_path);
  const Trace hls = v3c::test::tm::read_trace(hls_path);
  for (const auto* t : {&ss_trace, &hls})
    for (const auto& p : t->problems) ADD_FAILURE() << name << ": unreadable trace: " << p;

  // a) The sample-stream level.
  {
    const std::string context = name + " sample stream";
    const auto blocks = ss_trace.blocks_named("SampleStreamV3CUnits");
    ASSERT_EQ(blocks.size(), 1u) << context;
    const TraceBlock& block = *blocks.front();
    ASSERT_FALSE(block.elements.empty()) << context;
    EXPECT_EQ(block.elements.front().name, "SsvhUnitSizePrecisionBytesMinus1") << context;
    EXPECT_EQ(block.elements.front().value, static_cast<int64_t>(parsed.precision_minus1))
        << context;

    const RecordedGroup* header = parsed.sink.group("sample_stream_v3c_header");
    ASSERT_NE(header, nullptr) << context;
    std::vector<RecordedElement> ours = v3c::test::tm::coded_elements(header->elements);
    for (const auto* g : units)
      for (const auto& e : g->elements)
        if (e.path == g->scope && e.base == "ssvu_v3c_unit_size") ours.push_back(e);

    CompareOptions o;
    o.context = context;
    o.names = kSampleStreamNames;
    o.origin = [](const RecordedElement&) { return uint64_t{0}; };  // file positions
    report(v3c::test::tm::compare_elements(block.elements, ours, o), context);

    const auto traced_units = block.scopes_named("sampleStreamV3CUnit");
    EXPECT_EQ(traced_units.size(), units.size()) << context << ": unit count";
    for (size_t i = 0; i < std::min(traced_units.size(), units.size()); ++i)
      EXPECT_EQ(traced_units[i]->close_note, "type = " + unit_type_name(parsed.types[i]))
          << context << ": unit " << i << " (trace line " << traced_units[i]->line << ")";
  }

  // b) and c): each V3C unit against its v3cUnit block of the HLS trace.
  ASSERT_EQ(hls.blocks.size(), units.size()) << name << ": V3C units in the HLS trace";
  for (size_t i = 0; i < units.size(); ++i) {
    const TraceBlock& block = hls.blocks[i];
    const RecordedGroup& group = *units[i];
    const std::string type = unit_type_name(parsed.types[i]);
    const std::string context = name + " unit " + std::to_string(i) + " (" + type + ")";
    EXPECT_EQ(block.name(), "v3cUnit(" + type + ")") << context;
    const uint64_t unit_start = parsed.unit_starts[i];

    {
      const std::string ctx = context + " v3c_unit_header";
      CompareOptions o;
      o.context = ctx;
      o.names = kUnitHeaderNames;
      o.origin = [unit_start](const RecordedElement&) { return unit_start; };
      const auto ours = v3c::test::tm::coded_elements(within(group.elements, "v3c_unit_header"));
      const auto trace = block.elements_within("v3cUnitHeader");
      EXPECT_FALSE(trace.empty()) << ctx;
      report(v3c::test::tm::compare_elements(trace, ours, o), ctx);
    }

    if (const SubBitstreamTraceRules* rules = sub_bitstream_rules(parsed.types[i])) {
      if (rules->names.empty()) continue;  // not compared yet
      compare_nal_sub_bitstream(block, group, unit_start, context, *rules);
      continue;
    }
    if (parsed.types[i] != v3c::V3C_VPS) continue;
    const std::string ctx = context + " v3c_parameter_set";
    // Positions restart at 0 in each extension payload: the origin of an element inside
    // vps_extension[k] (its type and length excepted) is the end of its vps_extension_length.
    std::map<std::string, uint64_t> payload_start;
    for (const auto& e : group.elements)
      if (e.base == "vps_extension_length" && e.within("vps_extension"))
        payload_start[e.path] = e.end();
    const auto origin = [&payload_start, unit_start](const RecordedElement& e) {
      if (!e.within("vps_extension") || e.base == "vps_extension_type" ||
          e.base == "vps_extension_length")
        return unit_start;
      const auto it = payload_start.find(e.path_to("vps_extension"));
      return it == payload_start.end() ? unit_start : it->second;
    };
    auto ours = v3c::test::tm::coded_elements(within(group.elements, "v3c_parameter_set"));
    drop_untraced_packing_information(block, ours, origin, ctx);
    const auto trace = block.elements_within("v3cParameterSet");
    EXPECT_FALSE(trace.empty()) << ctx;
    CompareOptions o;
    o.context = ctx;
    o.names = kVpsNames;
    o.origin = origin;
    report(v3c::test::tm::compare_elements(trace, ours, o), ctx);
  }
}

std::string stream_test_name(const ::testing::TestParamInfo<std::string>& p) { return p.param; }

INSTANTIATE_TEST_SUITE_P(Vdmc, TmTraceTest, ::testing::ValuesIn(kStreams), stream_test_name);

}  // namespace
