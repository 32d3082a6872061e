// PNG files of RGB images, encoded by libavcodec's PNG encoder; images read through OpenImageIO in
// the image module (loaded on first use).
#pragma once

#include <functional>
#include <span>
#include <string>

#include "v3c/decoder/video/yuv_to_rgb.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::video {

// zlib's compression levels: 1 is the fastest that compresses, 9 the smallest files.
inline constexpr int kPngFastest = 1;
inline constexpr int kPngSmallest = 9;
// Encodes `image` as a PNG file and hands its bytes to `consume` (they live as long as the
// call); `image` is released first. `what` names the file in an error; `consume` false: a write
// failure, already reported.
Status encode_png(RgbImage&& image, int level,
                  const std::function<bool(std::span<const uint8_t>)>& consume,
                  const std::string& what = "PNG");
// Reads any image OpenImageIO knows as 8-bit RGB (alpha dropped).
Status read_rgb(const std::string& path, RgbImage& image);
// PSNR in dB over all samples of two images of one size (infinity when identical).
double psnr(const RgbImage& a, const RgbImage& b);
// "OpenImageIO 2.4.4", loading the image module; the reason when it cannot be loaded.
std::string image_library_version();

}  // namespace v3c::video
