#include "v3c/decoder/video/picture_limits.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "v3c/syntax/video/hevc_parameter_sets.hpp"

namespace v3c::video {
namespace {

constexpr uint64_t kMaxDpbSize = 16;  // ITU-T H.265 A.4.2

uint64_t sample_bytes(unsigned bit_depth) { return bit_depth > 8 ? 2 : 1; }

const char* chroma_name(uint32_t chroma_format_idc) {
  switch (chroma_format_idc) {
    case 0:
      return "4:0:0";
    case 1:
      return "4:2:0";
    case 2:
      return "4:2:2";
    default:
      return "4:4:4";
  }
}

}  // namespace

uint64_t picture_bytes(const HevcSps& sps) {
  const uint64_t w = sps.pic_width_in_luma_samples;
  const uint64_t h = sps.pic_height_in_luma_samples;
  const uint64_t luma = w * h * sample_bytes(sps.bit_depth_luma());
  uint64_t chroma_samples = 0;
  switch (sps.chroma_format_idc) {
    case 0:
      break;
    case 1:
      chroma_samples = ((w + 1) / 2) * ((h + 1) / 2);
      break;
    case 2:
      chroma_samples = ((w + 1) / 2) * h;
      break;
    default:
      chroma_samples = w * h;
  }
  return luma + 2 * chroma_samples * sample_bytes(sps.bit_depth_chroma());
}

uint64_t held_pictures(const HevcSps& sps) {
  const uint64_t dpb =
      sps.sub_layer_ordering.empty()
          ? kMaxDpbSize
          : uint64_t{sps.sub_layer_ordering.back().sps_max_dec_pic_buffering_minus1} + 1;
  return std::min(dpb, kMaxDpbSize) + 1;
}

Status check_picture_limits(std::span<const std::span<const uint8_t>> nal_units,
                            const Limits& limits, const std::string& what) {
  HevcParameterSets sets;
  for (size_t k = 0; k < nal_units.size(); ++k) {
    const std::span<const uint8_t> nal = nal_units[k];
    if (nal.size() < 2 || ((nal[0] >> 1) & 0x3f) != HEVC_NAL_SPS) continue;
    HevcNalUnitInfo info;
    if (Status st = read_hevc_nal_unit(nal, 0, sets, info, nullptr, limits); !st.ok())
      return Status(Error{
          fmt::format("{}: NAL unit {}: cannot read the SPS: {}", what, k, st.error().message),
          {},
          0});
    const HevcSps& sps = *info.sps;
    const std::string picture = fmt::format(
        "{}: NAL unit {} (SPS {}) announces {}x{} pictures in {} at {} bits", what, k,
        sps.sps_seq_parameter_set_id, sps.pic_width_in_luma_samples, sps.pic_height_in_luma_samples,
        chroma_name(sps.chroma_format_idc), std::max(sps.bit_depth_luma(), sps.bit_depth_chroma()));
    const uint64_t bytes = picture_bytes(sps);
    if (bytes > limits.max_frame_memory)
      return Status(
          Error{fmt::format("{}: {} a picture, over the limit of {} (raise it with {})", picture,
                            describe_bytes(bytes), describe_bytes(limits.max_frame_memory),
                            kMaxFrameMemoryOption),
                {},
                0});
    const uint64_t held = held_pictures(sps);
    if (held * bytes > limits.max_memory)
      return Status(Error{fmt::format("{}, of which the decoder holds {}: {}, over the limit of {} "
                                      "(raise it with {})",
                                      picture, held, describe_bytes(held * bytes),
                                      describe_bytes(limits.max_memory), kMaxMemoryOption),
                          {},
                          0});
  }
  return {};
}

}  // namespace v3c::video
