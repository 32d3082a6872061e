// The NAL units of an Annex-B byte stream (ITU-T H.265 Annex B), each from its header on.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace v3c::video {

std::vector<std::span<const uint8_t>> split_annex_b(std::span<const uint8_t> stream);

}  // namespace v3c::video
