// The descriptors of base_mesh_sei.hpp and their instantiations.
#include "v3c/syntax/basemesh/base_mesh_sei.hpp"

#include "out_of_line_variant_members.hpp"

namespace v3c {

template <class V, class S>
Status base_mesh_attribute_transformation_params(V& v, S& s) {
  auto scope = v.scope("basemesh_attribute_transformation_params", "ISO/IEC 23090-29 H.14.1.10");
  TRY(v.u(1, "bmatp_cancel_flag", s.bmatp_cancel_flag));
  if (s.bmatp_cancel_flag) return {};
  TRY(v.ue("bmatp_num_attribute_updates", s.bmatp_num_attribute_updates));
  TRY(v.resize(s.updates, s.bmatp_num_attribute_updates, 18, "bmatp_num_attribute_updates"));
  for (uint32_t j = 0; j < s.bmatp_num_attribute_updates; ++j) {
    auto& u = s.updates[j];
    TRY(v.u(8, Name("bmatp_attribute_idx", j), u.bmatp_attribute_idx));
    const unsigned a = u.bmatp_attribute_idx;
    TRY(v.u(8, Name("bmatp_dimension_minus1", a), u.bmatp_dimension_minus1));
    TRY(v.resize(u.dimensions, u.bmatp_dimension_minus1 + 1u, 2, "bmatp_dimension_minus1"));
    for (unsigned i = 0; i <= u.bmatp_dimension_minus1; ++i) {
      auto& d = u.dimensions[i];
      TRY(v.u(1, Name("bmatp_scale_params_enabled_flag", a, i), d.bmatp_scale_params_enabled_flag));
      TRY(v.u(1, Name("bmatp_offset_params_enabled_flag", a, i),
              d.bmatp_offset_params_enabled_flag));
      if (d.bmatp_scale_params_enabled_flag)
        TRY(v.u(32, Name("bmatp_attribute_scale", a, i), d.bmatp_attribute_scale));
      if (d.bmatp_offset_params_enabled_flag)
        TRY(sei_detail::i_n(v, 32, Name("bmatp_attribute_offset", a, i), d.bmatp_attribute_offset));
    }
  }
  TRY(v.u(1, "bmatp_persistence_flag", s.bmatp_persistence_flag));
  return {};
}

}  // namespace v3c

namespace v3c::base_mesh_detail {

template <class V, class P>
Status sei_payload_body(V& v, P& p, uint64_t payloadType, uint64_t payloadSize, bool prefix) {
  auto& d = p.data;
  const char* name = names::base_mesh_sei_payload_type(payloadType);
  const auto as_bytes = [&] {
    return sei_detail::as_alternative<ReservedSeiMessage>(
        v, d, "reserved_message", [&](auto& x) { return reserved_message(v, x, payloadSize); });
  };
  if (!base_mesh_sei_payload_listed(payloadType, prefix)) {
    if (base_mesh_sei_payload_listed(payloadType, !prefix)) {
      v.diagnose(Severity::warning, "sei-payload-wrong-nal-type",
                 std::string(name) + " (payloadType " + std::to_string(payloadType) + ") is a " +
                     (prefix ? "suffix" : "prefix") + " SEI message but is in a " +
                     (prefix ? "prefix" : "suffix") + " SEI NAL unit: kept as bytes");
    } else {
      v.diagnose(
          Severity::info, "sei-payload-not-parsed",
          "base-mesh payloadType " + std::to_string(payloadType) + " is reserved: kept as bytes");
    }
    return as_bytes();
  }
  switch (payloadType) {
    case BMSEI_FILLER_PAYLOAD:
      return sei_detail::as_alternative<FillerPayload>(
          v, d, name, [&](auto& x) { return filler_payload(v, x, payloadSize); });
    case BMSEI_USER_DATA_REGISTERED_ITU_T_T35:
      return sei_detail::as_alternative<UserDataRegisteredItuTT35>(
          v, d, name, [&](auto& x) { return user_data_registered_itu_t_t35(v, x, payloadSize); });
    case BMSEI_USER_DATA_UNREGISTERED:
      return sei_detail::as_alternative<UserDataUnregistered>(
          v, d, name, [&](auto& x) { return user_data_unregistered(v, x, payloadSize); });
    case BMSEI_ATTRIBUTE_TRANSFORMATION_PARAMS:
      return sei_detail::as_alternative<BaseMeshAttributeTransformationParams>(
          v, d, name, [&](auto& x) { return base_mesh_attribute_transformation_params(v, x); });
    default:
      v.diagnose(Severity::info, "sei-payload-not-parsed",
                 std::string(name) + " (base-mesh payloadType " + std::to_string(payloadType) +
                     ") has no syntax in the test model: kept as bytes");
      return as_bytes();
  }
}

}  // namespace v3c::base_mesh_detail

namespace v3c {

template <class V, class S>
Status base_mesh_sei_rbsp(V& v, S& s, unsigned nal_unit_type) {
  return sei_rbsp_of<BaseMeshSeiFamily>(v, s, {is_base_mesh_prefix_sei(nal_unit_type)},
                                        [](const auto&, auto&) {});
}

}  // namespace v3c

namespace v3c::base_mesh_detail {

template Status sei_payload_body(Measurer&, BaseMeshSeiPayload&, uint64_t, uint64_t, bool);
template Status sei_payload_body(Reader&, BaseMeshSeiPayload&, uint64_t, uint64_t, bool);
template Status sei_payload_body(Writer&, BaseMeshSeiPayload&, uint64_t, uint64_t, bool);
template Status sei_payload_body(Writer&, const BaseMeshSeiPayload&, uint64_t, uint64_t, bool);

}  // namespace v3c::base_mesh_detail

namespace v3c {

template Status base_mesh_sei_rbsp(Reader&, BaseMeshSeiRbsp&, unsigned int);
template Status base_mesh_sei_rbsp(Writer&, BaseMeshSeiRbsp&, unsigned int);
template Status base_mesh_sei_rbsp(Writer&, const BaseMeshSeiRbsp&, unsigned int);

// The members of BaseMeshSeiPayloadData, compiled here only (out_of_line_variant.hpp).
template class OutOfLineVariant<ReservedSeiMessage, FillerPayload, UserDataRegisteredItuTT35,
                                UserDataUnregistered, BaseMeshAttributeTransformationParams>;

}  // namespace v3c
