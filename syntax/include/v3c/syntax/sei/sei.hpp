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
#include "v3c/syntax/sei/sei_framing.hpp"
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

using SeiPayload = SeiPayloadOf<SeiPayloadData>;
using SeiMessage = SeiMessageOf<SeiPayload>;
using SeiRbsp = SeiRbspOf<SeiMessage>;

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

}  // namespace sei_detail

// The atlas's payload table (F.2.1) for the shared framing.
struct AtlasSeiFamily {
  using Context = SeiContext;
  static constexpr const char* kPayloadClause = "ISO/IEC 23090-5 F.2.1";
  static constexpr const char* kWhat = "the sei_payload";
  static const char* name(uint64_t type) { return names::sei_payload_type(type); }
  template <class V, class P>
  static Status body(V& v, P& p, uint64_t type, uint64_t size, const SeiContext& ctx) {
    return sei_detail::sei_payload_body(v, p, type, size, ctx);
  }
};

template <class V, class P>
Status sei_payload(V& v, P& p, uint64_t payloadType, uint64_t payloadSize, const SeiContext& ctx) {
  return sei_payload_of<AtlasSeiFamily>(v, p, payloadType, payloadSize, ctx);
}

template <class V, class M>
Status sei_message(V& v, M& m, const SeiContext& ctx, size_t index = 0) {
  return sei_message_of<AtlasSeiFamily>(v, m, ctx, index);
}

template <class V, class S>
Status sei_rbsp(V& v, S& s, const SeiContext& ctx) {
  SeiHrdContext hrd;
  return sei_rbsp_of<AtlasSeiFamily>(v, s, ctx, [&](const auto& m, SeiContext& local) {
    if (const auto* bp = std::get_if<BufferingPeriod>(&m.payload.data); bp && ctx.hrd) {
      hrd = with_buffering_period(*ctx.hrd, *bp);
      local.hrd = &hrd;
    }
  });
}

}  // namespace v3c
