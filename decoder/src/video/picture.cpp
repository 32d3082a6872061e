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

}  // namespace v3c::video
