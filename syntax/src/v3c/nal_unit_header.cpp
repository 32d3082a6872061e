// The descriptors of nal_unit_header.hpp and their instantiations.
#include "v3c/syntax/v3c/nal_unit_header.hpp"

namespace v3c {

template <class V, class H>
Status nal_unit_header(V& v, H& h, NameFn type_names) {
  auto scope = v.scope("nal_unit_header", "ISO/IEC 23090-5 8.3.5.2");
  TRY(v.fixed(1, "nal_forbidden_zero_bit", h.nal_forbidden_zero_bit, 0));
  TRY(v.u(6, "nal_unit_type", h.nal_unit_type, type_names));
  TRY(v.u(6, "nal_layer_id", h.nal_layer_id));
  TRY(v.u(3, "nal_temporal_id_plus1", h.nal_temporal_id_plus1));
  if (h.nal_temporal_id_plus1 == 0)
    v.diagnose(Severity::error, "temporal-id-plus1-zero", "nal_temporal_id_plus1 shall not be 0");
  // Reserved types are named NAL_RSV_* in the tables of names.cpp. A conforming stream does not
  // use them (an error, as a reserved vuh_unit_type); decoders ignore them.
  const char* type = type_names ? type_names(h.nal_unit_type) : nullptr;
  if (type && std::string_view(type).starts_with("NAL_RSV"))
    v.diagnose(Severity::error, "reserved-nal-unit-type",
               "nal_unit_type " + std::to_string(h.nal_unit_type) + " (" + type +
                   ") is reserved: a decoder ignores the NAL unit; it is kept as bytes");
  return {};
}

template <class V, class H>
Status video_nal_unit_header(V& v, H& h, VideoCodec codec) {
  auto scope = v.scope("nal_unit_header");
  TRY(v.fixed(1, "forbidden_zero_bit", h.forbidden_zero_bit, 0));
  switch (codec) {
    case VideoCodec::avc:
      TRY(v.u(2, "nal_ref_idc", h.nal_ref_idc));
      TRY(v.u(5, "nal_unit_type", h.nal_unit_type, names::avc_nal_unit_type));
      break;
    case VideoCodec::hevc:
      TRY(v.u(6, "nal_unit_type", h.nal_unit_type, names::hevc_nal_unit_type));
      TRY(v.u(6, "nuh_layer_id", h.nuh_layer_id));
      TRY(v.u(3, "nuh_temporal_id_plus1", h.nuh_temporal_id_plus1));
      break;
    case VideoCodec::vvc:
      TRY(v.reserved(1, "nuh_reserved_zero_bit", h.nuh_reserved_zero_bit));
      TRY(v.u(6, "nuh_layer_id", h.nuh_layer_id));
      TRY(v.u(5, "nal_unit_type", h.nal_unit_type, names::vvc_nal_unit_type));
      TRY(v.u(3, "nuh_temporal_id_plus1", h.nuh_temporal_id_plus1));
      break;
  }
  if (codec != VideoCodec::avc && h.nuh_temporal_id_plus1 == 0)
    v.diagnose(Severity::error, "temporal-id-plus1-zero", "nuh_temporal_id_plus1 shall not be 0");
  return {};
}

template Status nal_unit_header(Measurer&, NalUnitHeader&, char const* (*)(uint64_t));
template Status nal_unit_header(Measurer&, const NalUnitHeader&, char const* (*)(uint64_t));
template Status nal_unit_header(Reader&, NalUnitHeader&, char const* (*)(uint64_t));
template Status nal_unit_header(Writer&, NalUnitHeader&, char const* (*)(uint64_t));
template Status nal_unit_header(Writer&, const NalUnitHeader&, char const* (*)(uint64_t));
template Status video_nal_unit_header(Measurer&, VideoNalUnitHeader&, VideoCodec);
template Status video_nal_unit_header(Measurer&, const VideoNalUnitHeader&, VideoCodec);
template Status video_nal_unit_header(Reader&, VideoNalUnitHeader&, VideoCodec);
template Status video_nal_unit_header(Writer&, VideoNalUnitHeader&, VideoCodec);
template Status video_nal_unit_header(Writer&, const VideoNalUnitHeader&, VideoCodec);

}  // namespace v3c
