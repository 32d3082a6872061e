#include "v3c/decoder/video/hevc_tool_support.hpp"

#include <array>
#include <cstdint>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavcodec/version.h>
}

namespace v3c::video {
namespace {

struct ToolSupport {
  const char* name;
  unsigned since;  // the first LIBAVCODEC_VERSION_INT that decodes it; kNever: none
};

constexpr unsigned kNever = 0xffffffffu;
constexpr unsigned kAlways = 0;
// FFmpeg 6.1: the HEVC screen-content-coding extension (palette, intra block copy, ACT).
constexpr unsigned kScc = AV_VERSION_INT(60, 31, 0);

// Names as hevc_tools_enabled gives them. FFmpeg's HEVC decoder reads three range-extension
// flags whose tools it does not implement (it logs "... not yet implemented" and goes on):
// those count as unsupported in every version.
constexpr std::array kTools{
    // Range extensions (H.265 7.3.2.2.2, 7.3.2.3.2).
    ToolSupport{"range_extension", kAlways},
    ToolSupport{"transform_skip_rotation", kAlways},
    ToolSupport{"transform_skip_context", kAlways},
    ToolSupport{"implicit_rdpcm", kAlways},
    ToolSupport{"explicit_rdpcm", kAlways},
    ToolSupport{"extended_precision_processing", kNever},
    ToolSupport{"intra_smoothing_disabled", kAlways},
    ToolSupport{"high_precision_offsets", kNever},
    ToolSupport{"persistent_rice_adaptation", kAlways},
    ToolSupport{"cabac_bypass_alignment", kNever},
    ToolSupport{"large_transform_skip", kAlways},
    ToolSupport{"cross_component_prediction", kAlways},
    ToolSupport{"chroma_qp_offset_list", kAlways},
    ToolSupport{"sao_offset_scaling", kAlways},
    // Multilayer and 3-D extensions: not decoded.
    ToolSupport{"multilayer_extension", kNever},
    ToolSupport{"3d_extension", kNever},
    // Screen content coding extensions (H.265 7.3.2.2.3, 7.3.2.3.3).
    ToolSupport{"scc_extension", kScc},
    ToolSupport{"intra_block_copy", kScc},
    ToolSupport{"palette_mode", kScc},
    ToolSupport{"adaptive_colour_transform", kScc},
    ToolSupport{"motion_vector_resolution_control", kScc},
    ToolSupport{"intra_boundary_filtering_disabled", kScc},
    // sps/pps_extension_4bits: extension data a decoder of this version ignores (7.4.3.2.1).
    ToolSupport{"extension_data", kAlways},
};

}  // namespace

bool libavcodec_supports(const std::string& tool) {
  const unsigned linked = avcodec_version();
  for (const ToolSupport& t : kTools)
    if (tool == t.name) return t.since != kNever && linked >= t.since;
  return false;
}

std::vector<std::string> unsupported_tools(std::span<const std::string> tools) {
  std::vector<std::string> out;
  for (const std::string& t : tools)
    if (!libavcodec_supports(t)) out.push_back(t);
  return out;
}

std::string libavcodec_version() {
  const unsigned v = avcodec_version();
  return std::to_string(v >> 16) + "." + std::to_string((v >> 8) & 0xff) + "." +
         std::to_string(v & 0xff);
}

}  // namespace v3c::video
