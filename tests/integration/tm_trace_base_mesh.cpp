// The base-mesh sub-bitstream as the V-DMC test model v14 traces it: names and tracing differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "tm_trace_sub_bitstreams.hpp"

namespace v3c::test::tm {
namespace {

// Trace names are those of the model's reader (baseMeshReader.cpp); where it traces a name
// built from an expression (`_submeshIndexToID[i]`) the rule repeats it.
constexpr NameRule kBaseMeshNames[] = {
    // Sample stream NAL units (D.2) and the NAL unit header.
    {"sampleStreamNalHeader", "SizePrecisionBytesMinus1", "ssnh_unit_size_precision_bytes_minus1"},
    {"sampleStreamNalHeader", "zero", "ssnh_reserved_zero_5bits"},
    {"decode", "BM_NALUSIZE", "ssnu_nal_unit_size"},
    {"nalUnitHeader", "zero", "nal_forbidden_zero_bit"},
    {"nalUnitHeader", "Type", "nal_unit_type"},
    {"nalUnitHeader", "LayerId", "nal_layer_id"},
    {"nalUnitHeader", "TemporalyIdPlus1", "nal_temporal_id_plus1"},
    // base_mesh_sequence_parameter_set_rbsp
    {"baseMeshSequenceParameterSetRbsp", "BmspsSequenceParameterSetId",
     "bmsps_sequence_parameter_set_id"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMaxSubLayersMinus1", "bmsps_max_sub_layers_minus1"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsTemporalIdNestingFlag",
     "bmsps_temporal_id_nesting_flag"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsIntraMeshCodecId", "bmsps_intra_mesh_codec_id"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsInterMeshCodecId", "bmsps_inter_mesh_codec_id"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsGeometry3dBitDepthMinus1",
     "bmsps_geometry_3d_bit_depth_minus1"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsGeometryMsbAlignFlag",
     "bmsps_geometry_msb_align_flag"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMeshAttributeCount", "bmsps_mesh_attribute_count"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMeshAttributeIndex", "bmsps_mesh_attribute_index"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMeshAttributeTypeId",
     "bmsps_mesh_attribute_type_id"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMeshAttributeDimensionMinus1",
     "bmsps_mesh_attribute_dimension_minus1"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsAttributeBitDepthMinus1",
     "bmsps_attribute_bit_depth_minus1"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsAttributeMsbAlignFlag",
     "bmsps_attribute_msb_align_flag"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsLog2MaxMeshFrameOrderCntLsbMinus4",
     "bmsps_log2_max_mesh_frame_order_cnt_lsb_minus4"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsSubLayerOrderingInfoPresentFlag",
     "bmsps_sub_layer_ordering_info_present_flag"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMaxDecMeshFrameBufferingMinus1",
     "bmsps_max_dec_mesh_frame_buffering_minus1"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMaxNumReorderFrames",
     "bmsps_max_num_reorder_frames"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMaxLatencyIncreasePlus1",
     "bmsps_max_latency_increase_plus1"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsLongTermRefMeshFramesFlag",
     "bmsps_long_term_ref_mesh_frames_flag"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsNumRefMeshFrameListsInBmsps",
     "bmsps_num_ref_mesh_frame_lists_in_bmsps"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsInterMeshMaxNumNeighboursMinus1",
     "bmsps_inter_mesh_max_num_neighbours_minus1"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsCodecSpecificParametersPresentFlag",
     "bmsps_codec_specific_parameters_present_flag"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMeshCodecPrefixLengthMinus1",
     "bmsps_mesh_codec_prefix_length_minus1"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMeshCodecPrefixData",
     "bmsps_mesh_codec_prefix_data"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMotionCodecSpecificParametersPresentFlag",
     "bmsps_motion_codec_specific_parameters_present_flag"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMotionCodecPrefixLengthMinus1",
     "bmsps_motion_codec_prefix_length_minus1"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsMotionCodecPrefixData",
     "bmsps_motion_codec_prefix_data"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsVuiParametersPresentFlag",
     "bmsps_vui_parameters_present_flag"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsExtensionPresentFlag",
     "bmsps_extension_present_flag"},
    {"baseMeshSequenceParameterSetRbsp", "BmspsExtensionCount", "bmsps_extension_count"},
    {"baseMeshSequenceParameterSetRbsp", "ExtensionLengthMinus1", "bmsps_extensions_length_minus1"},
    {"baseMeshSequenceParameterSetRbsp", "ExtensionType", "bmsps_extension_type"},
    {"baseMeshSequenceParameterSetRbsp", "ExtensionLength", "bmsps_extension_length"},
    // base_mesh_profile_tier_level; the toolset constraints are read without a trace.
    {"baseMeshProfileTierLevel", "BmptlTierFlag", "bmptl_tier_flag"},
    {"baseMeshProfileTierLevel", "BmptlProfileIdc", "bmptl_profile_idc"},
    {"baseMeshProfileTierLevel", "BmptlReservedZero32bits", "bmptl_reserved_zero_32bits"},
    {"baseMeshProfileTierLevel", "BmptlLevelIdc", "bmptl_level_idc"},
    {"baseMeshProfileTierLevel", "BmptlSubLayerProfilePresentFlag",
     "bmptl_sub_layer_profile_present_flag"},
    // The model traces bmptl_sub_layer_level_idc under the name of the flag before it.
    {"baseMeshProfileTierLevel", "BmptlSubLayerLevelPresentFlag",
     "bmptl_sub_layer_level_present_flag|bmptl_sub_layer_level_idc"},
    {"baseMeshProfileTierLevel", "BmptlSubLayerTierFlag", "bmptl_sub_layer_tier_flag"},
    {"baseMeshProfileTierLevel", "BmptlSubLayerProfileIdc", "bmptl_sub_layer_profile_idc"},
    {"baseMeshProfileTierLevel", "BmptlNumSubProfiles", "bmptl_num_sub_profiles"},
    {"baseMeshProfileTierLevel", "BmptlExtendedSubProfileFlag", "bmptl_extended_sub_profile_flag"},
    {"baseMeshProfileTierLevel", "BmptlSubProfileIdc", "bmptl_sub_profile_idc"},
    {"baseMeshProfileTierLevel", "BmptlToolsetConstraintsPresentFlag",
     "bmptl_toolset_constraints_present_flag"},
    // base_mesh_ref_list_struct
    {"baseMeshRefListStruct", "NumRefEntries", "num_ref_entries"},
    {"baseMeshRefListStruct", "StRefMeshFrameFlag", "st_ref_mesh_frame_flag"},
    {"baseMeshRefListStruct", "AbsDeltaMfocSt", "abs_delta_mfoc_st"},
    {"baseMeshRefListStruct", "StrafEntrySignFlag", "strmf_entry_sign_flag"},
    {"baseMeshRefListStruct", "MfocLsbLt", "mfoc_lsb_lt"},
    // base_mesh_frame_parameter_set_rbsp and base_mesh_submesh_information
    {"baseMeshFrameParameterSetRbsp", "BfpsMeshSequenceParameterSetId",
     "bfps_mesh_sequence_parameter_set_id"},
    {"baseMeshFrameParameterSetRbsp", "BfpsMeshFrameParameterSetId",
     "bfps_mesh_frame_parameter_set_id"},
    {"baseMeshFrameParameterSetRbsp", "BfpsOutputFlagPresentFlag", "bfps_output_flag_present_flag"},
    {"baseMeshFrameParameterSetRbsp", "BfpsNumRefIdxDefaultActiveMinus1",
     "bfps_num_ref_idx_default_active_minus1"},
    {"baseMeshFrameParameterSetRbsp", "BfpsAdditionalLtMfocLsbLen",
     "bfps_additional_lt_mfoc_lsb_len"},
    {"baseMeshFrameParameterSetRbsp", "BfpsExtensionPresentFlag", "bfps_extension_present_flag"},
    {"baseMeshFrameParameterSetRbsp", "BfpsExtension8Bits", "bfps_extension_8bits"},
    {"baseMeshSubmeshInformation", "BmsiNumSubmeshesMinus1", "bmsi_num_submeshes_minus1"},
    {"baseMeshSubmeshInformation", "BmsiSignalledSubmeshIdFlag", "bmsi_signalled_submesh_id_flag"},
    {"baseMeshSubmeshInformation", "BmsiSignalledSubmeshIdDeltaLength",
     "bmsi_signalled_submesh_id_delta_length"},
    {"baseMeshSubmeshInformation", "_submeshIndexToID[i]", "bmsi_submesh_id"},
    // base_mesh_submesh_header
    {"baseMeshSubmeshHeader", "SmhNoOutputOfPriorSubmeshFramesFlag",
     "smh_no_output_of_prior_submesh_frames_flag"},
    {"baseMeshSubmeshHeader", "SmhSubmeshFrameParameterSetId",
     "smh_submesh_frame_parameter_set_id"},
    {"baseMeshSubmeshHeader", "SmhId", "smh_id"},
    {"baseMeshSubmeshHeader", "SmhType", "smh_type"},
    {"baseMeshSubmeshHeader", "SmhMeshOutputFlag", "smh_mesh_output_flag"},
    {"baseMeshSubmeshHeader", "SmhBasemeshFrmOrderCntLsb", "smh_basemesh_frm_order_cnt_lsb"},
    {"baseMeshSubmeshHeader", "SmhRefBasemeshFrameListMspsFlag",
     "smh_ref_basemesh_frame_list_msps_flag"},
    // The inter data unit is not a trace scope of its own.
    {"baseMeshSubmeshDataUnit", "ReferenceFrameIndex", "bmsdu_reference_frame_index"},
    // Alignment: the model traces one line per bit, coded_elements() splits ours to match.
    {"byteAlignment", "one", "alignment_bit_equal_to_one"},
    {"byteAlignment", "zero", "alignment_bit_equal_to_zero"},
    {"rbspTrailingBits", "one", "rbsp_stop_one_bit"},
    {"rbspTrailingBits", "zero", "rbsp_alignment_zero_bit"},
};

// Elements the model reads with bitstream.read(), without a trace line.
constexpr std::string_view kUntracedBaseMesh[] = {
    "smh_ref_mesh_frame_list_idx",
    "smh_additional_mfoc_lsb_present_flag",
    "smh_additional_mfoc_lsb_val",
    "smh_num_ref_idx_active_override_flag",
    "smh_num_ref_idx_active_minus1",
    "bmptc_one_mesh_frame_only_flag",
    "bmptc_intra_frames_only_flag",
    "bmptc_motion_vector_derivation_disable_flag",
    "bmptc_no_cra_bla_flag",
    "bmptc_no_rasl_flag",
    "bmptc_no_radl_flag",
    "bmptc_one_submesh_per_frame_flag",
    "bmptc_no_temporal_scalability_flag",
    "bmptc_num_reserved_constraint_bytes",
    "bmptc_reserved_constraint_byte",
    "bmsps_extension_data_byte",
};

// The number after the last ':' of a comment such as "... getMeshDataSize(): 1060(1060)".
uint64_t size_in_comment(const std::string& text) {
  const size_t colon = text.rfind(':');
  return colon == std::string::npos ? 0 : std::strtoull(text.c_str() + colon + 1, nullptr, 10);
}

// The bytes each payload spans in our elements, in order: the elements within `scope` (the
// mesh-codec payload) or named `name` (the motion payload), grouped by NAL unit.
std::vector<uint64_t> payload_sizes(const std::vector<RecordedElement>& ours,
                                    std::string_view scope, std::string_view name) {
  std::vector<uint64_t> sizes;
  std::string current;
  uint64_t first = 0;
  uint64_t last = 0;
  const auto flush = [&] {
    if (!current.empty()) sizes.push_back((last - first) / 8);
  };
  for (const auto& e : ours) {
    const bool in = scope.empty() ? e.base == name : e.within(scope);
    if (!in) continue;
    const std::string key = e.path_to("nal_units");
    if (key != current) {
      flush();
      current = key;
      first = e.bit;
    }
    last = std::max(last, e.end());
  }
  flush();
  return sizes;
}

// The model prints bmptl_sub_layer_tier_flag[i] and bmptl_sub_layer_level_idc[i] (the latter
// under the name of the level present flag) by passing a std::vector<bool> element to "%d": the
// values traced are not the values read. Their descriptors and positions are still compared;
// their values are taken from ours, in order.
void repair_sub_layer_values(std::vector<TraceElement>& trace,
                             const std::vector<RecordedElement>& ours) {
  std::vector<int64_t> tier;
  std::vector<int64_t> level;
  for (const auto& e : ours) {
    if (e.base == "bmptl_sub_layer_tier_flag") tier.push_back(e.value);
    if (e.base == "bmptl_sub_layer_level_idc") level.push_back(e.value);
  }
  size_t t = 0;
  size_t l = 0;
  for (auto& e : trace) {
    if (e.innermost() != "baseMeshProfileTierLevel") continue;
    if (e.name == "BmptlSubLayerTierFlag" && t < tier.size()) e.value = tier[t++];
    if (e.name == "BmptlSubLayerLevelPresentFlag" && e.desc == "u(8)" && l < level.size())
      e.value = level[l++];
  }
}

// The model traces the intra mesh-codec payload and the inter motion payload as their sizes
// only (in comments), and some header elements not at all: check the sizes, then drop ours.
void adjust_base_mesh(const TraceBlock& block, std::vector<TraceElement>& trace,
                      std::vector<RecordedElement>& ours) {
  repair_sub_layer_values(trace, ours);
  std::vector<uint64_t> intra_trace;
  std::vector<uint64_t> inter_trace;
  for (const auto& c : block.comments) {
    if (c.text.find("baseMeshSubmeshDataUnitIntra meshdata.getMeshDataSize()") == 0)
      intra_trace.push_back(size_in_comment(c.text));
    if (c.text.find("basemeshSubmeshDataUnitInter motion data size()") == 0)
      inter_trace.push_back(size_in_comment(c.text));
  }
  size_t intra = 0;
  size_t inter = 0;
  for (const auto& e : ours) {
    if (e.base != "smh_type") continue;
    intra += e.value == 1 ? 1 : 0;
    inter += e.value == 0 ? 1 : 0;
  }
  EXPECT_EQ(intra_trace.size(), intra) << block.name() << ": intra submesh size comments";
  EXPECT_EQ(inter_trace.size(), inter) << block.name() << ": motion payload size comments";
  EXPECT_EQ(payload_sizes(ours, "base_mesh_submesh_data_unit_intra", ""), intra_trace)
      << block.name() << ": intra submesh payload sizes";
  EXPECT_EQ(payload_sizes(ours, "", "bmsdu_motion_payload"), inter_trace)
      << block.name() << ": motion payload sizes";
  std::erase_if(ours, [](const RecordedElement& e) {
    if (e.within("base_mesh_submesh_data_unit_intra") || e.base == "bmsdu_motion_payload")
      return true;
    return std::find(std::begin(kUntracedBaseMesh), std::end(kUntracedBaseMesh), e.base) !=
           std::end(kUntracedBaseMesh);
  });
}

}  // namespace

const SubBitstreamTraceRules& base_mesh_trace_rules() {
  static const SubBitstreamTraceRules rules{"base-mesh sub-bitstream", "v3cUnitPayload(V3C_BMD)",
                                            "BM_NALUSIZE", kBaseMeshNames, adjust_base_mesh};
  return rules;
}

}  // namespace v3c::test::tm
