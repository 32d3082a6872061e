// PNG files of RGB images, written by libavcodec's PNG encoder; images read through OpenImageIO in
// the image module (loaded on first use).
#pragma once

#include <string>

#include "v3c/decoder/video/yuv_to_rgb.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::video {

// zlib's compression levels: 1 is the fastest that compresses, 9 the smallest files.
inline constexpr int kPngFastest = 1;
inline constexpr int kPngSmallest = 9;
// The PNG file of `image`; `what` names it in an error.
Status png_bytes(const RgbImage& image, int level, std::string& bytes,
                 const std::string& what = "PNG");
Status write_png(const std::string& path, const RgbImage& image, int level = 6);
// Reads any image OpenImageIO knows as 8-bit RGB (alpha dropped).
Status read_rgb(const std::string& path, RgbImage& image);
// PSNR in dB over all samples of two images of one size (infinity when identical).
double psnr(const RgbImage& a, const RgbImage& b);
// "OpenImageIO 2.4.4", loading the image module; the reason when it cannot be loaded.
std::string image_library_version();

}  // namespace v3c::video
