// The coding tools an HEVC sub-bitstream enables beyond those of version 1 (range, screen
// content coding, multilayer and 3-D extensions), read from its parameter sets, so that a
// decoder lacking one can refuse the stream instead of decoding it wrongly.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c {

// The tools the SPS and PPS NAL units among `nal_units` enable, by name (e.g.
// "palette_mode", "adaptive_colour_transform"), each once, in a fixed order. Each NAL unit is
// given from its 2-byte header on, emulation prevention included. A parameter set that cannot
// be read fails `status`; the tools found until then are returned.
//
// The names, in their order (the element that enables each, ITU-T H.265):
//   range_extension                   sps_range_extension_flag or pps_range_extension_flag
//   transform_skip_rotation           transform_skip_rotation_enabled_flag
//   transform_skip_context            transform_skip_context_enabled_flag
//   implicit_rdpcm                    implicit_rdpcm_enabled_flag
//   explicit_rdpcm                    explicit_rdpcm_enabled_flag
//   extended_precision_processing     extended_precision_processing_flag
//   intra_smoothing_disabled          intra_smoothing_disabled_flag
//   high_precision_offsets            high_precision_offsets_enabled_flag
//   persistent_rice_adaptation        persistent_rice_adaptation_enabled_flag
//   cabac_bypass_alignment            cabac_bypass_alignment_enabled_flag
//   large_transform_skip              log2_max_transform_skip_block_size_minus2 > 0
//   cross_component_prediction        cross_component_prediction_enabled_flag
//   chroma_qp_offset_list             chroma_qp_offset_list_enabled_flag
//   sao_offset_scaling                log2_sao_offset_scale_luma or _chroma > 0
//   multilayer_extension              sps_ or pps_multilayer_extension_flag
//   3d_extension                      sps_ or pps_3d_extension_flag
//   scc_extension                     sps_ or pps_scc_extension_flag
//   intra_block_copy                  sps_ or pps_curr_pic_ref_enabled_flag
//   palette_mode                      palette_mode_enabled_flag
//   adaptive_colour_transform         residual_adaptive_colour_transform_enabled_flag
//   motion_vector_resolution_control  motion_vector_resolution_control_idc > 0
//   intra_boundary_filtering_disabled intra_boundary_filtering_disabled_flag
//   extension_data                    sps_ or pps_extension_4bits > 0 (extensions of a later
//                                     edition, not understood here)
std::vector<std::string> hevc_tools_enabled(std::span<const std::span<const uint8_t>> nal_units,
                                            Status& status, const Limits& limits = {});

// The profile of the first SPS of layer 0 among `nal_units` (same form as above).
struct HevcProfile {
  bool found = false;  // there is such an SPS
  uint8_t general_profile_space = 0;
  bool general_tier_flag = false;
  uint8_t general_profile_idc = 0;
  // general_profile_idc, or when it is 0 the first j with general_profile_compatibility_flag[j]
  uint8_t profile_idc = 0;
  uint8_t general_level_idc = 0;  // 30 times the level number
  uint32_t chroma_format_idc = 0;
  unsigned bit_depth_luma = 0;
  unsigned bit_depth_chroma = 0;
  const char* profile_name = nullptr;  // of profile_idc, e.g. "Screen Content Coding Extensions"
};
HevcProfile hevc_profile(std::span<const std::span<const uint8_t>> nal_units, Status& status,
                         const Limits& limits = {});

}  // namespace v3c
