// The SEI layer of sei.hpp: payload type names and lists, the byte scans of st(v) and
// sp_reserved_payload_extension_data, finalize_sei_message(), and the descriptors with their
// instantiations.
#include "v3c/syntax/sei/sei.hpp"

#include <array>
#include <utility>

#include "out_of_line_variant_members.hpp"

namespace v3c {
namespace names {
namespace {

constexpr std::array<const char*, 20> kSeiPayload = {"buffering_period",
                                                     "atlas_frame_timing",
                                                     "filler_payload",
                                                     "user_data_registered_itu_t_t35",
                                                     "user_data_unregistered",
                                                     "recovery_point",
                                                     "no_reconstruction",
                                                     "time_code",
                                                     "sei_manifest",
                                                     "sei_prefix_indication",
                                                     "active_sub_bitstreams",
                                                     "component_codec_mapping",
                                                     "scene_object_information",
                                                     "object_label_information",
                                                     "patch_information",
                                                     "volumetric_rectangle_information",
                                                     "atlas_object_information",
                                                     "viewport_camera_parameters",
                                                     "viewport_position",
                                                     "decoded_atlas_information_hash"};

constexpr std::array<const char*, 5> kVpccSeiPayload = {"attribute_transformation_params",
                                                        "occupancy_synthesis", "geometry_smoothing",
                                                        "attribute_smoothing", "vpcc_registered"};

constexpr std::array<const char*, 8> kMivSeiPayload = {"viewing_space",
                                                       "viewing_space_handling",
                                                       "geometry_upscaling_parameters",
                                                       "atlas_view_enabled",
                                                       "omaf_v1_compatible",
                                                       "geometry_assistance",
                                                       "extended_geometry_assistance",
                                                       "miv_registered"};

constexpr std::array<const char*, 6> kVdmcSeiPayload = {"zippering",
                                                        "submesh_SOI_relationship_indication",
                                                        "submesh_distortion_indication",
                                                        "LoD_extraction_information",
                                                        "tile_submesh_mapping",
                                                        "attribute_extraction_information"};

}  // namespace

const char* sei_payload_type(uint64_t v) {
  if (v < kSeiPayload.size()) return kSeiPayload[v];
  if (v >= 64 && v < 64 + kVpccSeiPayload.size()) return kVpccSeiPayload[v - 64];
  if (v >= 128 && v < 128 + kMivSeiPayload.size()) return kMivSeiPayload[v - 128];
  if (v == SEI_VDMC_REGISTERED) return "vdmc_registered";
  return nullptr;
}

const char* vdmc_sei_payload_type(uint64_t v) {
  return v < kVdmcSeiPayload.size() ? kVdmcSeiPayload[v] : nullptr;
}

}  // namespace names

bool sei_payload_listed(uint64_t t, bool prefix) {
  if (prefix) return t <= 18 || (t >= 64 && t <= 68) || (t >= 128 && t <= 135) || t == 192;
  return t == 2 || t == 3 || t == 4 || t == 19 || t == 68 || (t >= 133 && t <= 135) || t == 192;
}

namespace sei_detail {

std::vector<uint8_t> ff_code(uint64_t value) {
  std::vector<uint8_t> bytes;
  for (; value >= 0xFF; value -= 0xFF) bytes.push_back(0xFF);
  bytes.push_back(static_cast<uint8_t>(value));
  return bytes;
}

uint64_t st_length(const BitReader& at) {
  BitReader r = at;
  uint64_t n = 0;
  while (r.bits_left() >= 8) {
    ++n;
    if (r.read(8) == 0) return n;
  }
  return 0;
}

uint64_t last_one_bit(const BitReader& at) {
  const uint8_t* data = at.data();
  for (uint64_t bit = at.end(); bit > at.position();) {
    --bit;
    if ((data[bit >> 3] >> (7 - (bit & 7))) & 1) return bit;
  }
  return at.end();
}

}  // namespace sei_detail

namespace {

// The payload type bytes nested in the registered SEI messages, from their derived types.
void finalize_registered(SeiPayloadData& d) {
  if (auto* x = std::get_if<VdmcRegisteredSei>(&d))
    x->vdmc_payload_type_byte = sei_detail::ff_code(x->vdmcPayloadType);
  if (auto* x = std::get_if<VpccRegisteredSei>(&d))
    x->vpcc_payload_type_byte = sei_detail::ff_code(x->vpccPayloadType);
}

}  // namespace

Status finalize_sei_message(SeiMessage& m, const SeiContext& ctx) {
  finalize_registered(m.payload.data);
  return finalize_sei_message_of<AtlasSeiFamily>(m, ctx);
}

Status finalize_sei_rbsp(SeiRbsp& s, const SeiContext& ctx) {
  SeiContext local = ctx;
  SeiHrdContext hrd;
  for (size_t i = 0; i < s.messages.size(); ++i) {
    auto& m = s.messages[i];
    TRY(finalize_sei_message(m, local));
    m.more_rbsp_data = i + 1 < s.messages.size();
    if (const auto* bp = std::get_if<BufferingPeriod>(&m.payload.data); bp && ctx.hrd) {
      hrd = with_buffering_period(*ctx.hrd, *bp);
      local.hrd = &hrd;
    }
  }
  return {};
}

}  // namespace v3c

namespace v3c::sei_detail {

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

}  // namespace v3c::sei_detail

namespace v3c {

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

namespace v3c::sei_detail {

template Status sei_payload_body(Measurer&, SeiPayload&, uint64_t, uint64_t, const SeiContext&);
template Status sei_payload_body(Measurer&, const SeiPayload&, uint64_t, uint64_t,
                                 const SeiContext&);
template Status sei_payload_body(Reader&, SeiPayload&, uint64_t, uint64_t, const SeiContext&);
template Status sei_payload_body(Writer&, SeiPayload&, uint64_t, uint64_t, const SeiContext&);
template Status sei_payload_body(Writer&, const SeiPayload&, uint64_t, uint64_t, const SeiContext&);

}  // namespace v3c::sei_detail

namespace v3c {

template Status sei_rbsp(Measurer&, const SeiRbsp&, const SeiContext&);
template Status sei_rbsp(Reader&, SeiRbsp&, const SeiContext&);
template Status sei_rbsp(Writer&, SeiRbsp&, const SeiContext&);
template Status sei_rbsp(Writer&, const SeiRbsp&, const SeiContext&);

// The members of SeiPayloadData, compiled here only (out_of_line_variant.hpp).
template class OutOfLineVariant<
    ReservedSeiMessage, BufferingPeriod, AtlasFrameTiming, FillerPayload, UserDataRegisteredItuTT35,
    UserDataUnregistered, RecoveryPoint, NoReconstruction, TimeCode, SeiManifest,
    SeiPrefixIndication, ActiveSubBitstreams, ComponentCodecMapping, SceneObjectInformation,
    ObjectLabelInformation, PatchInformation, VolumetricRectangleInformation,
    AtlasObjectInformation, ViewportCameraParameters, ViewportPosition, DecodedAtlasInformationHash,
    AttributeTransformationParams, OccupancySynthesis, GeometrySmoothing, AttributeSmoothing,
    VpccRegisteredSei, VdmcRegisteredSei>;

}  // namespace v3c
