// The coding tools an HEVC sub-bitstream enables beyond those of version 1 (range, screen
// content coding, multilayer and 3-D extensions), read from its parameter sets, so that a
// decoder lacking one can refuse the stream instead of decoding it wrongly.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "v3c/syntax/status.hpp"

namespace v3c {

// The tools the SPS and PPS NAL units among `nal_units` enable, by name (e.g.
// "palette_mode", "adaptive_colour_transform"), each once, in a fixed order. Each NAL unit is
// given from its 2-byte header on, emulation prevention included. A parameter set that cannot
// be read fails `status`; the tools found until then are returned.
std::vector<std::string> hevc_tools_enabled(std::span<const std::span<const uint8_t>> nal_units,
                                            Status& status);

}  // namespace v3c
