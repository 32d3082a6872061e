// Which HEVC coding tools (as named by hevc_tools_enabled) the linked libavcodec decodes. The
// range extensions are there in every version we build with, except extended precision, high
// precision offsets and CABAC bypass alignment, which FFmpeg does not implement; the
// screen-content-coding tools arrived with libavcodec 60.31 (FFmpeg 6.1). A tool name not known
// here counts as unsupported.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace v3c::video {

bool libavcodec_supports(const std::string& tool);
// Those of `tools` the linked libavcodec lacks, in their order.
std::vector<std::string> unsupported_tools(std::span<const std::string> tools);
std::string libavcodec_version();

}  // namespace v3c::video
