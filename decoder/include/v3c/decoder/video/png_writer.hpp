// PNG files of RGB images, through OpenImageIO in the image module (loaded on first use).
#pragma once

#include <string>

#include "v3c/decoder/video/yuv_to_rgb.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::video {

Status write_png(const std::string& path, const RgbImage& image);
// Reads any image OpenImageIO knows as 8-bit RGB (alpha dropped).
Status read_rgb(const std::string& path, RgbImage& image);
// PSNR in dB over all samples of two images of one size (infinity when identical).
double psnr(const RgbImage& a, const RgbImage& b);
// "OpenImageIO 2.4.4", loading the image module; the reason when it cannot be loaded.
std::string image_library_version();

}  // namespace v3c::video
