// SEI RBSPs of the atlas sub-bitstream: sei_rbsp (ISO/IEC 23090-5 8.3.6.4), sei_message (8.3.8)
// and sei_payload (F.2.1) with every payload type of the atlas SEI table: parsed where the
// syntax is specified (ISO/IEC 23090-5 Annex F and H, ISO/IEC 23090-29 Annex F), one bytes
// element with an info diagnostic for the others (MIV 128..135, reserved types).
//
// The byte codes of payloadType and payloadSize, the more_rbsp_data() answers and the trailing
// bits of each payload (sp_reserved_payload_extension_data, sp_payload_bit_equal_to_one and
// zero) are kept in the structures, so that writing what was read gives the same bytes.
// finalize_sei_message() fills them in for a structure built by hand.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "v3c/syntax/sei/decoded_atlas_information_hash.hpp"
#include "v3c/syntax/sei/sei_basic.hpp"
#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/sei/vdmc_sei.hpp"
#include "v3c/syntax/sei/viewport.hpp"
#include "v3c/syntax/sei/volumetric_annotation.hpp"
#include "v3c/syntax/sei/vpcc_sei.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// One alternative per payload type; ReservedSeiMessage for every type kept as bytes.
using SeiPayloadData =
    std::variant<ReservedSeiMessage, BufferingPeriod, AtlasFrameTiming, FillerPayload,
                 UserDataRegisteredItuTT35, UserDataUnregistered, RecoveryPoint, NoReconstruction,
                 TimeCode, SeiManifest, SeiPrefixIndication, ActiveSubBitstreams,
                 ComponentCodecMapping, SceneObjectInformation, ObjectLabelInformation,
                 PatchInformation, VolumetricRectangleInformation, AtlasObjectInformation,
                 ViewportCameraParameters, ViewportPosition, DecodedAtlasInformationHash,
                 AttributeTransformationParams, OccupancySynthesis, GeometrySmoothing,
                 AttributeSmoothing, VpccRegisteredSei, VdmcRegisteredSei>;

struct SeiPayload {
  SeiPayloadData data;
  // The end of sei_payload(): more_data_in_payload() as read, then the length in bits and the
  // value of sp_reserved_payload_extension_data (in pieces of 64 bits, the last one shorter).
  bool more_data_in_payload = false;
  uint64_t sp_reserved_payload_extension_length = 0;
  std::vector<uint64_t> sp_reserved_payload_extension_data;
  bool operator==(const SeiPayload&) const = default;
};

struct SeiMessage {
  std::vector<uint8_t> sm_payload_type_byte;  // 0xFF-extended, as in the stream
  std::vector<uint8_t> sm_payload_size_byte;
  uint64_t payloadType = 0;  // derived: the sum of sm_payload_type_byte
  uint64_t payloadSize = 0;  // derived: the sum of sm_payload_size_byte
  SeiPayload payload;
  bool more_rbsp_data = false;  // more_rbsp_data() after this message, as read
  bool operator==(const SeiMessage&) const = default;
};

struct SeiRbsp {
  std::vector<SeiMessage> messages;
  bool operator==(const SeiRbsp&) const = default;
};

// Fills in the derived and framing fields of a message built by hand from payloadType and the
// payload: sm_payload_type_byte, payloadSize, sm_payload_size_byte, more_data_in_payload (set
// when the payload does not end on a byte boundary or carries extension data).
Status finalize_sei_message(SeiMessage& m, const SeiContext& ctx);
// The same for every message, and the more_rbsp_data answers.
Status finalize_sei_rbsp(SeiRbsp& s, const SeiContext& ctx);

