// The canonical hash of decoded pictures: MD5 of each plane, row by row without padding,
// samples of up to 8 bits as bytes and wider samples as little-endian 16-bit words (the
// V-DMC reference decoder's picture log hashes the same way). The whole-YUV hash is the MD5 of
// all planes of all pictures in output order, i.e. of the raw .yuv file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "v3c/decoder/video/picture.hpp"

namespace v3c::video {

std::string plane_md5(const Plane& plane);
std::vector<std::string> picture_md5s(const Picture& picture);

// Incremental MD5 over the raw bytes of many pictures.
class YuvMd5 {
 public:
  YuvMd5();
  ~YuvMd5();
  YuvMd5(const YuvMd5&) = delete;
  YuvMd5& operator=(const YuvMd5&) = delete;
  void add(const Picture& picture);
  std::string hex();  // finishes the hash

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace v3c::video
