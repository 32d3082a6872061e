#include "v3c/decoder/video/yuv_to_rgb.hpp"

#include <algorithm>
#include <cmath>

namespace v3c::video {
namespace {

// A plane of normalised samples: luma in [0, 1], chroma in [-0.5, 0.5].
struct FloatPlane {
  int width = 0;
  int height = 0;
  std::vector<float> v;
  float at(int x, int y) const {
    x = std::clamp(x, 0, width - 1);
    y = std::clamp(y, 0, height - 1);
    return v[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
  }
  float& set(int x, int y) {
    return v[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
  }
};

FloatPlane make(int width, int height) {
  FloatPlane p;
  p.width = width;
  p.height = height;
  p.v.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  return p;
}

// Limited-range (video) samples to normalised values.
FloatPlane normalise(const Plane& src, bool chroma) {
  const int bits = src.bit_depth;
  const double range = double(1 << (bits - 8)) * (chroma ? 224.0 : 219.0);
  const int offset = chroma ? 1 << (bits - 1) : 1 << (bits - 4);
  const float lo = chroma ? -0.5F : 0.F;
  const float hi = chroma ? 0.5F : 1.F;
  FloatPlane p = make(static_cast<int>(src.width), static_cast<int>(src.height));
  for (uint32_t y = 0; y < src.height; ++y)
    for (uint32_t x = 0; x < src.width; ++x) {
      const int s = src.sample(x, y) - offset;
      p.set(static_cast<int>(x), static_cast<int>(y)) =
          std::clamp(static_cast<float>(double(s) / range), lo, hi);
    }
  return p;
}

// 4-tap interpolation at a quarter (weights a, b, c, d over samples k-1 .. k+2 around the
// position) with the model's float accumulation; weights sum to 256.
template <class Get>
float taps(Get get, int k, float a, float b, float c, float d) {
  float acc = 0.F;
  acc += a * get(k - 1);
  acc += b * get(k);
  acc += c * get(k + 1);
  acc += d * get(k + 2);
  return acc * (1.F / 256.F);
}

// 2x upsampling of a 4:2:0 chroma plane: vertically to quarter positions (chroma sited between
// luma rows), horizontally copying co-sited samples and interpolating the half positions.
FloatPlane upsample(const FloatPlane& c) {
  FloatPlane tall = make(c.width, c.height * 2);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      auto column = [&](int k) { return c.at(x, k); };
      tall.set(x, 2 * y) = taps(column, y - 1, -8.F, 64.F, 216.F, -16.F);
      tall.set(x, 2 * y + 1) = taps(column, y, -16.F, 216.F, 64.F, -8.F);
    }
  FloatPlane out = make(c.width * 2, c.height * 2);
  for (int y = 0; y < tall.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      auto row = [&](int k) { return tall.at(k, y); };
      out.set(2 * x, y) = tall.at(x, y);
      out.set(2 * x + 1, y) = taps(row, x, -16.F, 144.F, 144.F, -16.F);
    }
  return out;
}

uint8_t to8(double v) {
  const auto f = static_cast<float>(std::clamp(v, 0.0, 1.0));
  return static_cast<uint8_t>(std::clamp(std::round(255.F * f), 0.F, 255.F));
}

}  // namespace

Status yuv_to_rgb_bt709(const Picture& picture, RgbImage& out) {
  if (picture.planes.size() != 3 || (picture.chroma_format != ChromaFormat::yuv420 &&
                                     picture.chroma_format != ChromaFormat::yuv444))
    return Status(Error{std::string("YUV to RGB: chroma format ") +
                            to_string(picture.chroma_format) + " is not supported",
                        {},
                        0});
  const FloatPlane y = normalise(picture.planes[0], false);
  FloatPlane u = normalise(picture.planes[1], true);
  FloatPlane v = normalise(picture.planes[2], true);
  if (picture.chroma_format == ChromaFormat::yuv420) {
    u = upsample(u);
    v = upsample(v);
  }
  out.width = picture.width();
  out.height = picture.height();
  out.pixels.resize(size_t{out.width} * out.height * 3);
  uint8_t* p = out.pixels.data();
  for (int row = 0; row < y.height; ++row)
    for (int col = 0; col < y.width; ++col) {
      const double l = y.at(col, row), cb = u.at(col, row), cr = v.at(col, row);
      *p++ = to8(l + 1.57480 * cr);
      *p++ = to8(l - 0.18733 * cb - 0.46813 * cr);
      *p++ = to8(l + 1.85563 * cb);
    }
  return {};
}

}  // namespace v3c::video