namespace sei_detail {

// The body of sei_payload(): the payload structure of payloadType, by the list of its NAL kind.
template <class V, class P>
Status sei_payload_body(V& v, P& p, uint64_t payloadType, uint64_t payloadSize,
                        const SeiContext& ctx) {
  auto& d = p.data;
  const char* name = names::sei_payload_type(payloadType);
  if (!sei_payload_listed(payloadType, ctx.prefix())) {
    if (sei_payload_listed(payloadType, !ctx.prefix())) {
      v.diagnose(Severity::warning, "sei-payload-wrong-nal-type",
                 std::string(name) + " (payloadType " + std::to_string(payloadType) + ") is a " +
                     (ctx.prefix() ? "suffix" : "prefix") + " SEI message but is in a " +
                     (ctx.prefix() ? "prefix" : "suffix") +
                     " SEI NAL unit: kept as bytes (reserved_message)");
    } else {
      v.diagnose(Severity::info, "sei-payload-not-parsed",
                 "payloadType " + std::to_string(payloadType) + " is reserved: kept as bytes");
    }
    return as_alternative<ReservedSeiMessage>(
        v, d, "reserved_message", [&](auto& x) { return reserved_message(v, x, payloadSize); });
  }
  switch (payloadType) {
    case SEI_BUFFERING_PERIOD:
      return as_alternative<BufferingPeriod>(v, d, name,
                                             [&](auto& x) { return buffering_period(v, x); });
    case SEI_ATLAS_FRAME_TIMING:
      return as_alternative<AtlasFrameTiming>(
          v, d, name, [&](auto& x) { return atlas_frame_timing(v, x, payloadSize, ctx.hrd); });
    case SEI_FILLER_PAYLOAD:
      return as_alternative<FillerPayload>(
          v, d, name, [&](auto& x) { return filler_payload(v, x, payloadSize); });
    case SEI_USER_DATA_REGISTERED_ITU_T_T35:
      return as_alternative<UserDataRegisteredItuTT35>(
          v, d, name, [&](auto& x) { return user_data_registered_itu_t_t35(v, x, payloadSize); });
    case SEI_USER_DATA_UNREGISTERED:
      return as_alternative<UserDataUnregistered>(
          v, d, name, [&](auto& x) { return user_data_unregistered(v, x, payloadSize); });
    case SEI_RECOVERY_POINT:
      return as_alternative<RecoveryPoint>(v, d, name,
                                           [&](auto& x) { return recovery_point(v, x); });
    case SEI_NO_RECONSTRUCTION:
      return as_alternative<NoReconstruction>(v, d, name,
                                              [&](auto& x) { return no_reconstruction(v, x); });
    case SEI_TIME_CODE:
      return as_alternative<TimeCode>(v, d, name, [&](auto& x) { return time_code(v, x); });
    case SEI_MANIFEST:
      return as_alternative<SeiManifest>(v, d, name, [&](auto& x) { return sei_manifest(v, x); });
    case SEI_PREFIX_INDICATION:
      return as_alternative<SeiPrefixIndication>(
          v, d, name, [&](auto& x) { return sei_prefix_indication(v, x); });
    case SEI_ACTIVE_SUB_BITSTREAMS:
      return as_alternative<ActiveSubBitstreams>(
          v, d, name, [&](auto& x) { return active_sub_bitstreams(v, x); });
    case SEI_COMPONENT_CODEC_MAPPING:
      return as_alternative<ComponentCodecMapping>(
          v, d, name, [&](auto& x) { return component_codec_mapping(v, x); });
    case SEI_SCENE_OBJECT_INFORMATION:
      return as_alternative<SceneObjectInformation>(
          v, d, name, [&](auto& x) { return scene_object_information(v, x); });
    case SEI_OBJECT_LABEL_INFORMATION:
      return as_alternative<ObjectLabelInformation>(
          v, d, name, [&](auto& x) { return object_label_information(v, x); });
    case SEI_PATCH_INFORMATION:
      return as_alternative<PatchInformation>(v, d, name,
                                              [&](auto& x) { return patch_information(v, x); });
    case SEI_VOLUMETRIC_RECTANGLE_INFORMATION:
      return as_alternative<VolumetricRectangleInformation>(
          v, d, name, [&](auto& x) { return volumetric_rectangle_information(v, x); });
    case SEI_ATLAS_OBJECT_INFORMATION:
      return as_alternative<AtlasObjectInformation>(
          v, d, name, [&](auto& x) { return atlas_object_information(v, x); });
    case SEI_VIEWPORT_CAMERA_PARAMETERS:
      return as_alternative<ViewportCameraParameters>(
          v, d, name, [&](auto& x) { return viewport_camera_parameters(v, x); });
    case SEI_VIEWPORT_POSITION:
      return as_alternative<ViewportPosition>(v, d, name,
                                              [&](auto& x) { return viewport_position(v, x); });
    case SEI_DECODED_ATLAS_INFORMATION_HASH:
      return as_alternative<DecodedAtlasInformationHash>(
          v, d, name, [&](auto& x) { return decoded_atlas_information_hash(v, x); });
    case SEI_ATTRIBUTE_TRANSFORMATION_PARAMS:
      return as_alternative<AttributeTransformationParams>(
          v, d, name, [&](auto& x) { return attribute_transformation_params(v, x); });
    case SEI_OCCUPANCY_SYNTHESIS:
      return as_alternative<OccupancySynthesis>(v, d, name,
                                                [&](auto& x) { return occupancy_synthesis(v, x); });
    case SEI_GEOMETRY_SMOOTHING:
      return as_alternative<GeometrySmoothing>(v, d, name,
                                               [&](auto& x) { return geometry_smoothing(v, x); });
    case SEI_ATTRIBUTE_SMOOTHING:
      return as_alternative<AttributeSmoothing>(v, d, name,
                                                [&](auto& x) { return attribute_smoothing(v, x); });
    case SEI_VPCC_REGISTERED:
      return as_alternative<VpccRegisteredSei>(
          v, d, name, [&](auto& x) { return vpcc_registered_sei(v, x, payloadSize); });
    case SEI_VDMC_REGISTERED:
      return as_alternative<VdmcRegisteredSei>(
          v, d, name, [&](auto& x) { return vdmc_registered_sei(v, x, payloadSize); });
    default:  // listed but not parsed: the MIV payloads
      v.diagnose(Severity::info, "sei-payload-not-parsed",
                 std::string(name) + " (payloadType " + std::to_string(payloadType) +
                     ") is not parsed by this version: kept as bytes");
      return as_alternative<ReservedSeiMessage>(
          v, d, "reserved_message", [&](auto& x) { return reserved_message(v, x, payloadSize); });
  }
}

// The end of sei_payload(): when the payload syntax stops before 8 * payloadSize bits, or off a
// byte boundary, the reserved extension data, sp_payload_bit_equal_to_one and the zero bits.
template <class V, class P>
Status sei_payload_end(V& v, P& p, uint64_t end) {
  if constexpr (V::reading) p.more_data_in_payload = !(v.byte_aligned() && v.position() == end);
  if (!p.more_data_in_payload) return {};
  if constexpr (V::reading) {
    const uint64_t last_one = last_one_bit(v.bits());
    p.sp_reserved_payload_extension_length = last_one < end ? last_one - v.position() : 0;
  }
  const uint64_t bits = p.sp_reserved_payload_extension_length;
  TRY(v.resize(p.sp_reserved_payload_extension_data, (bits + 63) / 64, 1,
               "sp_reserved_payload_extension_data"));
  for (uint64_t i = 0; i * 64 < bits; ++i) {
    const auto n = static_cast<unsigned>(bits - i * 64 < 64 ? bits - i * 64 : 64);
    const Name name = bits <= 64 ? Name("sp_reserved_payload_extension_data")
                                 : Name("sp_reserved_payload_extension_data", i);
    TRY(v.u(n, name, p.sp_reserved_payload_extension_data[i]));
  }
  if (bits > 0)
    v.diagnose(Severity::info, "sei-payload-extension",
               std::to_string(bits) + " bits of sp_reserved_payload_extension_data");
  uint8_t one = 1;
  TRY(v.fixed(1, "sp_payload_bit_equal_to_one", one, 1));
  const auto k = static_cast<unsigned>((8 - (v.position() & 7)) & 7);
  uint8_t zeros = 0;
  if (k) TRY(v.fixed(k, "sp_payload_bit_equal_to_zero", zeros, 0));
  return {};
}

}  // namespace sei_detail

