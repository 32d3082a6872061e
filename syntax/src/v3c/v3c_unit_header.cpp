// The descriptors of v3c_unit_header.hpp and their instantiations.
#include "v3c/syntax/v3c/v3c_unit_header.hpp"

namespace v3c {

template <class V, class H>
Status v3c_unit_header(V& v, H& h) {
  auto scope = v.scope("v3c_unit_header", "ISO/IEC 23090-5 8.3.2.2");
  TRY(v.u(5, "vuh_unit_type", h.vuh_unit_type, names::v3c_unit_type));
  const uint8_t t = h.vuh_unit_type;
  if (has_parameter_set_id(t)) TRY(v.u(4, "vuh_v3c_parameter_set_id", h.vuh_v3c_parameter_set_id));
  if (has_atlas_id(t)) TRY(v.u(6, "vuh_atlas_id", h.vuh_atlas_id));
  if (t == V3C_AVD) {
    TRY(v.u(7, "vuh_attribute_index", h.vuh_attribute_index));
    TRY(v.u(5, "vuh_attribute_partition_index", h.vuh_attribute_partition_index));
    TRY(v.u(4, "vuh_map_index", h.vuh_map_index));
    TRY(v.u(1, "vuh_auxiliary_video_flag", h.vuh_auxiliary_video_flag));
  } else if (t == V3C_GVD) {
    TRY(v.u(4, "vuh_map_index", h.vuh_map_index));
    TRY(v.u(1, "vuh_auxiliary_video_flag", h.vuh_auxiliary_video_flag));
  }
  switch (reserved_header_bits(t)) {
    case 12:
      TRY(v.reserved(12, "vuh_reserved_zero_12bits", h.vuh_reserved_zero_bits));
      break;
    case 17:
      TRY(v.reserved(17, "vuh_reserved_zero_17bits", h.vuh_reserved_zero_bits));
      break;
    case 23:
      TRY(v.reserved(23, "vuh_reserved_zero_23bits", h.vuh_reserved_zero_bits));
      break;
    case 27:
      TRY(v.reserved(27, "vuh_reserved_zero_27bits", h.vuh_reserved_zero_bits));
      break;
    default:
      break;
  }
  return {};
}

template Status v3c_unit_header(Measurer&, V3cUnitHeader&);
template Status v3c_unit_header(Measurer&, const V3cUnitHeader&);
template Status v3c_unit_header(Reader&, V3cUnitHeader&);
template Status v3c_unit_header(Writer&, V3cUnitHeader&);
template Status v3c_unit_header(Writer&, const V3cUnitHeader&);

}  // namespace v3c
