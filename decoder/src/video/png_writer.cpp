#include "v3c/decoder/video/png_writer.hpp"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <limits>

namespace v3c::video {
namespace {

Status fail(const std::string& path, const std::string& message) {
  return Status(Error{path + ": " + message, {}, 0});
}

}  // namespace

Status write_png(const std::string& path, const RgbImage& image) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return fail(path, "cannot create a PNG writer: " + OIIO::geterror());
  const OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 3,
                             OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec)) return fail(path, "cannot open: " + out->geterror());
  const bool written = out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data());
  const bool closed = out->close();
  if (!written || !closed) return fail(path, "cannot write: " + out->geterror());
  return {};
}

Status read_rgb(const std::string& path, RgbImage& image) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return fail(path, "cannot open: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.nchannels < 3 || spec.width <= 0 || spec.height <= 0)
    return fail(path, "not an RGB image");
  image.width = static_cast<uint32_t>(spec.width);
  image.height = static_cast<uint32_t>(spec.height);
  image.pixels.resize(size_t{image.width} * image.height * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, image.pixels.data()))
    return fail(path, "cannot read: " + in->geterror());
  in->close();
  return {};
}

double psnr(const RgbImage& a, const RgbImage& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size() ||
      a.pixels.empty())
    return 0.0;
  double sum = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const double d = double(a.pixels[i]) - double(b.pixels[i]);
    sum += d * d;
  }
  if (sum == 0.0) return std::numeric_limits<double>::infinity();
  const double mse = sum / double(a.pixels.size());
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace v3c::video
