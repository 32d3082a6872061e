// A video sub-bitstream (NAL units with 4-byte lengths) as an Annex-B byte stream
// (ITU-T H.265 Annex B): each NAL unit behind a 4-byte start code 00 00 00 01.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c {

std::vector<uint8_t> to_annex_b(const VideoSubBitstream& video);

}  // namespace v3c
