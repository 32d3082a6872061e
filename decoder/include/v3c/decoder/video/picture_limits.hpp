// The pictures an HEVC stream's sequence parameter sets announce, checked against the resource
// limits before anything is decoded: one picture against Limits::max_frame_memory, the decoded
// picture buffer that the SPS asks for against Limits::max_memory.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/status.hpp"
#include "v3c/syntax/video/hevc_sps.hpp"

namespace v3c::video {

// Bytes of one decoded picture of `sps`: width * height * planes * bytes per sample.
uint64_t picture_bytes(const HevcSps& sps);

// Pictures the decoder holds at once for `sps`: its DPB (sps_max_dec_pic_buffering_minus1 + 1
// of the highest sub-layer, at most MaxDpbSize 16) and the picture being output.
uint64_t held_pictures(const HevcSps& sps);

// Reads every SPS among `nal_units` (each from its 2-byte header on) and checks its pictures.
// `what` names the stream in errors.
Status check_picture_limits(std::span<const std::span<const uint8_t>> nal_units,
                            const Limits& limits, const std::string& what);

}  // namespace v3c::video
