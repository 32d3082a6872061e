// The AC-displacement sub-bitstream as the V-DMC test model v14 traces it: names and tracing
// differences.
#include <algorithm>
#include <string_view>

#include "tm_trace_sub_bitstreams.hpp"

namespace v3c::test::tm {
namespace {

// Trace names are those of the model's reader (AcDisplacementReader); where it traces a name
// built from an expression or with trailing spaces the rule repeats it as traced.
constexpr NameRule kDisplacementNames[] = {
    // Sample stream NAL units (ISO/IEC 23090-5 D.2) and the NAL unit header.
    {"sampleStreamNalHeader", "SizePrecisionBytesMinus1", "ssnh_unit_size_precision_bytes_minus1"},
    {"sampleStreamNalHeader", "zero", "ssnh_reserved_zero_5bits"},
    {"decode", "DISPL_NALUSIZE", "ssnu_nal_unit_size"},
    {"nalUnitHeader", "zero", "nal_forbidden_zero_bit"},
    {"nalUnitHeader", "Type", "nal_unit_type"},
    {"nalUnitHeader", "LayerId", "nal_layer_id"},
    {"nalUnitHeader", "TemporalyIdPlus1", "nal_temporal_id_plus1"},
    // displ_sequence_parameter_set_rbsp; the model traces the geometry bit depth as "value".
    {"displSequenceParameterSetRbsp", "DspsSequenceParameterSetId",
     "dsps_sequence_parameter_set_id"},
    {"displSequenceParameterSetRbsp", "DspsMaxSubLayersMinus1", "dsps_max_sub_layers_minus1"},
    {"displSequenceParameterSetRbsp", "DspsSingleDimensionFlag", "dsps_single_dimension_flag"},
    {"displSequenceParameterSetRbsp", "DspsLog2MaxDisplFrameOrderCntLsbMinus4",
     "dsps_log2_max_displ_frame_order_cnt_lsb_minus4"},
    {"displSequenceParameterSetRbsp", "DspsMaxDecDisplFrameBufferingMinus1",
     "dsps_max_dec_displ_frame_buffering_minus1"},
    {"displSequenceParameterSetRbsp", "DspsMaxNumReorderFrames", "dsps_max_num_reorder_frames"},
    {"displSequenceParameterSetRbsp", "DspsMaxLatencyIncreasePlus1",
     "dsps_max_latency_increase_plus1"},
    {"displSequenceParameterSetRbsp", "DspsLongTermRefDisplFramesFlag",
     "dsps_long_term_ref_displ_frames_flag"},
    {"displSequenceParameterSetRbsp", "DspsNumRefDisplFrameListsInDsps",
     "dsps_num_ref_displ_frame_lists_in_dsps"},
    {"displSequenceParameterSetRbsp", "value", "dsps_geometry_3d_bit_depth_minus1"},
    {"displSequenceParameterSetRbsp", "DspsSubdivisionPresentFlag",
     "dsps_subdivision_present_flag"},
    {"displSequenceParameterSetRbsp", "DspsSubdivisionIterationCount",
     "dsps_subdivision_iteration_count"},
    {"displSequenceParameterSetRbsp", "DspsDisplacementReferenceQPMinus49",
     "dsps_displacement_reference_qp_minus49"},
    {"displSequenceParameterSetRbsp", "DspsInverseQuantizationOffsetPresentFlag",
     "dsps_inverse_quantization_offset_present_flag"},
    {"displSequenceParameterSetRbsp", "DspsVuiParametersPresentFlag",
     "dsps_vui_parameters_present_flag"},
    {"displSequenceParameterSetRbsp", "DspsExtensionPresentFlag", "dsps_extension_present_flag"},
    {"displSequenceParameterSetRbsp", "DspsExtensionCount", "dsps_extension_count"},
    {"displSequenceParameterSetRbsp", "ExtensionLengthMinus1", "dsps_extensions_length_minus1"},
    {"displSequenceParameterSetRbsp", "ExtensionType", "dsps_extension_type"},
    {"displSequenceParameterSetRbsp", "ExtensionLength", "dsps_extension_length"},
    // displ_profile_tier_level and its toolset constraints; the model traces the 6 reserved bits
    // as "DptcReservedZero7bits".
    {"displProfileTierLevel", "DptlTierFlag", "dptl_tier_flag"},
    {"displProfileTierLevel", "DptlProfileToolsetIdc", "dptl_profile_toolset_idc"},
    {"displProfileTierLevel", "DptlReservedZero32bits", "dptl_reserved_zero_32bits"},
    {"displProfileTierLevel", "DptlLevelIdc", "dptl_level_idc"},
    {"displProfileTierLevel", "DptlNumSubProfiles", "dptl_num_sub_profiles"},
    {"displProfileTierLevel", "DptlExtendedSubProfileFlag", "dptl_extended_sub_profile_flag"},
    {"displProfileTierLevel", "DptlSubProfileIdc", "dptl_sub_profile_idc"},
    {"displProfileTierLevel", "DptlToolsetConstraintsPresentFlag",
     "dptl_toolset_constraints_present_flag"},
    {"dispProfileToolsetConstraintsInformation", "DptcOneDisplacementFrameOnlyFlag",
     "dptc_one_displacement_frame_only_flag"},
    {"dispProfileToolsetConstraintsInformation", "DptcIntraFramesOnlyFlag",
     "dptc_intra_frames_only_flag"},
    {"dispProfileToolsetConstraintsInformation", "DptcReservedZero7bits",
     "dptc_reserved_zero_6bits"},
    {"dispProfileToolsetConstraintsInformation", "DptcNumReservedConstraintBytes",
     "dptc_num_reserved_constraint_bytes"},
    {"dispProfileToolsetConstraintsInformation", "DptcReservedConstraintByte",
     "dptc_reserved_constraint_byte"},
    // The reference list structure; the model reads abs_delta_dfoc_st without tracing it.
    {"refListStruct", "NumRefEntries", "num_ref_entries"},
    {"refListStruct", "rls.getStRefdisplFrameFlag( i )", "st_ref_displ_frame_flag"},
    {"refListStruct", "StrafEntrySignFlag", "strdf_entry_sign_flag"},
    {"refListStruct", "DfocLsbLt", "dfoc_lsb_lt"},
    // displ_quantization_parameters
    {"displQuantizationParameters", "DisplLodQuantizationFlag", "dqp_lod_quantization_flag"},
    {"displQuantizationParameters", "DisplBitDepthOffset", "dqp_bit_depth_offset"},
    {"displQuantizationParameters", "DisplQuantizationParameters", "dqp_quantization_parameters"},
    {"displQuantizationParameters", "DisplLog2LodInverseScale", "dqp_log2_lod_inverse_scale"},
    {"displQuantizationParameters", "DisplLodDeltaQPValue",
     "dqp_lod_delta_quantization_parameter_value"},
    {"displQuantizationParameters", "DisplLodDeltaQPSign",
     "dqp_lod_delta_quantization_parameter_sign"},
    // displ_frame_parameter_set_rbsp and displ_information
    {"displFrameParameterSetRbsp", "DfpsDisplSequenceParameterSetId",
     "dfps_displ_sequence_parameter_set_id"},
    {"displFrameParameterSetRbsp", "DfpsDisplFrameParameterSetId",
     "dfps_displ_frame_parameter_set_id"},
    {"displFrameParameterSetRbsp", "DfpsOutputFlagPresentFlag", "dfps_output_flag_present_flag"},
    {"displFrameParameterSetRbsp", "DfpsNumRefIdxDefaultActiveMinus1",
     "dfps_num_ref_idx_default_active_minus1"},
    {"displFrameParameterSetRbsp", "DfpsAdditionalLtDfocLsbLen", "dfps_additional_lt_dfoc_lsb_len"},
    {"displFrameParameterSetRbsp", "DfpsOverridenFlag", "dfps_override_flag"},
    {"displFrameParameterSetRbsp", "DfpsSubdivisionEnableFlag", "dfps_subdivision_enable_flag"},
    {"displFrameParameterSetRbsp", "DfpsQuantizationParametersEnableFlag",
     "dfps_quantization_parameters_enable_flag"},
    {"displFrameParameterSetRbsp", "DfpsSubdivisionIterationCount",
     "dfps_subdivision_iteration_count"},
    {"displFrameParameterSetRbsp", "DfpsExtensionPresentFlag", "dfps_extension_present_flag"},
    {"displFrameParameterSetRbsp", "DfpsExtension8bits", "dfps_extension_8bits"},
    {"displInformation", "DiUseSingleDisplFlag", "di_use_single_displ_flag"},
    {"displInformation", "DiNumDisplsMinus2", "di_num_displs_minus2"},
    {"displInformation", "DiSignalledDisplIdFlag", "di_signalled_displ_id_flag"},
    {"displInformation", "DiSignalledDisplIdDeltaLength", "di_signalled_displ_id_delta_length"},
    {"displInformation", "DiDisplId(i)", "di_displ_id"},
    // displacement_header; the three values of an inverse quantization offset are traced as
    // IQOffsetValues0..2, the per-LoD inter flags as "setDhLoDInter".
    {"displacementHeader", "NoOutputOfPriorDisplFramesFlag",
     "dh_no_output_of_prior_displ_frames_flag"},
    {"displacementHeader", "DisplFrameParameterSetId", "dh_displ_frame_parameter_set_id"},
    {"displacementHeader", "DisplId", "dh_displ_id"},
    {"displacementHeader", "DisplType", "dh_type"},
    {"displacementHeader", "DisplOutputFlag", "dh_displ_output_flag"},
    {"displacementHeader", "DisplFrmOrderCntLsb", "dh_displ_frm_order_cnt_lsb"},
    {"displacementHeader", "RefDisplFrameListDspsFlag", "dh_ref_displ_frame_list_dsps_flag"},
    {"displacementHeader", "RefDisplFrameListIdx", "dh_ref_displ_frame_list_idx"},
    {"displacementHeader", "AdditionalDfocLsbPresentFlag", "dh_additional_dfoc_lsb_present_flag"},
    {"displacementHeader", "AdditionalDfocLsbVal", "dh_additional_dfoc_lsb_val"},
    {"displacementHeader", "DhParametersOverrideFlag", "dh_parameters_override_flag"},
    {"displacementHeader", "DhSubdivisionOverrideFlag", "dh_subdivision_override_flag"},
    {"displacementHeader", "DhQuantizationOverrideFlag", "dh_quantization_override_flag"},
    {"displacementHeader", "DhSubdivisionIterationCount", "dh_subdivision_iteration_count"},
    {"displacementHeader", "DhVertexCountLod", "dh_vertex_count_lod"},
    {"displacementHeader", "DhLodSplitFlag", "dh_lod_split_flag"},
    {"displacementHeader", "DhNumSubblockLodMinus1", "dh_num_subblock_lod_minus1"},
    {"displacementHeader", "DisplIQOffsetFlag", "dh_iq_offset_flag"},
    {"displacementHeader", "IQOffsetValues0", "dh_iq_offset_sign"},
    {"displacementHeader", "IQOffsetValues1", "dh_iq_offset_first_precision"},
    {"displacementHeader", "IQOffsetValues2", "dh_iq_offset_second_precision"},
    {"displacementHeader", "NumRefIdxActiveOverrideFlag", "dh_num_ref_idx_active_override_flag"},
    {"displacementHeader", "NumRefIdxActiveMinus1", "dh_num_ref_idx_active_minus1"},
    {"displacementHeader", "DhLayerInterDisableFlag", "dh_layer_inter_disable_flag"},
    {"displacementHeader", "setDhLoDInter", "dh_lod_inter_flag"},
    // The displacement data units: the model traces the payload size, not the payload.
    {"displacementDataUnit", "Displacement Intra PayloadSize", "dduintra_payload_size"},
    {"displacementDataUnit", "Displacement Inter PayloadSize", "dduinter_payload_size"},
    // Alignment: the model traces one line per bit, coded_elements() splits ours to match.
    {"byteAlignment", "one", "alignment_bit_equal_to_one"},
    {"byteAlignment", "zero", "alignment_bit_equal_to_zero"},
    {"rbspTrailingBits", "one", "rbsp_stop_one_bit"},
    {"rbspTrailingBits", "zero", "rbsp_alignment_zero_bit"},
};

// What the model reads without tracing: abs_delta_dfoc_st (bitstream.readUvlc() directly), the
// arithmetic-coded payload of a data unit (a size only) and DSPS extension payloads (copied).
constexpr std::string_view kUntracedDisplacement[] = {
    "abs_delta_dfoc_st", "dduintra_coded_data", "dduinter_coded_data", "dsps_extension_data_byte"};

void adjust_displacement(const TraceBlock&, std::vector<TraceElement>& trace,
                         std::vector<RecordedElement>& ours) {
  // dh_displ_id of zero bits (one displacement, no signalled id): the model traces a u(0) line,
  // we infer the value, as for every element of no bits.
  std::erase_if(trace, [](const TraceElement& t) { return t.desc == "u(0)"; });
  std::erase_if(ours, [](const RecordedElement& e) {
    return std::find(std::begin(kUntracedDisplacement), std::end(kUntracedDisplacement), e.base) !=
           std::end(kUntracedDisplacement);
  });
}

}  // namespace

const SubBitstreamTraceRules& displacement_trace_rules() {
  static const SubBitstreamTraceRules rules{"AC-displacement sub-bitstream",
                                            "v3cUnitPayload(V3C_ADD)", "DISPL_NALUSIZE",
                                            kDisplacementNames, adjust_displacement};
  return rules;
}

}  // namespace v3c::test::tm
