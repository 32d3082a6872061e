// YUV to 8-bit RGB as the V-DMC test model's decoder converts its texture video: BT.709,
// limited range, chroma 4:2:0 upsampled with the model's default filter (UF_F0: luma-site
// samples copied, half-sample positions interpolated with 4-tap filters), arithmetic in float.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/decoder/video/picture.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::video {

struct RgbImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> pixels;  // R, G, B interleaved, row by row
};

// 4:2:0 and 4:4:4 pictures of 8 to 16 bits; others fail.
Status yuv_to_rgb_bt709(const Picture& picture, RgbImage& out);
// Whether yuv_to_rgb_bt709 converts pictures of this format; the reason when it does not.
Status yuv_to_rgb_supported(ChromaFormat format);

}  // namespace v3c::video
