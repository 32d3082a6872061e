// Decoding of one V3C video sub-bitstream (a V3C_OVD, V3C_GVD, V3C_AVD or V3C_PVD unit) with
// libavcodec: every picture in output order, the decoder flushed at the end of the unit.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>

#include "v3c/decoder/video/picture.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/status.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::video {

// Called once per picture in output order; return false to stop decoding.
using PictureFn = std::function<bool(const Picture&)>;

struct DecodeOptions {
  uint64_t max_pictures = 0;  // 0: all
  // max_frame_memory and max_memory are checked on each SPS before decoding (and passed to
  // libavcodec as max_pixels), max_frame_time after each call into the decoder.
  Limits limits = {};
};

// "GVD unit (atlas 0, map 0)": how errors name a unit.
std::string describe_unit(const V3cUnitHeader& header);

// Decodes a video unit (its NAL units, in the codec of its VPS). Refuses a codec that cannot be
// decoded, an HEVC stream enabling a tool the linked libavcodec lacks ("not supported: ..."),
// and pictures over the limits.
Status decode_unit(const V3cUnit& unit, const PictureFn& on_picture, DecodeOptions options = {});

// Whether a failure of decode_unit is the decoder's (a codec or tool it lacks), not the stream's.
bool is_not_supported(const Status& status);

// The same for an Annex-B byte stream; `what` names it in errors.
Status decode_annex_b(std::span<const uint8_t> stream, VideoCodec codec, const std::string& what,
                      const PictureFn& on_picture, DecodeOptions options = {});

}  // namespace v3c::video
