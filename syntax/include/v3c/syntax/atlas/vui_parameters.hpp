// vui_parameters of the atlas sequence parameter set (ISO/IEC 23090-5 G.2.1) with
// hrd_parameters (G.2.2), hrd_sub_layer_parameters (G.2.3), max_coded_video_resolution (G.2.4)
// and coordinate_system_parameters (G.2.5).
//
// As the specification (and the MPEG immersive video test model) has it: max_coded_video_resolution
// has a presence flag, the display box and the anchor point are u(v) of
// asps_geometry_3d_bit_depth_minus1 + 1 bits, and the anchor point has a flag of its own. The
// V-PCC and V-DMC test models code an older draft (ue(v), no max_coded_video_resolution, the
// anchor point inside the display box); streams written that way do not parse here.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

// The HRD of an atlas sub-bitstream has one sub-layer (MaxNumSubLayersMinus1 = 0), as in both
// test models.
constexpr unsigned kHrdMaxNumSubLayersMinus1 = 0;

// hrd_sub_layer_parameters of one sub-layer, for the NAL or the ACL HRD.
struct HrdSubLayerParameters {
  std::vector<uint32_t> hrd_bit_rate_value_minus1;  // [j], hrd_cab_cnt_minus1 + 1 of them
  std::vector<uint32_t> hrd_cab_size_value_minus1;
  std::vector<uint8_t> hrd_cbr_flag;
};

// The elements of hrd_parameters for one sub-layer i.
struct HrdSubLayer {
  bool hrd_fixed_atlas_rate_general_flag = false;
  bool hrd_fixed_atlas_rate_within_cas_flag = false;
  uint32_t hrd_elemental_duration_in_tc_minus1 = 0;
  bool hrd_low_delay_flag = false;
  uint32_t hrd_cab_cnt_minus1 = 0;
  HrdSubLayerParameters nal;  // hrd_sub_layer_parameters( 0, i )
  HrdSubLayerParameters acl;  // hrd_sub_layer_parameters( 1, i )
};

struct HrdParameters {
  bool hrd_nal_parameters_present_flag = false;
  bool hrd_acl_parameters_present_flag = false;
  uint8_t hrd_bit_rate_scale = 0;
  uint8_t hrd_cab_size_scale = 0;
  std::vector<HrdSubLayer> sub_layers;  // [i], kHrdMaxNumSubLayersMinus1 + 1 of them
};

struct MaxCodedVideoResolution {
  bool mcv_occupancy_resolution_present_flag = false;
  bool mcv_geometry_resolution_present_flag = false;
  bool mcv_attribute_resolution_present_flag = false;
  uint32_t mcv_occupancy_width = 0;
  uint32_t mcv_occupancy_height = 0;
  uint32_t mcv_geometry_width = 0;
  uint32_t mcv_geometry_height = 0;
  uint32_t mcv_attribute_width = 0;
  uint32_t mcv_attribute_height = 0;
};

struct CoordinateSystemParameters {
  uint8_t csp_forward_axis = 0;
  uint8_t csp_delta_left_axis_minus1 = 0;
  bool csp_forward_sign = false;
  bool csp_left_sign = false;
  bool csp_up_sign = false;
};

struct VuiParameters {
  bool vui_timing_info_present_flag = false;
  uint32_t vui_num_units_in_tick = 0;
  uint32_t vui_time_scale = 0;
  bool vui_poc_proportional_to_timing_flag = false;
  uint32_t vui_num_ticks_poc_diff_one_minus1 = 0;
  bool vui_hrd_parameters_present_flag = false;
  HrdParameters hrd;
  bool vui_tile_restrictions_present_flag = false;
  bool vui_fixed_atlas_tile_structure_flag = false;
  bool vui_fixed_video_tile_structure_flag = false;
  uint32_t vui_constrained_tiles_across_v3c_components_idc = 0;
  uint32_t vui_max_num_tiles_per_atlas_minus1 = 0;
  bool vui_max_coded_video_resolution_present_flag = false;
  MaxCodedVideoResolution mcv;
  bool vui_coordinate_system_parameters_present_flag = false;
  CoordinateSystemParameters csp;
  bool vui_unit_in_metres_flag = false;
  bool vui_display_box_info_present_flag = false;
  std::array<uint32_t, 3> vui_display_box_origin{};
  std::array<uint32_t, 3> vui_display_box_size{};
  bool vui_anchor_point_present_flag = false;
  std::array<uint32_t, 3> vui_anchor_point{};
};

template <class V, class H>
Status hrd_parameters(V& v, H& h);

// `geometry_3d_bit_depth_minus1` is asps_geometry_3d_bit_depth_minus1: the display box and the
// anchor point take that many bits plus one. Without it (std::nullopt) a VUI that has them fails
// there with a clear message.
template <class V, class P>
Status vui_parameters(V& v, P& p, std::optional<unsigned> geometry_3d_bit_depth_minus1);

// The form atlas_sequence_parameter_set_rbsp calls today, without the ASPS bit depth.
template <class V, class P>
Status vui_parameters(V& v, P& p);

}  // namespace v3c
