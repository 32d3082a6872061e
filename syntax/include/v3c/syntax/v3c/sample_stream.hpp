// Sample stream headers: V3C sample stream (ISO/IEC 23090-5 C.2.1) and NAL sample stream (D.2.1).
#pragma once

#include <cstdint>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct SampleStreamV3cHeader {
  uint8_t ssvh_unit_size_precision_bytes_minus1 = 0;
  uint8_t ssvh_reserved_zero_5bits = 0;
  unsigned size_bytes() const { return ssvh_unit_size_precision_bytes_minus1 + 1u; }
};

struct SampleStreamNalHeader {
  uint8_t ssnh_unit_size_precision_bytes_minus1 = 0;
  uint8_t ssnh_reserved_zero_5bits = 0;
  unsigned size_bytes() const { return ssnh_unit_size_precision_bytes_minus1 + 1u; }
};

template <class V, class H>
Status sample_stream_v3c_header(V& v, H& h);

template <class V, class H>
Status sample_stream_nal_header(V& v, H& h);

}  // namespace v3c
