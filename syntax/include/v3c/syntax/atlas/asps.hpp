// atlas_sequence_parameter_set_rbsp (ISO/IEC 23090-5 8.3.6.1.1), with its V-PCC and V-DMC
// extensions; the MIV extension is recognised and kept as bits.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/asps_vdmc_extension.hpp"
#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/atlas/ref_list_struct.hpp"
#include "v3c/syntax/atlas/vpcc_extensions.hpp"
#include "v3c/syntax/atlas/vui_parameters.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct AtlasSequenceParameterSet {
  uint32_t asps_atlas_sequence_parameter_set_id = 0;
  uint32_t asps_frame_width = 0;
  uint32_t asps_frame_height = 0;
  uint8_t asps_geometry_3d_bit_depth_minus1 = 0;
  uint8_t asps_geometry_2d_bit_depth_minus1 = 0;
  uint32_t asps_log2_max_atlas_frame_order_cnt_lsb_minus4 = 0;
  uint32_t asps_max_dec_atlas_frame_buffering_minus1 = 0;
  bool asps_long_term_ref_atlas_frames_flag = false;
  uint32_t asps_num_ref_atlas_frame_lists_in_asps = 0;
  std::vector<RefListStruct> ref_lists;
  bool asps_use_eight_orientations_flag = false;
  bool asps_extended_projection_enabled_flag = false;
  uint32_t asps_max_number_projections_minus1 = 5;
  bool asps_normal_axis_limits_quantization_enabled_flag = false;
  bool asps_normal_axis_max_delta_value_enabled_flag = false;
  bool asps_patch_precedence_order_flag = false;
  uint8_t asps_log2_patch_packing_block_size = 0;
  bool asps_patch_size_quantizer_present_flag = false;
  uint8_t asps_map_count_minus1 = 0;
  bool asps_pixel_deinterleaving_enabled_flag = false;
  std::vector<uint8_t> asps_map_pixel_deinterleaving_flag;
  bool asps_raw_patch_enabled_flag = false;
  bool asps_eom_patch_enabled_flag = false;
  uint8_t asps_eom_fix_bit_count_minus1 = 0;
  bool asps_auxiliary_video_enabled_flag = false;
  bool asps_plr_enabled_flag = false;
  PlrInformation plr;
  bool asps_vui_parameters_present_flag = false;
  VuiParameters vui;
  bool asps_extension_present_flag = false;
  bool asps_vpcc_extension_present_flag = false;
  bool asps_miv_extension_present_flag = false;
  bool asps_vdmc_extension_present_flag = false;
  uint8_t asps_extension_5bits = 0;
  AspsVpccExtension vpcc;
  std::vector<uint8_t> asps_miv_extension_bits;  // not parsed: the bits up to the trailing bits
  AspsVdmcExtension vdmc;
  std::vector<uint8_t> asps_extension_data_flag;

  unsigned afoc_lsb_bits() const {
    return static_cast<unsigned>(asps_log2_max_atlas_frame_order_cnt_lsb_minus4) + 4;
  }
};

template <class V, class A>
Status atlas_sequence_parameter_set_rbsp(V& v, A& a);

}  // namespace v3c
