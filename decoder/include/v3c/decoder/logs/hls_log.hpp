// The reference decoder's high-level syntax log (V-DMC test model v14,
// *_conformance_dec_hls_md5.txt): per atlas frame in decoding order, the MD5 of the test model's
// byte string of the ASPS and AFPS its last tile refers to (their values re-serialised, not
// their bits; docs/hashes.md), after a line for each SEI message of the frame the model hashes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "v3c/decoder/atlas/atlas_decoder.hpp"
#include "v3c/syntax/sei/vdmc_sei.hpp"

namespace v3c::decoder {

inline constexpr const char* kHlsLogHeader = "**********HIGH LEVEL SYNTAX**********";

// The model's byte string of a parameter-set pair: the ASPS's common and V-DMC parts, then the
// AFPS's.
std::vector<uint8_t> hls_bytes(const AtlasSequenceParameterSet& asps,
                               const AtlasFrameParameterSet& afps);
// The model's byte string of a zippering SEI message.
std::vector<uint8_t> zippering_bytes(const Zippering& z);

struct HlsLogFrame {
  uint64_t decode_index = 0;
  std::vector<std::string> lines;  // its SEI lines, then its HLSMD5 line
  // An SEI message the model hashes whose byte string v3c does not make (the log would lack it).
  std::optional<std::string> unsupported;
};
HlsLogFrame hls_log_frame(const DecodedAtlasFrame& frame);

}  // namespace v3c::decoder
