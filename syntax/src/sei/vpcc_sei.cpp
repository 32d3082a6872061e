// The descriptors of vpcc_sei.hpp and their instantiations.
#include "v3c/syntax/sei/vpcc_sei.hpp"

namespace v3c {

template <class V, class S>
Status attribute_transformation_params(V& v, S& s) {
  auto scope = v.scope("attribute_transformation_params", "ISO/IEC 23090-5 H.20.2.13");
  TRY(v.u(1, "atp_cancel_flag", s.atp_cancel_flag));
  if (s.atp_cancel_flag) return {};
  TRY(v.ue("atp_num_attribute_updates", s.atp_num_attribute_updates));
  TRY(v.resize(s.updates, s.atp_num_attribute_updates, 18, "atp_num_attribute_updates"));
  for (uint32_t j = 0; j < s.atp_num_attribute_updates; ++j) {
    auto& u = s.updates[j];
    TRY(v.u(8, Name("atp_attribute_idx", j), u.atp_attribute_idx));
    const unsigned a = u.atp_attribute_idx;
    TRY(v.u(8, Name("atp_dimension_minus1", a), u.atp_dimension_minus1));
    TRY(v.resize(u.dimensions, u.atp_dimension_minus1 + 1u, 2, "atp_dimension_minus1"));
    for (unsigned i = 0; i <= u.atp_dimension_minus1; ++i) {
      auto& d = u.dimensions[i];
      TRY(v.u(1, Name("atp_scale_params_enabled_flag", a, i), d.atp_scale_params_enabled_flag));
      TRY(v.u(1, Name("atp_offset_params_enabled_flag", a, i), d.atp_offset_params_enabled_flag));
      if (d.atp_scale_params_enabled_flag)
        TRY(v.u(32, Name("atp_attribute_scale", a, i), d.atp_attribute_scale));
      if (d.atp_offset_params_enabled_flag)
        TRY(sei_detail::i_n(v, 32, Name("atp_attribute_offset", a, i), d.atp_attribute_offset));
    }
  }
  TRY(v.u(1, "atp_persistence_flag", s.atp_persistence_flag));
  return {};
}

template <class V, class S>
Status occupancy_synthesis(V& v, S& s) {
  auto scope = v.scope("occupancy_synthesis", "ISO/IEC 23090-5 H.20.2.14");
  TRY(v.u(1, "os_persistence_flag", s.os_persistence_flag));
  TRY(v.u(1, "os_reset_flag", s.os_reset_flag));
  TRY(v.u(8, "os_instances_updated", s.os_instances_updated));
  TRY(v.resize(s.instances, s.os_instances_updated, 9, "os_instances_updated"));
  for (unsigned i = 0; i < s.os_instances_updated; ++i) {
    auto& n = s.instances[i];
    TRY(v.u(8, Name("os_instance_index", i), n.os_instance_index));
    const unsigned k = n.os_instance_index;
    TRY(v.u(1, Name("os_instance_cancel_flag", k), n.os_instance_cancel_flag));
    if (n.os_instance_cancel_flag) continue;
    TRY(v.ue(Name("os_method_type", k), n.os_method_type));
    if (n.os_method_type == 1) {
      TRY(v.u(2, Name("os_pbf_log2_threshold_minus1", k), n.os_pbf_log2_threshold_minus1));
      TRY(v.u(2, Name("os_pbf_passes_count_minus1", k), n.os_pbf_passes_count_minus1));
      TRY(v.u(3, Name("os_pbf_filter_size_minus1", k), n.os_pbf_filter_size_minus1));
    }
  }
  return {};
}

template <class V, class S>
Status geometry_smoothing(V& v, S& s) {
  auto scope = v.scope("geometry_smoothing", "ISO/IEC 23090-5 H.20.2.15");
  TRY(v.u(1, "gs_persistence_flag", s.gs_persistence_flag));
  TRY(v.u(1, "gs_reset_flag", s.gs_reset_flag));
  TRY(v.u(8, "gs_instances_updated", s.gs_instances_updated));
  TRY(v.resize(s.instances, s.gs_instances_updated, 9, "gs_instances_updated"));
  for (unsigned i = 0; i < s.gs_instances_updated; ++i) {
    auto& n = s.instances[i];
    TRY(v.u(8, Name("gs_instance_index", i), n.gs_instance_index));
    const unsigned k = n.gs_instance_index;
    TRY(v.u(1, Name("gs_instance_cancel_flag", k), n.gs_instance_cancel_flag));
    if (n.gs_instance_cancel_flag) continue;
    TRY(v.ue(Name("gs_method_type", k), n.gs_method_type));
    if (n.gs_method_type == 1) {
      TRY(v.u(1, Name("gs_filter_eom_points_flag", k), n.gs_filter_eom_points_flag));
      TRY(v.u(7, Name("gs_grid_size_minus2", k), n.gs_grid_size_minus2));
      TRY(v.u(8, Name("gs_threshold", k), n.gs_threshold));
    }
  }
  return {};
}

template <class V, class S>
Status attribute_smoothing(V& v, S& s) {
  auto scope = v.scope("attribute_smoothing", "ISO/IEC 23090-5 H.20.2.16");
  TRY(v.u(1, "as_persistence_flag", s.as_persistence_flag));
  TRY(v.u(1, "as_reset_flag", s.as_reset_flag));
  TRY(v.ue("as_num_attributes_updated", s.as_num_attributes_updated));
  TRY(v.resize(s.updates, s.as_num_attributes_updated, 16, "as_num_attributes_updated"));
  for (uint32_t j = 0; j < s.as_num_attributes_updated; ++j) {
    auto& u = s.updates[j];
    TRY(v.u(7, Name("as_attribute_idx", j), u.as_attribute_idx));
    const unsigned k = u.as_attribute_idx;
    TRY(v.u(1, Name("as_attribute_smoothing_cancel_flag", k),
            u.as_attribute_smoothing_cancel_flag));
    TRY(v.u(8, Name("as_instances_updated", k), u.as_instances_updated));
    TRY(v.resize(u.instances, u.as_instances_updated, 9, "as_instances_updated"));
    for (unsigned i = 0; i < u.as_instances_updated; ++i) {
      auto& n = u.instances[i];
      TRY(v.u(8, Name("as_instance_index", k, i), n.as_instance_index));
      const unsigned m = n.as_instance_index;
      TRY(v.u(1, Name("as_instance_cancel_flag", k, m), n.as_instance_cancel_flag));
      if (n.as_instance_cancel_flag) continue;
      TRY(v.ue(Name("as_method_type", k, m), n.as_method_type));
      if (n.as_method_type != 0) {
        TRY(v.u(1, Name("as_filter_eom_points_flag", k, m), n.as_filter_eom_points_flag));
        TRY(v.u(5, Name("as_grid_size_minus2", k, m), n.as_grid_size_minus2));
        TRY(v.u(8, Name("as_threshold", k, m), n.as_threshold));
        TRY(v.u(8, Name("as_threshold_variation", k, m), n.as_threshold_variation));
        TRY(v.u(8, Name("as_threshold_difference", k, m), n.as_threshold_difference));
      }
    }
  }
  return {};
}

template <class V, class S>
Status vpcc_registered_sei(V& v, S& s, uint64_t payloadSize) {
  auto scope = v.scope("vpcc_registered_sei", "ISO/IEC 23090-5 H.20.2.17");
  uint64_t type = 0;
  TRY(sei_detail::ff_coded(v, "vpcc_payload_type_byte", s.vpcc_payload_type_byte, type));
  TRY(v.infer("vpccPayloadType", s.vpccPayloadType, type));
  auto payload = v.scope("vpcc_registered_sei_payload", "ISO/IEC 23090-5 H.20.2.18");
  v.diagnose(Severity::info, "sei-payload-not-parsed",
             "V-PCC registered SEI payload type " + std::to_string(s.vpccPayloadType) +
                 " is reserved: kept as bytes");
  return sei_detail::rest_of_payload(v, "reserved_sei_message_payload_byte",
                                     s.reserved_sei_message_payload_byte, payloadSize,
                                     s.vpcc_payload_type_byte.size());
}

template Status attribute_smoothing(Measurer&, const AttributeSmoothing&);
template Status attribute_smoothing(Reader&, AttributeSmoothing&);
template Status attribute_smoothing(Writer&, const AttributeSmoothing&);
template Status attribute_transformation_params(Measurer&, const AttributeTransformationParams&);
template Status attribute_transformation_params(Reader&, AttributeTransformationParams&);
template Status attribute_transformation_params(Writer&, const AttributeTransformationParams&);
template Status geometry_smoothing(Measurer&, const GeometrySmoothing&);
template Status geometry_smoothing(Reader&, GeometrySmoothing&);
template Status geometry_smoothing(Writer&, const GeometrySmoothing&);
template Status occupancy_synthesis(Measurer&, const OccupancySynthesis&);
template Status occupancy_synthesis(Reader&, OccupancySynthesis&);
template Status occupancy_synthesis(Writer&, const OccupancySynthesis&);
template Status vpcc_registered_sei(Measurer&, const VpccRegisteredSei&, uint64_t);
template Status vpcc_registered_sei(Reader&, VpccRegisteredSei&, uint64_t);
template Status vpcc_registered_sei(Writer&, const VpccRegisteredSei&, uint64_t);

}  // namespace v3c
