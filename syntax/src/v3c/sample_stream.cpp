// The descriptors of sample_stream.hpp and their instantiations.
#include "v3c/syntax/v3c/sample_stream.hpp"

namespace v3c {

template <class V, class H>
Status sample_stream_v3c_header(V& v, H& h) {
  auto scope = v.scope("sample_stream_v3c_header", "ISO/IEC 23090-5 C.2.1");
  TRY(v.u(3, "ssvh_unit_size_precision_bytes_minus1", h.ssvh_unit_size_precision_bytes_minus1));
  TRY(v.reserved(5, "ssvh_reserved_zero_5bits", h.ssvh_reserved_zero_5bits));
  return {};
}

template <class V, class H>
Status sample_stream_nal_header(V& v, H& h) {
  auto scope = v.scope("sample_stream_nal_header", "ISO/IEC 23090-5 D.2.1");
  TRY(v.u(3, "ssnh_unit_size_precision_bytes_minus1", h.ssnh_unit_size_precision_bytes_minus1));
  TRY(v.reserved(5, "ssnh_reserved_zero_5bits", h.ssnh_reserved_zero_5bits));
  return {};
}

template Status sample_stream_nal_header(Measurer&, SampleStreamNalHeader&);
template Status sample_stream_nal_header(Measurer&, const SampleStreamNalHeader&);
template Status sample_stream_nal_header(Reader&, SampleStreamNalHeader&);
template Status sample_stream_nal_header(Writer&, SampleStreamNalHeader&);
template Status sample_stream_nal_header(Writer&, const SampleStreamNalHeader&);
template Status sample_stream_v3c_header(Measurer&, SampleStreamV3cHeader&);
template Status sample_stream_v3c_header(Reader&, SampleStreamV3cHeader&);
template Status sample_stream_v3c_header(Writer&, SampleStreamV3cHeader&);
template Status sample_stream_v3c_header(Writer&, const SampleStreamV3cHeader&);

}  // namespace v3c
