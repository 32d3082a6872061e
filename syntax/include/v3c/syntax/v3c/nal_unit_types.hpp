// The NAL unit types of the atlas, base-mesh and displacement sub-bitstreams (ISO/IEC 23090-5
// Table 4, which ISO/IEC 23090-29 follows for its sub-bitstreams) and the classes the decoding
// processes test them by.
#pragma once

namespace v3c {

enum AtlasNalUnitType : unsigned {
  NAL_TRAIL_N = 0,
  NAL_RSV_ACL_N12 = 12,
  NAL_BLA_W_LP = 16,
  NAL_BLA_W_RADL = 17,
  NAL_BLA_N_LP = 18,
  NAL_GBLA_W_LP = 19,
  NAL_GBLA_W_RADL = 20,
  NAL_GBLA_N_LP = 21,
  NAL_IDR_W_RADL = 22,
  NAL_IDR_N_LP = 23,
  NAL_GIDR_W_RADL = 24,
  NAL_GIDR_N_LP = 25,
  NAL_CRA = 26,
  NAL_GCRA = 27,
  NAL_RSV_IRAP_ACL_29 = 29,
  NAL_ASPS = 36,
  NAL_AFPS = 37,
};

// Intra random access point coded frames, reserved IRAP types included (16..29).
constexpr bool is_irap_nal_unit(unsigned t) {
  return t >= NAL_BLA_W_LP && t <= NAL_RSV_IRAP_ACL_29;
}
// BLA, GBLA, IDR and GIDR frames: the frame order count starts again (8.2.3.1).
constexpr bool restarts_order_count(unsigned t) { return t >= NAL_BLA_W_LP && t <= NAL_GIDR_N_LP; }
// Coded frames (tile layers, submesh layers, displacement layers): the non-reserved ACL types.
constexpr bool is_coded_frame_nal_unit(unsigned t) {
  return t < NAL_RSV_ACL_N12 || (t >= NAL_BLA_W_LP && t <= NAL_GCRA);
}

}  // namespace v3c
