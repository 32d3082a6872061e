// The NAL unit types of the atlas sub-bitstream (ISO/IEC 23090-5 Table 4) and of the base-mesh
// and AC-displacement sub-bitstreams (ISO/IEC 23090-29, one table for both), and the classes the
// decoding processes test them by.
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
  NAL_AUD = 38,
  NAL_V3C_AUD = 39,
  NAL_EOS = 40,
  NAL_EOB = 41,
  NAL_FD = 42,
  NAL_PREFIX_NSEI = 43,
  NAL_SUFFIX_NSEI = 44,
  NAL_PREFIX_ESEI = 45,
  NAL_SUFFIX_ESEI = 46,
  NAL_AAPS = 47,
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
constexpr bool is_atlas_sei_nal_unit(unsigned t) {
  return t >= NAL_PREFIX_NSEI && t <= NAL_SUFFIX_ESEI;
}

// Base-mesh and AC-displacement NAL unit types (30 and 31 are the family's SPS and FPS).
enum MeshNalUnitType : unsigned {
  MESH_NAL_TRAIL_N = 0,
  MESH_NAL_SKIP_R = 11,
  MESH_NAL_BLA_W_LP = 16,
  MESH_NAL_IDR_N_LP = 20,
  MESH_NAL_CRA = 21,
  MESH_NAL_SPS = 30,  // BMSPS, DSPS
  MESH_NAL_FPS = 31,  // BMFPS, DFPS
  MESH_NAL_AUD = 32,  // base mesh only
  MESH_NAL_EOS = 33,
  MESH_NAL_EOB = 34,
  MESH_NAL_FD = 35,
  MESH_NAL_PREFIX_NSEI = 36,  // base mesh only, as the SEI types below
  MESH_NAL_SUFFIX_NSEI = 37,
  MESH_NAL_PREFIX_ESEI = 38,
  MESH_NAL_SUFFIX_ESEI = 39,
};

// BLA and IDR frames of the mesh sub-bitstreams: the frame order count starts again.
constexpr bool mesh_restarts_order_count(unsigned t) {
  return t >= MESH_NAL_BLA_W_LP && t <= MESH_NAL_IDR_N_LP;
}
// Coded frames of the mesh sub-bitstreams (submesh layers, displacement layers).
constexpr bool is_mesh_coded_frame_nal_unit(unsigned t) {
  return t <= MESH_NAL_SKIP_R || (t >= MESH_NAL_BLA_W_LP && t <= MESH_NAL_CRA);
}
// Intra random access point frames of the mesh sub-bitstreams, reserved IRAP types included.
constexpr bool is_mesh_irap_nal_unit(unsigned t) { return t >= MESH_NAL_BLA_W_LP && t <= 23; }
// The headers of both families read their no-output-of-prior-frames flag for types 16..29 (the
// IRAP range, reserved types included): is_irap_nal_unit.

}  // namespace v3c
