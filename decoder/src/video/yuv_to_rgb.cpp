#include "v3c/decoder/video/yuv_to_rgb.hpp"

#include <algorithm>
#include <cmath>

namespace v3c::video {
namespace {

// Normalised values of every sample value a plane can hold: luma in [0, 1], chroma in
// [-0.5, 0.5], from limited-range (video) samples.
std::vector<float> normalised_values(uint8_t bits, bool chroma) {
  const double range = double(1 << (bits - 8)) * (chroma ? 224.0 : 219.0);
  const int offset = chroma ? 1 << (bits - 1) : 1 << (bits - 4);
  const float lo = chroma ? -0.5F : 0.F;
  const float hi = chroma ? 0.5F : 1.F;
  // Two-byte samples may hold any 16-bit value, whatever the bit depth says.
  std::vector<float> values(bits > 8 ? 65536 : 256);
  for (size_t s = 0; s < values.size(); ++s)
    values[s] = std::clamp(static_cast<float>(double(int(s) - offset) / range), lo, hi);
  return values;
}

// Row y of `plane`, normalised through `values`, into out[0, width).
void normalise_row(const Plane& plane, uint32_t y, const std::vector<float>& values, float* out) {
  const uint8_t* row = plane.row(y);
  if (plane.bit_depth <= 8) {
    for (uint32_t x = 0; x < plane.width; ++x) out[x] = values[row[x]];
  } else {
    for (uint32_t x = 0; x < plane.width; ++x)
      out[x] = values[size_t{row[2 * x]} | size_t{row[2 * x + 1]} << 8];
  }
}

// 4-tap interpolation at a quarter (weights a, b, c, d over samples s0 .. s3 around the
// position) with the model's float accumulation; weights sum to 256.
float taps(float s0, float s1, float s2, float s3, float a, float b, float c, float d) {
  float acc = 0.F;
  acc += a * s0;
  acc += b * s1;
  acc += c * s2;
  acc += d * s3;
  return acc * (1.F / 256.F);
}

// A normalised chroma plane, and its 4:2:0 upsampling row by row as the model's UF_F0 filter
// does it: vertically to quarter positions (chroma sited between luma rows), then horizontally
// copying co-sited samples and interpolating the half positions; edges repeat.
class Chroma {
 public:
  Chroma(const Plane& plane, const std::vector<float>& values)
      : width_(plane.width), height_(plane.height), samples_(size_t{width_} * height_) {
    for (uint32_t y = 0; y < height_; ++y)
      normalise_row(plane, y, values, samples_.data() + size_t{y} * width_);
    // One sample before and two after the row, repeating its ends: the horizontal taps.
    tall_.resize(size_t{width_} + 3);
  }
  // Row `y` of the 4:4:4 plane: samples_ itself.
  const float* row(uint32_t y) const {
    return samples_.data() + size_t{std::min(y, height_ - 1)} * width_;
  }
  uint32_t width() const { return width_; }
  // Row `y` of the twice-upsampled plane, 2 * width() values, into out.
  void upsampled_row(uint32_t y, float* out) {
    y = std::min(y, 2 * height_ - 1);
    const int k = int(y / 2);
    auto r = [&](int i) { return row(static_cast<uint32_t>(std::clamp(i, 0, int(height_) - 1))); };
    const bool even = y % 2 == 0;
    const float* r0 = even ? r(k - 2) : r(k - 1);
    const float* r1 = even ? r(k - 1) : r(k);
    const float* r2 = even ? r(k) : r(k + 1);
    const float* r3 = even ? r(k + 1) : r(k + 2);
    const float a = even ? -8.F : -16.F, b = even ? 64.F : 216.F, c = even ? 216.F : 64.F,
                d = even ? -16.F : -8.F;
    float* tall = tall_.data() + 1;
    for (uint32_t x = 0; x < width_; ++x) tall[x] = taps(r0[x], r1[x], r2[x], r3[x], a, b, c, d);
    tall[-1] = tall[0];
    tall[width_] = tall[width_ + 1] = tall[width_ - 1];
    for (uint32_t x = 0; x < width_; ++x) {
      const float* t = tall + x;
      out[2 * x] = t[0];
      out[2 * x + 1] = taps(t[-1], t[0], t[1], t[2], -16.F, 144.F, 144.F, -16.F);
    }
  }

 private:
  uint32_t width_, height_;
  std::vector<float> samples_;
  std::vector<float> tall_;
};

// round(255 * f) for f in [0, 1], halves away from zero as std::round, without a libm call:
// the fraction of a float in [0, 255] is exact.
uint8_t to8(double v) {
  const float x = 255.F * static_cast<float>(std::clamp(v, 0.0, 1.0));
  const int whole = static_cast<int>(x);
  return static_cast<uint8_t>(whole + (x - static_cast<float>(whole) >= 0.5F ? 1 : 0));
}

}  // namespace

Status yuv_to_rgb_supported(ChromaFormat format) {
  if (format == ChromaFormat::yuv420 || format == ChromaFormat::yuv444) return {};
  return Status(Error{
      std::string("YUV to RGB: chroma format ") + to_string(format) + " is not supported", {}, 0});
}

Status yuv_to_rgb_bt709(const Picture& picture, RgbImage& out) {
  if (Status st = yuv_to_rgb_supported(picture.chroma_format); !st.ok()) return st;
  if (picture.planes.size() != 3)
    return Status(Error{"YUV to RGB: a picture of 3 planes is needed", {}, 0});
  const Plane& luma = picture.planes[0];
  out.width = picture.width();
  out.height = picture.height();
  out.pixels.resize(size_t{out.width} * out.height * 3);
  if (out.pixels.empty()) return {};
  for (const Plane& p : picture.planes)
    if (p.width == 0 || p.height == 0)
      return Status(Error{"YUV to RGB: a chroma plane is empty", {}, 0});
  const std::vector<float> luma_values = normalised_values(luma.bit_depth, false);
  Chroma u(picture.planes[1], normalised_values(picture.planes[1].bit_depth, true));
  Chroma v(picture.planes[2], normalised_values(picture.planes[2].bit_depth, true));
  const bool upsampled = picture.chroma_format == ChromaFormat::yuv420;
  // Chroma rows as wide as the luma row, the last chroma sample repeated past the plane's end.
  const uint32_t chroma_width = upsampled ? 2 * u.width() : u.width();
  std::vector<float> l(out.width), cb(std::max(chroma_width, out.width)),
      cr(std::max(chroma_width, out.width));
  uint8_t* p = out.pixels.data();
  for (uint32_t row = 0; row < out.height; ++row) {
    normalise_row(luma, row, luma_values, l.data());
    if (upsampled) {
      u.upsampled_row(row, cb.data());
      v.upsampled_row(row, cr.data());
    } else {
      std::copy_n(u.row(row), chroma_width, cb.begin());
      std::copy_n(v.row(row), chroma_width, cr.begin());
    }
    std::fill(cb.begin() + chroma_width, cb.end(), cb[chroma_width - 1]);
    std::fill(cr.begin() + chroma_width, cr.end(), cr[chroma_width - 1]);
    for (uint32_t col = 0; col < out.width; ++col) {
      const double y = l[col], b = cb[col], r = cr[col];
      *p++ = to8(y + 1.57480 * r);
      *p++ = to8(y - 0.18733 * b - 0.46813 * r);
      *p++ = to8(y + 1.85563 * b);
    }
  }
  return {};
}

}  // namespace v3c::video
