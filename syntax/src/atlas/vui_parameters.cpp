// The descriptors of vui_parameters.hpp and their instantiations.
#include "v3c/syntax/atlas/vui_parameters.hpp"

namespace v3c {

// `k` is 0 for the NAL HRD, 1 for the ACL HRD; `i` the sub-layer.
template <class V, class S>
Status hrd_sub_layer_parameters(V& v, S& s, unsigned k, unsigned i, uint32_t cab_cnt_minus1) {
  auto scope = v.scope(Name("hrd_sub_layer_parameters", k, i), "ISO/IEC 23090-5 G.2.3");
  const uint64_t count = uint64_t{cab_cnt_minus1} + 1;
  TRY(v.resize(s.hrd_bit_rate_value_minus1, count, 3, "hrd_cab_cnt_minus1"));
  TRY(v.resize(s.hrd_cab_size_value_minus1, count, 0, "hrd_cab_cnt_minus1"));
  TRY(v.resize(s.hrd_cbr_flag, count, 0, "hrd_cab_cnt_minus1"));
  for (uint64_t j = 0; j < count; ++j) {
    TRY(v.ue(Name("hrd_bit_rate_value_minus1", k, i, j), s.hrd_bit_rate_value_minus1[j]));
    TRY(v.ue(Name("hrd_cab_size_value_minus1", k, i, j), s.hrd_cab_size_value_minus1[j]));
    TRY(v.u(1, Name("hrd_cbr_flag", k, i, j), s.hrd_cbr_flag[j]));
  }
  return {};
}

template <class V, class H>
Status hrd_parameters(V& v, H& h) {
  auto scope = v.scope("hrd_parameters", "ISO/IEC 23090-5 G.2.2");
  TRY(v.u(1, "hrd_nal_parameters_present_flag", h.hrd_nal_parameters_present_flag));
  TRY(v.u(1, "hrd_acl_parameters_present_flag", h.hrd_acl_parameters_present_flag));
  if (h.hrd_nal_parameters_present_flag || h.hrd_acl_parameters_present_flag) {
    TRY(v.u(4, "hrd_bit_rate_scale", h.hrd_bit_rate_scale));
    TRY(v.u(4, "hrd_cab_size_scale", h.hrd_cab_size_scale));
  }
  TRY(v.resize(h.sub_layers, kHrdMaxNumSubLayersMinus1 + 1, 1, "MaxNumSubLayersMinus1"));
  for (unsigned i = 0; i <= kHrdMaxNumSubLayersMinus1; ++i) {
    auto& s = h.sub_layers[i];
    TRY(v.u(1, Name("hrd_fixed_atlas_rate_general_flag", i), s.hrd_fixed_atlas_rate_general_flag));
    if (!s.hrd_fixed_atlas_rate_general_flag) {
      TRY(v.u(1, Name("hrd_fixed_atlas_rate_within_cas_flag", i),
              s.hrd_fixed_atlas_rate_within_cas_flag));
    } else {
      TRY(v.infer(Name("hrd_fixed_atlas_rate_within_cas_flag", i),
                  s.hrd_fixed_atlas_rate_within_cas_flag, 1));
    }
    if (s.hrd_fixed_atlas_rate_within_cas_flag) {
      TRY(v.ue(Name("hrd_elemental_duration_in_tc_minus1", i),
               s.hrd_elemental_duration_in_tc_minus1));
      TRY(v.infer(Name("hrd_low_delay_flag", i), s.hrd_low_delay_flag, 0));
    } else {
      TRY(v.u(1, Name("hrd_low_delay_flag", i), s.hrd_low_delay_flag));
    }
    if (!s.hrd_low_delay_flag) {
      TRY(v.ue(Name("hrd_cab_cnt_minus1", i), s.hrd_cab_cnt_minus1));
      if (s.hrd_cab_cnt_minus1 > 31) return v.fail("hrd_cab_cnt_minus1 shall be in 0..31");
    } else {
      TRY(v.infer(Name("hrd_cab_cnt_minus1", i), s.hrd_cab_cnt_minus1, 0));
    }
    if (h.hrd_nal_parameters_present_flag)
      TRY(hrd_sub_layer_parameters(v, s.nal, 0, i, s.hrd_cab_cnt_minus1));
    if (h.hrd_acl_parameters_present_flag)
      TRY(hrd_sub_layer_parameters(v, s.acl, 1, i, s.hrd_cab_cnt_minus1));
  }
  return {};
}

template <class V, class M>
Status max_coded_video_resolution(V& v, M& m) {
  auto scope = v.scope("max_coded_video_resolution", "ISO/IEC 23090-5 G.2.4");
  TRY(v.u(1, "mcv_occupancy_resolution_present_flag", m.mcv_occupancy_resolution_present_flag));
  TRY(v.u(1, "mcv_geometry_resolution_present_flag", m.mcv_geometry_resolution_present_flag));
  TRY(v.u(1, "mcv_attribute_resolution_present_flag", m.mcv_attribute_resolution_present_flag));
  if (m.mcv_occupancy_resolution_present_flag) {
    TRY(v.ue("mcv_occupancy_width", m.mcv_occupancy_width));
    TRY(v.ue("mcv_occupancy_height", m.mcv_occupancy_height));
  }
  if (m.mcv_geometry_resolution_present_flag) {
    TRY(v.ue("mcv_geometry_width", m.mcv_geometry_width));
    TRY(v.ue("mcv_geometry_height", m.mcv_geometry_height));
  }
  if (m.mcv_attribute_resolution_present_flag) {
    TRY(v.ue("mcv_attribute_width", m.mcv_attribute_width));
    TRY(v.ue("mcv_attribute_height", m.mcv_attribute_height));
  }
  return {};
}

template <class V, class C>
Status coordinate_system_parameters(V& v, C& c) {
  auto scope = v.scope("coordinate_system_parameters", "ISO/IEC 23090-5 G.2.5");
  TRY(v.u(2, "csp_forward_axis", c.csp_forward_axis));
  if (c.csp_forward_axis > 2)
    v.diagnose(Severity::error, "reserved-value", "csp_forward_axis 3 is reserved");
  TRY(v.u(1, "csp_delta_left_axis_minus1", c.csp_delta_left_axis_minus1));
  TRY(v.u(1, "csp_forward_sign", c.csp_forward_sign));
  TRY(v.u(1, "csp_left_sign", c.csp_left_sign));
  TRY(v.u(1, "csp_up_sign", c.csp_up_sign));
  return {};
}

template <class V, class P>
Status vui_parameters(V& v, P& p, std::optional<unsigned> geometry_3d_bit_depth_minus1) {
  auto scope = v.scope("vui_parameters", "ISO/IEC 23090-5 G.2.1");
  TRY(v.u(1, "vui_timing_info_present_flag", p.vui_timing_info_present_flag));
  if (p.vui_timing_info_present_flag) {
    TRY(v.u(32, "vui_num_units_in_tick", p.vui_num_units_in_tick));
    if (p.vui_num_units_in_tick == 0)
      v.diagnose(Severity::error, "value-range", "vui_num_units_in_tick shall be greater than 0");
    TRY(v.u(32, "vui_time_scale", p.vui_time_scale));
    if (p.vui_time_scale == 0)
      v.diagnose(Severity::error, "value-range", "vui_time_scale shall be greater than 0");
    TRY(v.u(1, "vui_poc_proportional_to_timing_flag", p.vui_poc_proportional_to_timing_flag));
    if (p.vui_poc_proportional_to_timing_flag)
      TRY(v.ue("vui_num_ticks_poc_diff_one_minus1", p.vui_num_ticks_poc_diff_one_minus1));
    TRY(v.u(1, "vui_hrd_parameters_present_flag", p.vui_hrd_parameters_present_flag));
    if (p.vui_hrd_parameters_present_flag) TRY(hrd_parameters(v, p.hrd));
  }
  TRY(v.u(1, "vui_tile_restrictions_present_flag", p.vui_tile_restrictions_present_flag));
  if (p.vui_tile_restrictions_present_flag) {
    TRY(v.u(1, "vui_fixed_atlas_tile_structure_flag", p.vui_fixed_atlas_tile_structure_flag));
    TRY(v.u(1, "vui_fixed_video_tile_structure_flag", p.vui_fixed_video_tile_structure_flag));
    TRY(v.ue("vui_constrained_tiles_across_v3c_components_idc",
             p.vui_constrained_tiles_across_v3c_components_idc));
    TRY(v.ue("vui_max_num_tiles_per_atlas_minus1", p.vui_max_num_tiles_per_atlas_minus1));
  }
  TRY(v.u(1, "vui_max_coded_video_resolution_present_flag",
          p.vui_max_coded_video_resolution_present_flag));
  if (p.vui_max_coded_video_resolution_present_flag) TRY(max_coded_video_resolution(v, p.mcv));
  TRY(v.u(1, "vui_coordinate_system_parameters_present_flag",
          p.vui_coordinate_system_parameters_present_flag));
  if (p.vui_coordinate_system_parameters_present_flag) TRY(coordinate_system_parameters(v, p.csp));
  TRY(v.u(1, "vui_unit_in_metres_flag", p.vui_unit_in_metres_flag));
  TRY(v.u(1, "vui_display_box_info_present_flag", p.vui_display_box_info_present_flag));
  const auto bits = [&](const char* what) -> Status {
    if (!geometry_3d_bit_depth_minus1)
      return v.fail(std::string(what) +
                    " is u(v) of asps_geometry_3d_bit_depth_minus1 + 1 bits, and this "
                    "vui_parameters was not given the ASPS bit depth");
    return {};
  };
  if (p.vui_display_box_info_present_flag) {
    TRY(bits("vui_display_box_origin"));
    const unsigned n = *geometry_3d_bit_depth_minus1 + 1;
    for (unsigned d = 0; d < 3; ++d) {
      TRY(v.u(n, Name("vui_display_box_origin", d), p.vui_display_box_origin[d]));
      TRY(v.u(n, Name("vui_display_box_size", d), p.vui_display_box_size[d]));
    }
  }
  TRY(v.u(1, "vui_anchor_point_present_flag", p.vui_anchor_point_present_flag));
  if (p.vui_anchor_point_present_flag) {
    TRY(bits("vui_anchor_point"));
    const unsigned n = *geometry_3d_bit_depth_minus1 + 1;
    for (unsigned d = 0; d < 3; ++d)
      TRY(v.u(n, Name("vui_anchor_point", d), p.vui_anchor_point[d]));
  }
  return {};
}

template <class V, class P>
Status vui_parameters(V& v, P& p) {
  return vui_parameters(v, p, std::nullopt);
}

template Status hrd_parameters(Measurer&, const HrdParameters&);
template Status hrd_parameters(Reader&, HrdParameters&);
template Status hrd_parameters(Writer&, HrdParameters&);
template Status hrd_parameters(Writer&, const HrdParameters&);
template Status vui_parameters(Measurer&, const VuiParameters&, std::optional<unsigned int>);
template Status vui_parameters(Reader&, VuiParameters&, std::optional<unsigned int>);
template Status vui_parameters(Writer&, VuiParameters&);
template Status vui_parameters(Writer&, VuiParameters&, std::optional<unsigned int>);
template Status vui_parameters(Writer&, const VuiParameters&, std::optional<unsigned int>);

}  // namespace v3c
