// The NAL unit types of ITU-T H.265 (Table 7-1) that the tools test by, and their classes.
#pragma once

namespace v3c {

enum HevcNalUnitType : unsigned {
  HEVC_NAL_TRAIL_N = 0,
  HEVC_NAL_RADL_N = 6,
  HEVC_NAL_RADL_R = 7,
  HEVC_NAL_RASL_N = 8,
  HEVC_NAL_RASL_R = 9,
  HEVC_NAL_RSV_VCL_N14 = 14,
  HEVC_NAL_BLA_W_LP = 16,
  HEVC_NAL_BLA_N_LP = 18,
  HEVC_NAL_IDR_W_RADL = 19,
  HEVC_NAL_IDR_N_LP = 20,
  HEVC_NAL_CRA = 21,
  HEVC_NAL_RSV_IRAP_VCL23 = 23,
  HEVC_NAL_RSV_VCL31 = 31,
  HEVC_NAL_VPS = 32,
  HEVC_NAL_SPS = 33,
  HEVC_NAL_PPS = 34,
  HEVC_NAL_AUD = 35,
  HEVC_NAL_EOS = 36,
  HEVC_NAL_EOB = 37,
  HEVC_NAL_PREFIX_SEI = 39,
  HEVC_NAL_RSV_NVCL41 = 41,
  HEVC_NAL_RSV_NVCL44 = 44,
  HEVC_NAL_UNSPEC48 = 48,
  HEVC_NAL_UNSPEC55 = 55,
};

constexpr bool is_hevc_vcl(unsigned t) { return t <= HEVC_NAL_RSV_VCL31; }
// The VCL types that carry a slice_segment_layer_rbsp (7.4.2.2), the reserved ones excepted.
constexpr bool is_hevc_slice_segment(unsigned t) {
  return t <= HEVC_NAL_RASL_R || (t >= HEVC_NAL_BLA_W_LP && t <= HEVC_NAL_CRA);
}
constexpr bool is_hevc_irap(unsigned t) {
  return t >= HEVC_NAL_BLA_W_LP && t <= HEVC_NAL_RSV_IRAP_VCL23;
}
constexpr bool is_hevc_idr(unsigned t) {
  return t == HEVC_NAL_IDR_W_RADL || t == HEVC_NAL_IDR_N_LP;
}
constexpr bool is_hevc_bla(unsigned t) { return t >= HEVC_NAL_BLA_W_LP && t <= HEVC_NAL_BLA_N_LP; }
constexpr bool is_hevc_rasl(unsigned t) { return t == HEVC_NAL_RASL_N || t == HEVC_NAL_RASL_R; }
constexpr bool is_hevc_radl(unsigned t) { return t == HEVC_NAL_RADL_N || t == HEVC_NAL_RADL_R; }
// A sub-layer non-reference picture (7.4.2.2): TRAIL_N, TSA_N, STSA_N, RADL_N, RASL_N and
// RSV_VCL_N10/12/14.
constexpr bool is_hevc_sub_layer_non_reference(unsigned t) {
  return t <= HEVC_NAL_RSV_VCL_N14 && t % 2 == 0;
}
// The non-VCL types that, before the first slice of a picture, belong to its access unit
// (7.4.2.4.4): VPS, SPS, PPS, access unit delimiter, prefix SEI, 41..44 and 48..55.
constexpr bool opens_hevc_access_unit(unsigned t) {
  return (t >= HEVC_NAL_VPS && t <= HEVC_NAL_AUD) || t == HEVC_NAL_PREFIX_SEI ||
         (t >= HEVC_NAL_RSV_NVCL41 && t <= HEVC_NAL_RSV_NVCL44) ||
         (t >= HEVC_NAL_UNSPEC48 && t <= HEVC_NAL_UNSPEC55);
}

}  // namespace v3c
