#include "v3c/syntax/video/hevc_tools.hpp"

#include <array>
#include <cstddef>

#include "v3c/syntax/video/hevc_parameter_sets.hpp"

namespace v3c {

namespace {

enum Tool : size_t {
  range_extension,
  transform_skip_rotation,
  transform_skip_context,
  implicit_rdpcm,
  explicit_rdpcm,
  extended_precision_processing,
  intra_smoothing_disabled,
  high_precision_offsets,
  persistent_rice_adaptation,
  cabac_bypass_alignment,
  large_transform_skip,
  cross_component_prediction,
  chroma_qp_offset_list,
  sao_offset_scaling,
  multilayer_extension,
  extension_3d,
  scc_extension,
  intra_block_copy,
  palette_mode,
  adaptive_colour_transform,
  motion_vector_resolution_control,
  intra_boundary_filtering_disabled,
  extension_data,
  kToolCount
};

constexpr std::array<const char*, kToolCount> kToolNames = {"range_extension",
                                                            "transform_skip_rotation",
                                                            "transform_skip_context",
                                                            "implicit_rdpcm",
                                                            "explicit_rdpcm",
                                                            "extended_precision_processing",
                                                            "intra_smoothing_disabled",
                                                            "high_precision_offsets",
                                                            "persistent_rice_adaptation",
                                                            "cabac_bypass_alignment",
                                                            "large_transform_skip",
                                                            "cross_component_prediction",
                                                            "chroma_qp_offset_list",
                                                            "sao_offset_scaling",
                                                            "multilayer_extension",
                                                            "3d_extension",
                                                            "scc_extension",
                                                            "intra_block_copy",
                                                            "palette_mode",
                                                            "adaptive_colour_transform",
                                                            "motion_vector_resolution_control",
                                                            "intra_boundary_filtering_disabled",
                                                            "extension_data"};

using ToolSet = std::array<bool, kToolCount>;

void add_sps_tools(const HevcSps& s, ToolSet& t) {
  t[range_extension] |= s.sps_range_extension_flag;
  const auto& r = s.range;
  t[transform_skip_rotation] |= r.transform_skip_rotation_enabled_flag;
  t[transform_skip_context] |= r.transform_skip_context_enabled_flag;
  t[implicit_rdpcm] |= r.implicit_rdpcm_enabled_flag;
  t[explicit_rdpcm] |= r.explicit_rdpcm_enabled_flag;
  t[extended_precision_processing] |= r.extended_precision_processing_flag;
  t[intra_smoothing_disabled] |= r.intra_smoothing_disabled_flag;
  t[high_precision_offsets] |= r.high_precision_offsets_enabled_flag;
  t[persistent_rice_adaptation] |= r.persistent_rice_adaptation_enabled_flag;
  t[cabac_bypass_alignment] |= r.cabac_bypass_alignment_enabled_flag;
  t[multilayer_extension] |= s.sps_multilayer_extension_flag;
  t[extension_3d] |= s.sps_3d_extension_flag;
  t[scc_extension] |= s.sps_scc_extension_flag;
  const auto& c = s.scc;
  t[intra_block_copy] |= c.sps_curr_pic_ref_enabled_flag;
  t[palette_mode] |= c.palette_mode_enabled_flag;
  t[motion_vector_resolution_control] |= c.motion_vector_resolution_control_idc != 0;
  t[intra_boundary_filtering_disabled] |= c.intra_boundary_filtering_disabled_flag;
  t[extension_data] |= s.sps_extension_4bits != 0;
}

void add_pps_tools(const HevcPps& p, ToolSet& t) {
  t[range_extension] |= p.pps_range_extension_flag;
  const auto& r = p.range;
  t[large_transform_skip] |= r.log2_max_transform_skip_block_size_minus2 > 0;
  t[cross_component_prediction] |= r.cross_component_prediction_enabled_flag;
  t[chroma_qp_offset_list] |= r.chroma_qp_offset_list_enabled_flag;
  t[sao_offset_scaling] |= r.log2_sao_offset_scale_luma > 0 || r.log2_sao_offset_scale_chroma > 0;
  t[multilayer_extension] |= p.pps_multilayer_extension_flag;
  t[extension_3d] |= p.pps_3d_extension_flag;
  t[scc_extension] |= p.pps_scc_extension_flag;
  t[intra_block_copy] |= p.scc.pps_curr_pic_ref_enabled_flag;
  t[adaptive_colour_transform] |= p.scc.residual_adaptive_colour_transform_enabled_flag;
  t[extension_data] |= p.pps_extension_4bits != 0;
}

// Reads the NAL units in order, each within `limits`, calling `on` for each; stops at the first
// that fails.
template <class On>
Status for_each_parameter_set(std::span<const std::span<const uint8_t>> nal_units,
                              const Limits& limits, On on) {
  HevcParameterSets sets;
  for (const auto& nal : nal_units) {
    HevcNalUnitInfo info;
    TRY(read_hevc_nal_unit(nal, 0, sets, info, nullptr, limits));
    if (on(info)) break;
  }
  return {};
}

}  // namespace

std::vector<std::string> hevc_tools_enabled(std::span<const std::span<const uint8_t>> nal_units,
                                            Status& status, const Limits& limits) {
  ToolSet tools{};
  status = for_each_parameter_set(nal_units, limits, [&](const HevcNalUnitInfo& info) {
    if (info.sps) add_sps_tools(*info.sps, tools);
    if (info.pps) add_pps_tools(*info.pps, tools);
    return false;
  });
  std::vector<std::string> out;
  for (size_t i = 0; i < kToolCount; ++i)
    if (tools[i]) out.emplace_back(kToolNames[i]);
  return out;
}

HevcProfile hevc_profile(std::span<const std::span<const uint8_t>> nal_units, Status& status,
                         const Limits& limits) {
  HevcProfile out;
  status = for_each_parameter_set(nal_units, limits, [&](const HevcNalUnitInfo& info) {
    if (!info.sps || info.header.nuh_layer_id != 0) return false;
    const HevcSps& s = *info.sps;
    const HevcProfileInfo& g = s.profile_tier_level.general;
    out.found = true;
    out.general_profile_space = g.profile_space;
    out.general_tier_flag = g.tier_flag;
    out.general_profile_idc = g.profile_idc;
    out.profile_idc = g.profile_idc;
    for (uint8_t j = 1; out.profile_idc == 0 && j < 32; ++j)
      if (g.profile_compatibility_flag[j]) out.profile_idc = j;
    out.general_level_idc = s.profile_tier_level.general_level_idc;
    out.chroma_format_idc = s.chroma_format_idc;
    out.bit_depth_luma = s.bit_depth_luma();
    out.bit_depth_chroma = s.bit_depth_chroma();
    out.profile_name = names::hevc_profile(out.profile_idc);
    return true;
  });
  return out;
}

}  // namespace v3c
