// What the SEI payload descriptors share (ISO/IEC 23090-5 8.3.8 and Annex F, ISO/IEC 23090-29
// Annex F): the context a payload needs from outside its NAL unit, and the element kinds the
// visitors do not have themselves: i(n), st(v), fl(32), u(v) of a width read from the stream and
// the 0xFF-extended byte codes of payloadType and payloadSize.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "v3c/syntax/bit_reader.hpp"
#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// What the atlas frame timing SEI message needs: CabDabDelaysPresentFlag of the HRD of the
// active ASPS (hrd_nal_parameters_present_flag || hrd_acl_parameters_present_flag of its VUI)
// and the lengths of the buffering period SEI message in force.
struct SeiHrdContext {
  bool CabDabDelaysPresentFlag = false;
  uint8_t bp_max_sub_layers_minus1 = 0;
  uint8_t bp_au_cab_removal_delay_length_minus1 = 0;
  uint8_t bp_dab_output_delay_length_minus1 = 0;
};

// What an SEI RBSP needs from outside it.
struct SeiContext {
  static constexpr uint8_t NAL_PREFIX_NSEI = 43;
  static constexpr uint8_t NAL_SUFFIX_NSEI = 44;
  static constexpr uint8_t NAL_PREFIX_ESEI = 45;
  static constexpr uint8_t NAL_SUFFIX_ESEI = 46;

  // nal_unit_type of the NAL unit: the prefix types select the prefix list of sei_payload().
  uint8_t nal_unit_type = NAL_PREFIX_NSEI;
  // HRD information for atlas_frame_timing; nullptr when unknown (the payload stays bytes). A
  // buffering_period earlier in the same RBSP replaces its bp_* fields for what follows.
  const SeiHrdContext* hrd = nullptr;

  constexpr bool prefix() const {
    return nal_unit_type == NAL_PREFIX_NSEI || nal_unit_type == NAL_PREFIX_ESEI;
  }
};

// SEI payloadType values of the atlas sub-bitstream (../shared/reference/V3C-TABLES.md).
enum SeiPayloadType : uint16_t {
  SEI_BUFFERING_PERIOD = 0,
  SEI_ATLAS_FRAME_TIMING = 1,
  SEI_FILLER_PAYLOAD = 2,
  SEI_USER_DATA_REGISTERED_ITU_T_T35 = 3,
  SEI_USER_DATA_UNREGISTERED = 4,
  SEI_RECOVERY_POINT = 5,
  SEI_NO_RECONSTRUCTION = 6,
  SEI_TIME_CODE = 7,
  SEI_MANIFEST = 8,
  SEI_PREFIX_INDICATION = 9,
  SEI_ACTIVE_SUB_BITSTREAMS = 10,
  SEI_COMPONENT_CODEC_MAPPING = 11,
  SEI_SCENE_OBJECT_INFORMATION = 12,
  SEI_OBJECT_LABEL_INFORMATION = 13,
  SEI_PATCH_INFORMATION = 14,
  SEI_VOLUMETRIC_RECTANGLE_INFORMATION = 15,
  SEI_ATLAS_OBJECT_INFORMATION = 16,
  SEI_VIEWPORT_CAMERA_PARAMETERS = 17,
  SEI_VIEWPORT_POSITION = 18,
  SEI_DECODED_ATLAS_INFORMATION_HASH = 19,
  SEI_ATTRIBUTE_TRANSFORMATION_PARAMS = 64,
  SEI_OCCUPANCY_SYNTHESIS = 65,
  SEI_GEOMETRY_SMOOTHING = 66,
  SEI_ATTRIBUTE_SMOOTHING = 67,
  SEI_VPCC_REGISTERED = 68,
  SEI_VDMC_REGISTERED = 192,
};

// Sub-types of the V-DMC registered SEI message (ISO/IEC 23090-29 F.2.2).
enum VdmcSeiPayloadType : uint8_t {
  VDMC_SEI_ZIPPERING = 0,
  VDMC_SEI_SUBMESH_SOI_RELATIONSHIP_INDICATION = 1,
  VDMC_SEI_SUBMESH_DISTORTION_INDICATION = 2,
  VDMC_SEI_LOD_EXTRACTION_INFORMATION = 3,
  VDMC_SEI_TILE_SUBMESH_MAPPING = 4,
  VDMC_SEI_ATTRIBUTE_EXTRACTION_INFORMATION = 5,
};

namespace names {
const char* sei_payload_type(uint64_t v);       // the atlas payloadType, reserved ones included
const char* vdmc_sei_payload_type(uint64_t v);  // V-DMC registered sub-types
}  // namespace names

// Whether sei_payload() of the NAL unit kind lists payloadType (parsed or kept as MIV bytes);
// any other type is reserved_message(). The suffix list follows the V-DMC test model v14, which
// adds the V-PCC, MIV and V-DMC registered types to the four of ISO/IEC 23090-5.
bool sei_payload_listed(uint64_t payloadType, bool prefix);

namespace sei_detail {

// Ceil(Log2(x)) of the specification for x >= 1 (0 for x <= 1).
constexpr unsigned ceil_log2(uint64_t x) {
  unsigned n = 0;
  while (n < 64 && (uint64_t{1} << n) < x) ++n;
  return n;
}

// The bytes that code `value` as 0xFF bytes then a last byte below 0xFF.
std::vector<uint8_t> ff_code(uint64_t value);
// Reading st(v): the number of bytes up to and including the terminating null byte, or 0 when
// none comes before the end of the range.
uint64_t st_length(const BitReader& at);
// The position of the last bit equal to 1 before the end of the range, or the end when none.
uint64_t last_one_bit(const BitReader& at);

constexpr float as_float(uint32_t bits) { return std::bit_cast<float>(bits); }
constexpr uint32_t float_bits(float f) { return std::bit_cast<uint32_t>(f); }

// u(v) whose width is computed from the stream.
template <class V, class T>
Status u_v(V& v, uint64_t n, const Name& name, T& field);

// i(n): a two's complement integer of n bits (1..32), msb first.
template <class V, class T>
Status i_n(V& v, uint64_t n, const Name& name, T& field);

// st(v): a null-terminated UTF-8 string; one bytes event that includes the null byte.
template <class V, class S>
Status st(V& v, const Name& name, S& s);

// A value coded as bytes equal to 0xFF, each adding 255, then a last byte below 0xFF. The bytes
// themselves are the structure, so that rewriting gives them back exactly; `value` is their sum.
template <class V, class Vec>
Status ff_coded(V& v, const char* name, Vec& bytes, uint64_t& value);

// Visits the alternative T of a payload variant: emplaced when reading, required when writing.
template <class T, class V, class Var, class F>
Status as_alternative(V& v, Var& var, const char* what, F&& f) {
  if constexpr (V::reading) {
    return f(var.template emplace<T>());
  } else {
    const T* x = std::get_if<T>(&var);
    if (!x)
      return v.fail(std::string("the structure does not hold the ") + what +
                    " its payload type announces");
    return f(*x);
  }
}

// The bytes from here to the end of a payload of payloadSize bytes of which `used` are read:
// the count comes from payloadSize when reading and from the structure when writing (leaving
// the range then checks that both agree).
template <class V, class B>
Status rest_of_payload(V& v, const Name& name, B& field, uint64_t payloadSize, uint64_t used);

}  // namespace sei_detail
}  // namespace v3c
