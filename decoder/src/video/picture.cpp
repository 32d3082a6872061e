#include "v3c/decoder/video/picture.hpp"

namespace v3c::video {

const char* to_string(ChromaFormat f) {
  switch (f) {
    case ChromaFormat::yuv400:
      return "4:0:0";
    case ChromaFormat::yuv420:
      return "4:2:0";
    case ChromaFormat::yuv422:
      return "4:2:2";
    case ChromaFormat::yuv444:
      return "4:4:4";
  }
  return "?";
}

std::string raw_format_name(const Picture& p) {
  std::string name;
  switch (p.chroma_format) {
    case ChromaFormat::yuv400:
      name = "gray";
      break;
    case ChromaFormat::yuv420:
      name = "yuv420p";
      break;
    case ChromaFormat::yuv422:
      name = "yuv422p";
      break;
    case ChromaFormat::yuv444:
      name = "yuv444p";
      break;
  }
  if (p.bit_depth() > 8) name += std::to_string(p.bit_depth()) + "le";
  return name;
}

Plane copy_rows(const Plane& plane, uint32_t y0, uint32_t width, uint32_t height) {
  Plane q;
  q.width = width;
  q.height = height;
  q.bit_depth = plane.bit_depth;
  q.stride = q.row_bytes();
  q.storage.reserve(q.stride * height);  // appended to, not zeroed first
  for (uint32_t y = y0; y < y0 + height; ++y)
    q.storage.insert(q.storage.end(), plane.row(y), plane.row(y) + q.stride);
  q.data = q.storage.data();
  return q;
}

Picture owned_copy(const Picture& picture) {
  Picture out;
  out.index = picture.index;
  out.chroma_format = picture.chroma_format;
  for (const Plane& p : picture.planes) out.planes.push_back(copy_rows(p, 0, p.width, p.height));
  return out;
}

}  // namespace v3c::video
