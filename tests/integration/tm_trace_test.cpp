// Our Reader against the reference decoder of the V-DMC test model v14, on the 13 streams of
// ../shared/streams/vdmc/: each stream is parsed (depth full) and its element events compared
// with the model's traces:
//   a) the sample-stream level (<name>_v3c_dec_bitstream.txt): the precision field, the reserved
//      bits, every unit's size field and the unit count and types;
//   b) every v3c_unit_header against the v3cUnitHeader block of the HLS trace;
//   c) every VPS, extensions and alignment bits included, against its v3cParameterSet block;
//   d) every V3C_AD unit, against its v3cUnitPayload(V3C_AD) block: the sample-stream NAL header,
//      every NAL unit's size and header, and every RBSP the atlas carries (ASPS, AFPS, atlas tile
//      layers with their tile headers and every patch), trailing and alignment bits included.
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
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/v3c/names.hpp"

namespace {

namespace fs = std::filesystem;
using v3c::test::tm::CompareOptions;
using v3c::test::tm::Comparison;
using v3c::test::tm::NameRule;
using v3c::test::tm::RecordedElement;
using v3c::test::tm::RecordedGroup;
using v3c::test::tm::RecordingSink;
using v3c::test::tm::Trace;
using v3c::test::tm::TraceBlock;
using v3c::test::tm::TraceElement;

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

// The atlas sub-bitstream (d): the NAL level, the parameter sets, the tile layers and patches.
// Trace names are those of the model's reader; where it traces a name built from an expression
// (`_tilIndexToID[ i ]`, `afti.setSignalledTileIdLengthMinus1`) the rule repeats it as traced.
constexpr NameRule kAtlasNames[] = {
    // Sample stream NAL units (D.2) and the NAL unit header (8.3.5.2).
    {"sampleStreamNalHeader", "SizePrecisionBytesMinus1", "ssnh_unit_size_precision_bytes_minus1"},
    {"sampleStreamNalHeader", "zero", "ssnh_reserved_zero_5bits"},
    {"decode", "AD_NALUSIZE", "ssnu_nal_unit_size"},
    {"nalUnitHeader", "zero", "nal_forbidden_zero_bit"},
    {"nalUnitHeader", "Type", "nal_unit_type"},
    {"nalUnitHeader", "LayerId", "nal_layer_id"},
    {"nalUnitHeader", "TemporalyIdPlus1", "nal_temporal_id_plus1"},
    // atlas_sequence_parameter_set_rbsp (8.3.6.1.1)
    {"atlasSequenceParameterSetRbsp", "AtlasSequenceParameterSetId",
     "asps_atlas_sequence_parameter_set_id"},
    {"atlasSequenceParameterSetRbsp", "FrameWidth", "asps_frame_width"},
    {"atlasSequenceParameterSetRbsp", "FrameHeight", "asps_frame_height"},
    {"atlasSequenceParameterSetRbsp", "Geometry3dBitdepthMinus1",
     "asps_geometry_3d_bit_depth_minus1"},
    {"atlasSequenceParameterSetRbsp", "Geometry2dBitdepthMinus1",
     "asps_geometry_2d_bit_depth_minus1"},
    {"atlasSequenceParameterSetRbsp", "Log2MaxAtlasFrameOrderCntLsbMinus4",
     "asps_log2_max_atlas_frame_order_cnt_lsb_minus4"},
    {"atlasSequenceParameterSetRbsp", "MaxDecAtlasFrameBufferingMinus1",
     "asps_max_dec_atlas_frame_buffering_minus1"},
    {"atlasSequenceParameterSetRbsp", "LongTermRefAtlasFramesFlag",
     "asps_long_term_ref_atlas_frames_flag"},
    {"atlasSequenceParameterSetRbsp", "NumRefAtlasFrameListsInAsps",
     "asps_num_ref_atlas_frame_lists_in_asps"},
    {"atlasSequenceParameterSetRbsp", "UseEightOrientationsFlag",
     "asps_use_eight_orientations_flag"},
    {"atlasSequenceParameterSetRbsp", "ExtendedProjectionEnabledFlag",
     "asps_extended_projection_enabled_flag"},
    {"atlasSequenceParameterSetRbsp", "MaxNumberProjectionsMinus1",
     "asps_max_number_projections_minus1"},
    {"atlasSequenceParameterSetRbsp", "NormalAxisLimitsQuantizationEnabledFlag",
     "asps_normal_axis_limits_quantization_enabled_flag"},
    {"atlasSequenceParameterSetRbsp", "NormalAxisMaxDeltaValueEnabledFlag",
     "asps_normal_axis_max_delta_value_enabled_flag"},
    {"atlasSequenceParameterSetRbsp", "PatchPrecedenceOrderFlag",
     "asps_patch_precedence_order_flag"},
    {"atlasSequenceParameterSetRbsp", "Log2PatchPackingBlockSize",
     "asps_log2_patch_packing_block_size"},
    {"atlasSequenceParameterSetRbsp", "PatchSizeQuantizerPresentFlag",
     "asps_patch_size_quantizer_present_flag"},
    {"atlasSequenceParameterSetRbsp", "MapCountMinus1", "asps_map_count_minus1"},
    {"atlasSequenceParameterSetRbsp", "PixelDeinterleavingFlag",
     "asps_pixel_deinterleaving_enabled_flag"},
    {"atlasSequenceParameterSetRbsp", "PixelDeinterleavingMapFlag",
     "asps_map_pixel_deinterleaving_flag"},
    {"atlasSequenceParameterSetRbsp", "RawPatchEnabledFlag", "asps_raw_patch_enabled_flag"},
    {"atlasSequenceParameterSetRbsp", "EomPatchEnabledFlag", "asps_eom_patch_enabled_flag"},
    {"atlasSequenceParameterSetRbsp", "EomFixBitCountMinus1", "asps_eom_fix_bit_count_minus1"},
    {"atlasSequenceParameterSetRbsp", "AuxiliaryVideoEnabledFlag",
     "asps_auxiliary_video_enabled_flag"},
    {"atlasSequenceParameterSetRbsp", "PLREnabledFlag", "asps_plr_enabled_flag"},
    {"atlasSequenceParameterSetRbsp", "VuiParametersPresentFlag",
     "asps_vui_parameters_present_flag"},
    {"atlasSequenceParameterSetRbsp", "ExtensionFlag", "asps_extension_present_flag"},
    {"atlasSequenceParameterSetRbsp", "VpccExtensionFlag", "asps_vpcc_extension_present_flag"},
    {"atlasSequenceParameterSetRbsp", "MivExtensionFlag", "asps_miv_extension_present_flag"},
    {"atlasSequenceParameterSetRbsp", "VdmcExtensionFlag", "asps_vdmc_extension_present_flag"},
    {"atlasSequenceParameterSetRbsp", "Extension5Bits", "asps_extension_5bits"},
    {"atlasSequenceParameterSetRbsp", "zero", "asps_extension_data_flag"},
    // ref_list_struct (8.3.6.12)
    {"refListStruct", "NumRefEntries", "num_ref_entries"},
    {"refListStruct", "StRefAtlasFrameFlag", "st_ref_atlas_frame_flag"},
    {"refListStruct", "AbsDeltaAfocSt", "abs_delta_afoc_st"},
    {"refListStruct", "StrafEntrySignFlag", "straf_entry_sign_flag"},
    {"refListStruct", "AfocLsbLt", "afoc_lsb_lt"},
    // asps_vdmc_extension (ISO/IEC 23090-29 8.3.6.1.3)
    {"aspsVdmcExtension", "AsveSubdivisionIterationCount", "asve_subdivision_iteration_count"},
    {"aspsVdmcExtension", "AsveLodAdaptiveSubdivisionFlag", "asve_lod_adaptive_subdivision_flag"},
    {"aspsVdmcExtension", "AsveEdgeBasedSubdivisionFlag", "asve_edge_based_subdivision_flag"},
    {"aspsVdmcExtension", "AsveSubdivisionMethod", "asve_subdivision_method"},
    {"aspsVdmcExtension", "AsveSubdivisionMinEdgeLength", "asve_subdivision_min_edge_length"},
    {"aspsVdmcExtension", "Asve1DDisplacementFlag", "asve_1d_displacement_flag"},
    {"aspsVdmcExtension", "AsveInterpolateSubdividedNormalsFlag",
     "asve_interpolate_subdivided_normals_flag"},
    {"aspsVdmcExtension", "AsveQuantizationParametersPresentFlag",
     "asve_quantization_parameters_present_flag"},
    {"aspsVdmcExtension", "AsveInverseQuantizationOffsetPresentFlag",
     "asve_inverse_quantization_offset_present_flag"},
    {"aspsVdmcExtension", "AsveDisplacementReferenceQPMinus49",
     "asve_displacement_reference_qp_minus49"},
    {"aspsVdmcExtension", "AsveTransformMethod", "asve_transform_method"},
    {"aspsVdmcExtension", "AsveLiftingOffsetPresentFlag", "asve_lifting_offset_present_flag"},
    {"aspsVdmcExtension", "AsveDirectionalLiftingPresentFlag",
     "asve_directional_lifting_present_flag"},
    {"aspsVdmcExtension", "AsveAttributeInformationPresentFlag",
     "asve_attribute_information_present_flag"},
    {"aspsVdmcExtension", "AsveConsistentAttributeFrameFlag",
     "asve_consistent_attribute_frame_flag"},
    {"aspsVdmcExtension", "AsveAttributeFrameSizeCount", "asve_attribute_frame_size_count"},
    {"aspsVdmcExtension", "AsveAttributeFrameWidth", "asve_attribute_frame_width"},
    {"aspsVdmcExtension", "AsveAttributeFrameHeight", "asve_attribute_frame_height"},
    {"aspsVdmcExtension", "AsveAttributeSubtextureEnabledFlag",
     "asve_attribute_subtexture_enabled_flag"},
    {"aspsVdmcExtension", "AsveDisplacementIdPresentFlag", "asve_displacement_id_present_flag"},
    {"aspsVdmcExtension", "AsveLodPatchesEnableFlag", "asve_lod_patches_enable_flag"},
    {"aspsVdmcExtension", "AsvePackingMethod", "asve_packing_method"},
    {"aspsVdmcExtension", "AsveProjectionTexcoordEnableFlag",
     "asve_projection_texcoord_enable_flag"},
    {"aspsVdmcExtension", "AsveProjectionTexcoordMappingAttributeIndexPresentFlag",
     "asve_projection_texcoord_mapping_attribute_index_present_flag"},
    {"aspsVdmcExtension", "AsveProjectionTexcoordMappingAttributeIndex",
     "asve_projection_texcoord_mapping_attribute_index"},
    {"aspsVdmcExtension", "AsveProjectionTexcoordOutputBitdepthMinus1",
     "asve_projection_texcoord_output_bit_depth_minus1"},
    {"aspsVdmcExtension", "AsveProjectionTexcoordBboxBiasEnableFlag",
     "asve_projection_texcoord_bbox_bias_enable_flag"},
    {"aspsVdmcExtension", "ProjectionTextCoordUpscaleFactorMinus1",
     "asve_projection_texcoord_upscale_factor_minus1"},
    {"aspsVdmcExtension", "AsveProjectionTexcoordLog2DownscaleFactor",
     "asve_projection_texcoord_log2_downscale_factor"},
    {"aspsVdmcExtension", "AsveProjectionRawTextcoordPresentFlag",
     "asve_projection_raw_texcoord_present_flag"},
    {"aspsVdmcExtension", "AsveProjectionRawTextcoordBitdepthMinus1",
     "asve_projection_raw_texcoord_bit_depth_minus1"},
    {"aspsVdmcExtension", "AsveVdmcVuiParametersPresentFlag",
     "asve_vdmc_vui_parameters_present_flag"},
    // vdmc_quantization_parameters and vdmc_lifting_transform_parameters (8.3.6.1.4, 8.3.6.1.5)
    {"vdmcQuantizationParameters", "VdmcLodQuantizationFlag", "vqp_lod_quantization_flag"},
    {"vdmcQuantizationParameters", "VdmcQuantizationParameters", "vqp_quantization_parameters"},
    {"vdmcQuantizationParameters", "VdmcLog2LodInverseScale", "vqp_log2_lod_inverse_scale"},
    {"vdmcQuantizationParameters", "VdmcLodDeltaQPValue",
     "vqp_lod_delta_quantization_parameter_value"},
    {"vdmcQuantizationParameters", "VdmcLodDeltaQPSign",
     "vqp_lod_delta_quantization_parameter_sign"},
    {"vdmcQuantizationParameters", "VdmcDirectQuantizationEnabledFlag",
     "vqp_direct_quantization_enabled_flag"},
    {"vdmcQuantizationParameters", "VdmcBitDepthOffset", "vqp_bit_depth_offset"},
    {"vdmcLiftingTransformParameters", "SkipUpdateFlag", "vltp_skip_update_flag"},
    {"vdmcLiftingTransformParameters", "AdaptiveUpdateWeightFlag",
     "vltp_adaptive_update_weight_flag"},
    {"vdmcLiftingTransformParameters", "ValenceUpdateWeightFlag",
     "vltp_valence_update_weight_flag"},
    {"vdmcLiftingTransformParameters", "LiftingUpdateWeightNumerator",
     "vltp_lifting_update_weight_numerator"},
    {"vdmcLiftingTransformParameters", "LiftingUpdateWeightDenominatorMinus1",
     "vltp_lifting_update_weight_denominator_minus1"},
    {"vdmcLiftingTransformParameters", "AdaptivePredictionWeightFlag",
     "vltp_adaptive_prediction_weight_flag"},
    {"vdmcLiftingTransformParameters", "LiftingPredictionWeightNumerator",
     "vltp_lifting_prediction_weight_numerator"},
    {"vdmcLiftingTransformParameters", "LiftingPredictionWeightDenominatorMinus1",
     "vltp_lifting_prediction_weight_denominator_minus1"},
    {"vdmcLiftingTransformParameters", "dirliftScale1", "vltp_directional_lifting_scale1"},
    {"vdmcLiftingTransformParameters", "dirliftDeltaScale2",
     "vltp_directional_lifting_delta_scale2"},
    {"vdmcLiftingTransformParameters", "dirliftDeltaScale3",
     "vltp_directional_lifting_delta_scale3"},
    {"vdmcLiftingTransformParameters", "dirliftScaleDeno",
     "vltp_directional_lifting_scale_denominator_minus1"},
    {"vdmcVuiParameters", "value", "vdmc_vui_one_submesh_per_independent_unit_attribute_flag"},
    {"vdmcVuiParameters", "VdmcVuiOneSubmeshPerIndependentUnitGeometryFlag",
     "vdmc_vui_one_submesh_per_independent_unit_geometry_flag"},
    // atlas_frame_parameter_set_rbsp (8.3.6.2.1)
    {"atlasFrameParameterSetRbsp", "AtlasFrameParameterSetId", "afps_atlas_frame_parameter_set_id"},
    {"atlasFrameParameterSetRbsp", "AtlasSequenceParameterSetId",
     "afps_atlas_sequence_parameter_set_id"},
    {"atlasFrameParameterSetRbsp", "OutputFlagPresentFlag", "afps_output_flag_present_flag"},
    {"atlasFrameParameterSetRbsp", "NumRefIdxDefaultActiveMinus1",
     "afps_num_ref_idx_default_active_minus1"},
    {"atlasFrameParameterSetRbsp", "AdditionalLtAfocLsbLen", "afps_additional_lt_afoc_lsb_len"},
    {"atlasFrameParameterSetRbsp", "LodModeEnableFlag", "afps_lod_mode_enabled_flag"},
    {"atlasFrameParameterSetRbsp", "Raw3dOffsetBitCountExplicitModeFlag",
     "afps_raw_3d_offset_bit_count_explicit_mode_flag"},
    {"atlasFrameParameterSetRbsp", "ExtensionFlag", "afps_extension_present_flag"},
    {"atlasFrameParameterSetRbsp", "MivExtensionFlag", "afps_miv_extension_present_flag"},
    {"atlasFrameParameterSetRbsp", "VmcExtensionFlag", "afps_vdmc_extension_present_flag"},
    {"atlasFrameParameterSetRbsp", "Extension6Bits", "afps_extension_6bits"},
    {"atlasFrameParameterSetRbsp", "zero", "afps_extension_data_flag"},
    // atlas_frame_tile_information (8.3.6.2.2); partition widths and heights are traced under one
    // name in the uniform and the explicit layout.
    {"atlasFrameTileInformation", "SingleTileInAtlasFrameFlag",
     "afti_single_tile_in_atlas_frame_flag"},
    {"atlasFrameTileInformation", "UniformPartitionSpacingFlag",
     "afti_uniform_partition_spacing_flag"},
    {"atlasFrameTileInformation", "partitionColumnWidthMinus1",
     "afti_partition_cols_width_minus1|afti_partition_column_width_minus1"},
    {"atlasFrameTileInformation", "partitionRowHeightMinus1",
     "afti_partition_rows_height_minus1|afti_partition_row_height_minus1"},
    {"atlasFrameTileInformation", "NumPartitionColumnsMinus1", "afti_num_partition_columns_minus1"},
    {"atlasFrameTileInformation", "NumPartitionRowsMinus1", "afti_num_partition_rows_minus1"},
    {"atlasFrameTileInformation", "SinglePartitionPerTileFlag",
     "afti_single_partition_per_tile_flag"},
    {"atlasFrameTileInformation", "NumTilesInAtlasFrameMinus1",
     "afti_num_tiles_in_atlas_frame_minus1"},
    {"atlasFrameTileInformation", "topLeft", "afti_top_left_partition_idx"},
    {"atlasFrameTileInformation", "bottomRightColumn", "afti_bottom_right_partition_column_offset"},
    {"atlasFrameTileInformation", "bottomRightRow", "afti_bottom_right_partition_row_offset"},
    {"atlasFrameTileInformation", "AuxiliaryVideoTileRowWidthMinus1",
     "afti_auxiliary_video_tile_row_width_minus1"},
    {"atlasFrameTileInformation", "AuxiliaryVideoTileRowHeight",
     "afti_auxiliary_video_tile_row_height"},
    {"atlasFrameTileInformation", "SignalledTileIdFlag", "afti_signalled_tile_id_flag"},
    {"atlasFrameTileInformation", "afti.setSignalledTileIdLengthMinus1",
     "afti_signalled_tile_id_length_minus1"},
    {"atlasFrameTileInformation", "_tilIndexToID[ i ]", "afti_tile_id"},
    // afps_vdmc_extension and its parts (ISO/IEC 23090-29 8.3.6.2.3 to 8.3.6.2.5)
    {"afpsVdmcExtension", "AfveOverridenFlag", "afve_overriden_flag"},
    {"afpsVdmcExtension", "AfveSubdivisionIterationCountPresentFlag",
     "afve_subdivision_iteration_count_present_flag"},
    {"afpsVdmcExtension", "afveSubdivisionIterationCount", "afve_subdivision_iteration_count"},
    {"afpsVdmcExtension", "AfveTransformMethodPresentFlag", "afve_transform_method_present_flag"},
    {"afpsVdmcExtension", "AfveSubdivisionMethodPresentFlag",
     "afve_subdivision_method_present_flag"},
    {"afpsVdmcExtension", "AfveQuantizationParametersPresentFlag",
     "afve_quantization_parameters_present_flag"},
    {"afpsVdmcExtension", "AfveTransformParametersPresentFlag",
     "afve_transform_parameters_present_flag"},
    {"afpsVdmcExtension", "afveLodAdaptiveSubdivisionFlag", "afve_lod_adaptive_subdivision_flag"},
    {"afpsVdmcExtension", "afveSubdivisionMethod", "afve_subdivision_method"},
    {"afpsVdmcExtension", "AfveEdgeBasedSubdivisionFlag", "afve_edge_based_subdivision_flag"},
    {"afpsVdmcExtension", "AfveSubdivisionMinEdgeLength", "afve_subdivision_min_edge_length"},
    {"afpsVdmcExtension", "afveTransformMethod", "afve_transform_method"},
    {"afpsVdmcExtension", "afveConsistentTilingAttributeFlag",
     "afve_consistent_tiling_across_attributes_flag"},
    {"afpsVdmcExtension", "refAttrIdx", "afve_reference_attribute_idx"},
    {"afpsVdmcExtension", "ProjectionTextcoordPresentFlag",
     "afve_projection_texcoord_present_flag"},
    {"afpsVdmcExtension", "ProjectionTextcoordWidth", "afve_projection_texcoord_width"},
    {"afpsVdmcExtension", "ProjectionTextcoordHeight", "afve_projection_texcoord_height"},
    {"afpsVdmcExtension", "ProjectionTextcoordGutter", "afve_projection_texcoord_gutter"},
    {"atlasFrameTileAttributeInformation", "SingleTileInAtlasFrameFlag",
     "aftai_single_tile_in_atlas_frame_flag"},
    {"atlasFrameTileAttributeInformation", "UniformPartitionSpacingFlag",
     "aftai_uniform_partition_spacing_flag"},
    {"atlasFrameTileAttributeInformation", "partitionColumnWidthMinus1",
     "aftai_partition_cols_width_minus1|aftai_partition_column_width_minus1"},
    {"atlasFrameTileAttributeInformation", "partitionRowHeightMinus1",
     "aftai_partition_rows_height_minus1|aftai_partition_row_height_minus1"},
    {"atlasFrameTileAttributeInformation", "NumPartitionColumnsMinus1",
     "aftai_num_partition_columns_minus1"},
    {"atlasFrameTileAttributeInformation", "NumPartitionRowsMinus1",
     "aftai_num_partition_rows_minus1"},
    {"atlasFrameTileAttributeInformation", "SinglePartitionPerTileFlag",
     "aftai_single_partition_per_tile_flag"},
    {"atlasFrameTileAttributeInformation", "NumTilesInAtlasFrameMinus1",
     "aftai_num_tiles_in_atlas_frame_minus1"},
    {"atlasFrameTileAttributeInformation", "topLeft", "aftai_top_left_partition_idx"},
    {"atlasFrameTileAttributeInformation", "bottomRightColumn",
     "aftai_bottom_right_partition_column_offset"},
    {"atlasFrameTileAttributeInformation", "bottomRightRow",
     "aftai_bottom_right_partition_row_offset"},
    {"atlasFrameTileAttributeInformation", "NalTilePresentFlag", "aftai_nal_tile_present_flag"},
    {"atlasFrameTileAttributeInformation", "SignalledTileIdFlag", "aftai_signalled_tile_id_flag"},
    {"atlasFrameTileAttributeInformation", "aftai.setSignalledTileIdLengthMinus1",
     "aftai_signalled_tile_id_length_minus1"},
    {"atlasFrameTileAttributeInformation", "_tilIndexToID[ i ]", "aftai_tile_id"},
    {"atlasFrameMeshInformation", "NumSubmeshesInAtlasFrameMinus1",
     "afmi_num_submeshes_in_atlas_frame_minus1"},
    {"atlasFrameMeshInformation", "SignalledSubmeshIdFlag", "afmi_signalled_submesh_id_flag"},
    {"atlasFrameMeshInformation", "SignalledSubmeshIdDeltaLength",
     "afmi_signalled_submesh_id_delta_length"},
    {"atlasFrameMeshInformation", "SubmeshId", "afmi_submesh_id"},
    // atlas_tile_header (8.3.6.11)
    {"atlasTileHeader", "NoOutputOfPriorAtlasFramesFlag",
     "ath_no_output_of_prior_atlas_frames_flag"},
    {"atlasTileHeader", "AtlasFrameParameterSetId", "ath_atlas_frame_parameter_set_id"},
    {"atlasTileHeader", "AtlasAdaptationParameterSetId", "ath_atlas_adaptation_parameter_set_id"},
    {"atlasTileHeader", "AtlasTileHeaderId", "ath_id"},
    {"atlasTileHeader", "Type", "ath_type"},
    {"atlasTileHeader", "AtlasOutputFlag", "ath_atlas_output_flag"},
    {"atlasTileHeader", "AtlasFrmOrderCntLsb", "ath_atlas_frm_order_cnt_lsb"},
    {"atlasTileHeader", "RefAtlasFrameListSpsFlag", "ath_ref_atlas_frame_list_asps_flag"},
    {"atlasTileHeader", "RefAtlasFrameListIdx", "ath_ref_atlas_frame_list_idx"},
    {"atlasTileHeader", "AdditionalAfocLsbPresentFlag", "ath_additional_afoc_lsb_present_flag"},
    {"atlasTileHeader", "AdditionalAfocLsbVal", "ath_additional_afoc_lsb_val"},
    {"atlasTileHeader", "PosMinDQuantizer", "ath_pos_min_d_quantizer"},
    {"atlasTileHeader", "PosDeltaMaxDQuantizer", "ath_pos_delta_max_d_quantizer"},
    {"atlasTileHeader", "PatchSizeXinfoQuantizer", "ath_patch_size_x_info_quantizer"},
    {"atlasTileHeader", "PatchSizeYinfoQuantizer", "ath_patch_size_y_info_quantizer"},
    {"atlasTileHeader", "Raw3dOffsetAxisBitCountMinus1", "ath_raw_3d_offset_axis_bit_count_minus1"},
    {"atlasTileHeader", "NumRefIdxActiveOverrideFlag", "ath_num_ref_idx_active_override_flag"},
    {"atlasTileHeader", "NumRefIdxActiveMinus1", "ath_num_ref_idx_active_minus1"},
    // The patch mode. The model leaves meshpatchDataUnit open, so the next mode is traced inside
    // it; after the other patch kinds it is traced in vdmcAtlasTileDataUnit(<tile type>).
    {"*", "PatchMode", "atdu_patch_mode"},
    // mesh_patch_data_unit (8.3.7.3). The model traces the three values of an inverse
    // quantization offset under one name.
    {"meshpatchDataUnit", "MduSubmeshId", "mdu_submesh_id"},
    {"meshpatchDataUnit", "MduDisplId", "mdu_displacement_id"},
    {"meshpatchDataUnit", "MduLoDIdx", "mdu_lod_idx"},
    {"meshpatchDataUnit", "MduGeometry2dPosX", "mdu_geometry_2d_pos_x"},
    {"meshpatchDataUnit", "MduGeometry2dPosY", "mdu_geometry_2d_pos_y"},
    {"meshpatchDataUnit", "MduGeometry2dSizeXMinus1", "mdu_geometry_2d_size_x_minus1"},
    {"meshpatchDataUnit", "MduGeometry2dSizeYMinus1", "mdu_geometry_2d_size_y_minus1"},
    {"meshpatchDataUnit", "MduParametersOverrideFlag", "mdu_parameters_override_flag"},
    {"meshpatchDataUnit", "MduSubdivisionIterationCountPresentFlag",
     "mdu_subdivision_iteration_count_present_flag"},
    {"meshpatchDataUnit", "MduSubdivisionIterationCount", "mdu_subdivision_iteration_count"},
    {"meshpatchDataUnit", "MduTransformMethodPresentFlag", "mdu_transform_method_present_flag"},
    {"meshpatchDataUnit", "MduSubdivisionMethodPresentFlag", "mdu_subdivision_method_present_flag"},
    {"meshpatchDataUnit", "MduQuantizationPresentFlag", "mdu_quantization_present_flag"},
    {"meshpatchDataUnit", "MduTransformParametersPresentFlag",
     "mdu_transform_parameters_present_flag"},
    {"meshpatchDataUnit", "MduLodAdaptiveSubdivisionFlag", "mdu_lod_adaptive_subdivision_flag"},
    {"meshpatchDataUnit", "MduSubdivisionMethod", "mdu_subdivision_method"},
    {"meshpatchDataUnit", "MduEdgeBasedSubdivisionFlag", "mdu_edge_based_subdivision_flag"},
    {"meshpatchDataUnit", "MduSubdivisionMinEdgeLength", "mdu_subdivision_min_edge_length"},
    {"meshpatchDataUnit", "MduInverseQuantizationOffsetEnableFlag",
     "mdu_inverse_quantization_offset_enable_flag"},
    {"meshpatchDataUnit", "IQOffsetValues",
     "mdu_iq_offset_sign|mdu_iq_offset_first_precision|mdu_iq_offset_second_precision"},
    {"meshpatchDataUnit", "MduDisplacementCoordinateSystem", "mdu_displacement_coordinate_system"},
    {"meshpatchDataUnit", "MduTransformMethod", "mdu_transform_method"},
    {"meshpatchDataUnit", "MduLiftingOffsetPresentFlag", "mdu_lifting_offset_present_flag"},
    {"meshpatchDataUnit", "LiftingOffsetValuesNumerator", "mdu_lifting_offset_values_numerator"},
    {"meshpatchDataUnit", "LiftingOffsetValuesDenominatorMinus1",
     "mdu_lifting_offset_values_denominator_minus1"},
    {"meshpatchDataUnit", "MduDirectionalLiftingPresentFlag",
     "mdu_directional_lifting_present_flag"},
    {"meshpatchDataUnit", "MduDirectionalLiftingMeanNum", "mdu_directional_lifting_mean_num"},
    {"meshpatchDataUnit", "MduDirectionalLiftingMeanDenoMinus1",
     "mdu_directional_lifting_mean_deno_minus1"},
    {"meshpatchDataUnit", "MduDirectionalLiftingStdNum", "mdu_directional_lifting_std_num"},
    {"meshpatchDataUnit", "MduDirectionalLiftingStdDenoMinus1",
     "mdu_directional_lifting_std_deno_minus1"},
    {"meshpatchDataUnit", "MduBlockCount", "mdu_block_count"},
    {"meshpatchDataUnit", "MduLastPosInBlock", "mdu_last_pos_in_block"},
    {"meshpatchDataUnit", "MduAttributes2dPosX", "mdu_attributes_2d_pos_x"},
    {"meshpatchDataUnit", "MduAttributes2dPosY", "mdu_attributes_2d_pos_y"},
    {"meshpatchDataUnit", "MduAttributes2dSizeXMinus1", "mdu_attributes_2d_size_x_minus1"},
    {"meshpatchDataUnit", "MduAttributes2dSizeYMinus1", "mdu_attributes_2d_size_y_minus1"},
    // merge_mesh_patch_data_unit (8.3.7.5)
    {"mergeMeshpatchDataUnit", "MmduRefIndex", "mmdu_ref_index"},
    {"mergeMeshpatchDataUnit", "MmduSubdivisionIterationCountPresentFlag",
     "mmdu_subdivision_iteration_count_present_flag"},
    {"mergeMeshpatchDataUnit", "MmduSubdivisionIterationCount", "mmdu_subdivision_iteration_count"},
    {"mergeMeshpatchDataUnit", "MmduInverseQuantizationOffsetEnableFlag",
     "mmdu_inverse_quantization_offset_enable_flag"},
    {"mergeMeshpatchDataUnit", "IQOffsetValues0", "mmdu_iq_offset_sign"},
    {"mergeMeshpatchDataUnit", "IQOffsetValues1", "mmdu_iq_offset_first_precision"},
    {"mergeMeshpatchDataUnit", "IQOffsetValues2", "mmdu_iq_offset_second_precision"},
    {"mergeMeshpatchDataUnit", "MmduLiftingOffsetPresentFlag", "mmdu_lifting_offset_present_flag"},
    {"mergeMeshpatchDataUnit", "LiftingOffsetDeltaValuesNumerator",
     "mmdu_lifting_offset_delta_values_numerator"},
    {"mergeMeshpatchDataUnit", "LiftingOffsetDeltaValuesDenominator",
     "mmdu_lifting_offset_delta_values_denominator"},
    {"mergeMeshpatchDataUnit", "MmduEnableDirectionalLiftingFlag",
     "mmdu_directional_lifting_present_flag"},
    {"mergeMeshpatchDataUnit", "MmduDirectionalLiftingDeltaMeanNum",
     "mmdu_directional_lifting_delta_mean_num"},
    {"mergeMeshpatchDataUnit", "MmduDirectionalLiftingDeltaMeanDeno",
     "mmdu_directional_lifting_delta_mean_deno"},
    {"mergeMeshpatchDataUnit", "MmduDirectionalLiftingDeltaStdNum",
     "mmdu_directional_lifting_delta_std_num"},
    {"mergeMeshpatchDataUnit", "MmduDirectionalLiftingDeltaStdDeno",
     "mmdu_directional_lifting_delta_std_deno"},
    {"mergeMeshpatchDataUnit", "MmduTextureProjectionPresentFlag",
     "mmdu_texture_projection_present_flag"},
    // inter_mesh_patch_data_unit (8.3.7.6)
    {"interMeshpatchDataUnit", "ImduRefIndex", "imdu_ref_index"},
    {"interMeshpatchDataUnit", "ImduPatchIndex", "imdu_patch_index"},
    {"interMeshpatchDataUnit", "ImduLoDIdx", "imdu_lod_idx"},
    {"interMeshpatchDataUnit", "Imdu2dDeltaPosX", "imdu_2d_delta_pos_x"},
    {"interMeshpatchDataUnit", "Imdu2dDeltaPosY", "imdu_2d_delta_pos_y"},
    {"interMeshpatchDataUnit", "Imdu2dDeltaSizeX", "imdu_2d_delta_size_x"},
    {"interMeshpatchDataUnit", "Imdu2dDeltaSizeY", "imdu_2d_delta_size_y"},
    {"interMeshpatchDataUnit", "ImduSubdivisionIterationCountPresentFlag",
     "imdu_subdivision_iteration_count_present_flag"},
    {"interMeshpatchDataUnit", "ImduSubdivisionIterationCount", "imdu_subdivision_iteration_count"},
    {"interMeshpatchDataUnit", "ImduInverseQuantizationOffsetEnableFlag",
     "imdu_inverse_quantization_offset_enable_flag"},
    {"interMeshpatchDataUnit", "IQOffsetValues",
     "imdu_iq_offset_sign|imdu_iq_offset_first_precision|imdu_iq_offset_second_precision"},
    {"interMeshpatchDataUnit", "ImduTransformParametersPresentFlag",
     "imdu_transform_parameters_present_flag"},
    {"interMeshpatchDataUnit", "ImduTransformMethodPresentFlag",
     "imdu_transform_method_present_flag"},
    {"interMeshpatchDataUnit", "ImduTransformMethod", "imdu_transform_method"},
    {"interMeshpatchDataUnit", "ImduLiftingOffsetPresentFlag", "imdu_lifting_offset_present_flag"},
    {"interMeshpatchDataUnit", "LiftingOffsetDeltaValuesNumerator",
     "imdu_lifting_offset_delta_values_numerator"},
    {"interMeshpatchDataUnit", "LiftingOffsetDeltaValuesDenominator",
     "imdu_lifting_offset_delta_values_denominator"},
    {"interMeshpatchDataUnit", "ImduDirectionalLiftingPresentFlag",
     "imdu_directional_lifting_present_flag"},
    {"interMeshpatchDataUnit", "ImduDirectionalLiftingDeltaMeanNum",
     "imdu_directional_lifting_delta_mean_num"},
    {"interMeshpatchDataUnit", "ImduDirectionalLiftingDeltaMeanDeno",
     "imdu_directional_lifting_delta_mean_deno"},
    {"interMeshpatchDataUnit", "ImduDirectionalLiftingDeltaStdNum",
     "imdu_directional_lifting_delta_std_num"},
    {"interMeshpatchDataUnit", "ImduDirectionalLiftingDeltaStdDeno",
     "imdu_directional_lifting_delta_std_deno"},
    {"interMeshpatchDataUnit", "ProjectionTextcoordPresentFlag",
     "imdu_texture_projection_present_flag"},
    {"interMeshpatchDataUnit", "ImduDeltaBlockCount", "imdu_delta_block_count"},
    {"interMeshpatchDataUnit", "ImduDeltaLastPosInBlock", "imdu_delta_last_pos_in_block"},
    // The texture projection structures (8.3.7.11 and following); none of the 13 streams has one.
    {"textureProjectionInformation", "FaceIdPresentFlag", "tpi_face_id_present_flag"},
    {"textureProjectionInformation", "FrameUpscaleMinus1", "tpi_frame_upscale_minus1"},
    {"textureProjectionInformation", "FrameDownscale", "tpi_frame_downscale"},
    {"textureProjectionInformation", "SubpatchCountMinus1", "tpi_subpatch_count_minus1"},
    {"textureProjectionInformation", "SubpatchRawEnableFlag", "tpi_subpatch_raw_enable_flag"},
    {"textureProjectionInformation", "FaceId2SubpatchIdx", "tpi_face_id2subpatch_idx"},
    {"textureProjectionInformation", "SubpatchRawPresentFlag", "tpi_subpatch_raw_present_flag"},
    {"textureProjectionInterInformation", "FaceIdPresentFlag", "tpii_face_id_present_flag"},
    {"textureProjectionInterInformation", "FrameUpscaleMinus1", "tpii_frame_upscale_minus1"},
    {"textureProjectionInterInformation", "FrameDownscale", "tpii_frame_downscale"},
    {"textureProjectionInterInformation", "SubpatchCountMinus1", "tpii_subpatch_count_minus1"},
    {"textureProjectionInterInformation", "SubpatchInterEnableFlag",
     "tpii_subpatch_inter_enable_flag"},
    {"textureProjectionInterInformation", "SubpatchRawEnableFlag", "tpii_subpatch_raw_enable_flag"},
    {"textureProjectionInterInformation", "FaceId2SubpatchIdx", "tpii_face_id2subpatch_idx"},
    {"textureProjectionInterInformation", "UpdateFlag", "tpii_update_flag"},
    {"textureProjectionInterInformation", "SubpatchRawPresentFlag",
     "tpii_subpatch_raw_present_flag"},
    {"textureProjectionMergeInformation", "SubpatchMergePresentFlag",
     "tpmi_subpatch_merge_present_flag"},
    {"textureProjectionMergeInformation", "SubpatchCountMinus1", "tpmi_subpatch_count_minus1"},
    {"subpatchInformation", "ProjectionId", "si_projection_id"},
    {"subpatchInformation", "OrientationId", "si_orientation_id"},
    {"subpatchInformation", "2dPosX", "si_2d_pos_x"},
    {"subpatchInformation", "2dPosY", "si_2d_pos_y"},
    {"subpatchInformation", "PosBiasX", "si_2d_pos_bias_x"},
    {"subpatchInformation", "PosBiasY", "si_2d_pos_bias_y"},
    {"subpatchInformation", "2dSizeXMinus1", "si_2d_size_x_minus1"},
    {"subpatchInformation", "2dSizeYMinus1", "si_2d_size_y_minus1"},
    {"subpatchInformation", "ScalePresentFlag", "si_scale_present_flag"},
    {"subpatchInformation", "SubpatchScale", "si_subpatch_scale"},
    {"subpatchRawInformation", "NumRawUVMinus1", "sri_num_raw_uv_minus1"},
    {"subpatchRawInformation", "Ucoord", "sri_u_coord"},
    {"subpatchRawInformation", "Vcoord", "sri_v_coord"},
    {"subpatchInterInformation", "SubpatchIdxDiff", "sii_subpatch_idx_diff"},
    {"subpatchInterInformation", "2dPosXDelta", "sii_2d_pos_x_delta"},
    {"subpatchInterInformation", "2dPosYDelta", "sii_2d_pos_y_delta"},
    {"subpatchInterInformation", "PosBiasXDelta", "sii_2d_pos_bias_x_delta"},
    {"subpatchInterInformation", "PosBiasYDelta", "sii_2d_pos_bias_y_delta"},
    {"subpatchInterInformation", "2dSizeXDelta", "sii_2d_size_x_delta"},
    {"subpatchInterInformation", "2dSizeYDelta", "sii_2d_size_y_delta"},
    {"subpatchMergeInformation", "SubpatchIdx", "smi_subpatch_idx"},
    {"subpatchMergeInformation", "2dPosXDelta", "smi_2d_pos_x_delta"},
    {"subpatchMergeInformation", "2dPosYDelta", "smi_2d_pos_y_delta"},
    {"subpatchMergeInformation", "PosBiasXDelta", "smi_2d_pos_bias_x_delta"},
    {"subpatchMergeInformation", "PosBiasYDelta", "smi_2d_pos_bias_y_delta"},
    {"subpatchMergeInformation", "2dSizeXDelta", "smi_2d_size_x_delta"},
    {"subpatchMergeInformation", "2dSizeYDelta", "smi_2d_size_y_delta"},
    // Alignment: the model traces one line per bit, coded_elements() splits ours to match.
    {"byteAlignment", "one", "alignment_bit_equal_to_one"},
    {"byteAlignment", "zero", "alignment_bit_equal_to_zero"},
    {"rbspTrailingBits", "one", "rbsp_stop_one_bit"},
    {"rbspTrailingBits", "zero", "rbsp_alignment_zero_bit"},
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

// Failures of a comparison as test failures; trace names without a rule as one more.
void report(const Comparison& c, const std::string& context) {
  for (const auto& f : c.failures) ADD_FAILURE() << f;
  if (!c.unmapped.empty()) {
    std::string list;
    for (const auto& u : c.unmapped) list += (list.empty() ? "" : ", ") + u;
    ADD_FAILURE() << context << ": trace names missing from the name table (scope/name): " << list;
  }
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

// d) A V3C_AD unit against its v3cUnitPayload(V3C_AD) block. Positions restart in the trace at
// each NAL unit: the sample-stream NAL header and every ssnu_nal_unit_size (AD_NALUSIZE) end
// where the unit starting at its v3c_unit_header puts them, the NAL unit header and the RBSP
// count from the first byte of the NAL unit, that is from the end of its size field.
void compare_atlas_unit(const TraceBlock& block, const RecordedGroup& group, uint64_t unit_start,
                        const std::string& context) {
  const std::string ctx = context + " atlas sub-bitstream";
  std::map<std::string, uint64_t> nal_start;  // by nal_units[k] path
  std::vector<RecordedElement> payload;
  for (const auto& e : group.elements) {
    if (e.within("v3c_unit_header") || e.path == group.scope) continue;  // b), a)
    // Our Reader reports each emulation_prevention_three_byte of a NAL unit as an element after
    // its RBSP. How the model positions a NAL unit's trace around one is unknown: none of the 13
    // streams' atlas units has one. Report it rather than guess.
    if (e.base == "emulation_prevention_three_byte") {
      ADD_FAILURE() << ctx << ": " << describe(e)
                    << ": positions after an emulation prevention byte are not compared yet";
      continue;
    }
    if (e.base == "ssnu_nal_unit_size" && e.within("nal_units"))
      nal_start[e.path_to("nal_units")] = e.end();
    payload.push_back(e);
  }
  const auto origin = [&nal_start, unit_start](const RecordedElement& e) {
    if (!e.within("nal_units") || e.base == "ssnu_nal_unit_size") return unit_start;
    const auto it = nal_start.find(e.path_to("nal_units"));
    return it == nal_start.end() ? unit_start : it->second;
  };
  const auto ours = v3c::test::tm::coded_elements(payload);
  const auto trace = block.elements_within("v3cUnitPayload(V3C_AD)");
  EXPECT_FALSE(trace.empty()) << ctx;
  size_t nal_units = 0;
  for (const auto& t : trace)
    if (t.name == "AD_NALUSIZE") ++nal_units;
  EXPECT_EQ(nal_units, nal_start.size()) << ctx << ": NAL units";
  CompareOptions o;
  o.context = ctx;
  o.names = kAtlasNames;
  o.origin = origin;
  o.max_failures = 10;
  report(v3c::test::tm::compare_elements(trace, ours, o), ctx);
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

    if (parsed.types[i] == v3c::V3C_AD) {
      compare_atlas_unit(block, group, unit_start, context);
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