template <class V, class P>
Status sei_payload(V& v, P& p, uint64_t payloadType, uint64_t payloadSize, const SeiContext& ctx) {
  auto scope = v.scope("sei_payload", "ISO/IEC 23090-5 F.2.1");
  const uint64_t end = v.position() + 8 * payloadSize;
  TRY(sei_detail::sei_payload_body(v, p, payloadType, payloadSize, ctx));
  return sei_detail::sei_payload_end(v, p, end);
}

template <class V, class M>
Status sei_message(V& v, M& m, const SeiContext& ctx, size_t index = 0) {
  auto scope = v.scope(Name("sei_message", index), "ISO/IEC 23090-5 8.3.8");
  uint64_t type = 0;
  uint64_t size = 0;
  TRY(sei_detail::ff_coded(v, "sm_payload_type_byte", m.sm_payload_type_byte, type));
  TRY(v.infer("payloadType", m.payloadType, type, names::sei_payload_type));
  TRY(sei_detail::ff_coded(v, "sm_payload_size_byte", m.sm_payload_size_byte, size));
  TRY(v.infer("payloadSize", m.payloadSize, size));
  const char* name = names::sei_payload_type(type);
  v.attribute("payload_name", name ? name : "reserved");
  const std::string what = std::string("the sei_payload of payloadType ") + std::to_string(type) +
                           " (" + (name ? name : "reserved") + ")";
  Range r;
  TRY(v.enter(size, what.c_str(), r));
  TRY(sei_payload(v, m.payload, type, size, ctx));
  return v.leave(r);
}

template <class V, class S>
Status sei_rbsp(V& v, S& s, const SeiContext& ctx) {
  auto scope = v.scope("sei_rbsp", "ISO/IEC 23090-5 8.3.6.4");
  SeiContext local = ctx;
  SeiHrdContext hrd;
  if constexpr (V::reading) s.messages.clear();
  size_t i = 0;
  do {
    if constexpr (V::reading) {
      TRY(v.append(s.messages, "SEI messages"));
    } else if (i >= s.messages.size()) {
      return v.fail("sei_rbsp: more_rbsp_data is set after the last message of the structure");
    }
    auto& m = s.messages[i];
    TRY(sei_message(v, m, local, i));
    if (const auto* bp = std::get_if<BufferingPeriod>(&m.payload.data); bp && ctx.hrd) {
      hrd = with_buffering_period(*ctx.hrd, *bp);
      local.hrd = &hrd;
    }
    ++i;
  } while (v.more_rbsp_data(s.messages[i - 1].more_rbsp_data));
  if (i != s.messages.size())
    return v.fail("sei_rbsp: the structure holds " + std::to_string(s.messages.size()) +
                  " messages but more_rbsp_data ends it after " + std::to_string(i));
  return v.rbsp_trailing_bits();
}

}  // namespace v3c
