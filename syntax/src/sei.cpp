// The non-template parts of the SEI layer: payload type names and lists, the byte scans of st(v)
// and sp_reserved_payload_extension_data, and finalize_sei_message().
#include "v3c/syntax/sei/sei.hpp"

#include <array>
#include <utility>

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
