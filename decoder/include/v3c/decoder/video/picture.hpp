// A decoded video picture: its planes, in output order within its unit. The samples belong to
// the decoder and stay valid only while the picture is handed on (copy what must outlive it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace v3c::video {

enum class ChromaFormat : uint8_t { yuv400 = 0, yuv420 = 1, yuv422 = 2, yuv444 = 3 };
const char* to_string(ChromaFormat f);

// One plane. Samples of up to 8 bits are one byte each; wider samples are two bytes,
// little-endian, whatever the host. `stride` is in bytes; `data` points at the first row, in
// the decoder's frame buffer, or in `storage` where the samples had to be rearranged.
struct Plane {
  uint32_t width = 0;
  uint32_t height = 0;
  size_t stride = 0;
  uint8_t bit_depth = 8;
  const uint8_t* data = nullptr;
  std::vector<uint8_t> storage;

  uint32_t bytes_per_sample() const { return bit_depth > 8 ? 2u : 1u; }
  size_t row_bytes() const { return size_t{width} * bytes_per_sample(); }
  const uint8_t* row(uint32_t y) const { return data + size_t{y} * stride; }
  uint16_t sample(uint32_t x, uint32_t y) const {
    const size_t at = size_t{y} * stride + size_t{x} * bytes_per_sample();
    if (bit_depth <= 8) return data[at];
    return static_cast<uint16_t>(data[at] | (data[at + 1] << 8));
  }
};

struct Picture {
  uint64_t index = 0;  // output order within the video sub-bitstream
  ChromaFormat chroma_format = ChromaFormat::yuv420;
  std::vector<Plane> planes;  // Y, Cb, Cr (Y only for 4:0:0)

  uint32_t width() const { return planes.empty() ? 0 : planes[0].width; }
  uint32_t height() const { return planes.empty() ? 0 : planes[0].height; }
  uint8_t bit_depth() const { return planes.empty() ? 0 : planes[0].bit_depth; }
};

// A copy holding its own samples (rows packed, no padding): one that outlives the decoder's
// callback, whose planes point into the decoder's frame.
Picture owned_copy(const Picture& picture);
// The samples (0, y0) .. (width, y0 + height) of `plane` (inside it), in a plane of their own.
Plane copy_rows(const Plane& plane, uint32_t y0, uint32_t width, uint32_t height);

// FFmpeg's name of the raw layout of such pictures, e.g. "yuv420p10le": what a player needs to
// read a .yuv file of them.
std::string raw_format_name(const Picture& p);

}  // namespace v3c::video
