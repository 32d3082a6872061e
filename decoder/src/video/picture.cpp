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

Picture owned_copy(const Picture& picture) {
  Picture out;
  out.index = picture.index;
  out.chroma_format = picture.chroma_format;
  for (const Plane& p : picture.planes) {
    Plane& q = out.planes.emplace_back();
    q.width = p.width;
    q.height = p.height;
    q.bit_depth = p.bit_depth;
    q.stride = p.row_bytes();
    q.storage.reserve(q.stride * q.height);  // appended to, not zeroed first
    for (uint32_t y = 0; y < p.height; ++y)
      q.storage.insert(q.storage.end(), p.row(y), p.row(y) + q.stride);
    q.data = q.storage.data();
  }
  return out;
}

}  // namespace v3c::video
