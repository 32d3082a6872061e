// A video sub-bitstream (NAL units with 4-byte lengths) as an Annex-B byte stream
// (ITU-T H.265 Annex B): each NAL unit behind a 4-byte start code 00 00 00 01; and one NAL unit
// as bytes.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c {

std::vector<uint8_t> to_annex_b(const VideoSubBitstream& video);

// Appends the NAL unit from its header on (the header written from its fields, then the
// payload) to `out`, as a decoder or an HEVC parameter-set reader takes it.
[[nodiscard]] Status append_nal_unit(const VideoNalUnit& nal, VideoCodec codec,
                                     std::vector<uint8_t>& out);

}  // namespace v3c
