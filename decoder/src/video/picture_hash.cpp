#include "v3c/decoder/video/picture_hash.hpp"

#include "v3c/decoder/md5.hpp"

namespace v3c::video {
namespace {

void add_plane(decoder::Md5& m, const Plane& p) {
  for (uint32_t y = 0; y < p.height; ++y) m.add({p.row(y), p.row_bytes()});
}

}  // namespace

std::string plane_md5(const Plane& plane) {
  decoder::Md5 m;
  add_plane(m, plane);
  return m.hex();
}

std::vector<std::string> picture_md5s(const Picture& picture) {
  std::vector<std::string> out;
  for (const Plane& p : picture.planes) out.push_back(plane_md5(p));
  return out;
}

struct YuvMd5::Impl {
  decoder::Md5 md5;
};

YuvMd5::YuvMd5() : impl_(std::make_unique<Impl>()) {}
YuvMd5::~YuvMd5() = default;

void YuvMd5::add(const Picture& picture) {
  for (const Plane& p : picture.planes) add_plane(impl_->md5, p);
}

std::string YuvMd5::hex() { return impl_->md5.hex(); }

}  // namespace v3c::video
