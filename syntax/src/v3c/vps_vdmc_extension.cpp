// The descriptors of vps_vdmc_extension.hpp and their instantiations.
#include "v3c/syntax/v3c/vps_vdmc_extension.hpp"

namespace v3c {

template <class V, class D>
Status displacement_information(V& v, D& d, unsigned j) {
  auto scope = v.scope(Name("displacement_information", j), "ISO/IEC 23090-29 8.3.4.12");
  TRY(v.u(8, Name("di_displacement_codec_id", j), d.di_displacement_codec_id));
  TRY(v.u(1, Name("di_1d_displacement_flag", j), d.di_1d_displacement_flag));
  TRY(v.reserved(15, Name("di_reserved_zero_15bits", j), d.di_reserved_zero_15bits));
  return {};
}

template Status displacement_information(Measurer&, DisplacementInformation&, unsigned int);
template Status displacement_information(Measurer&, const DisplacementInformation&, unsigned int);
template Status displacement_information(Reader&, DisplacementInformation&, unsigned int);
template Status displacement_information(Writer&, DisplacementInformation&, unsigned int);
template Status displacement_information(Writer&, const DisplacementInformation&, unsigned int);

}  // namespace v3c
