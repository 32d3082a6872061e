#include "v3c/decoder/video/picture_hash.hpp"

extern "C" {
#include <libavutil/md5.h>
#include <libavutil/mem.h>
}

namespace v3c::video {
namespace {

struct Md5Deleter {
  void operator()(AVMD5* m) const { av_free(m); }
};
using Md5Ptr = std::unique_ptr<AVMD5, Md5Deleter>;

Md5Ptr new_md5() {
  Md5Ptr m(av_md5_alloc());
  if (m) av_md5_init(m.get());
  return m;
}

void add_plane(AVMD5* m, const Plane& p) {
  for (uint32_t y = 0; y < p.height; ++y) av_md5_update(m, p.row(y), p.row_bytes());
}

std::string finish(AVMD5* m) {
  uint8_t digest[16];
  av_md5_final(m, digest);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s;
  for (uint8_t b : digest) {
    s += kHex[b >> 4];
    s += kHex[b & 15];
  }
  return s;
}

}  // namespace

std::string plane_md5(const Plane& plane) {
  Md5Ptr m = new_md5();
  if (!m) return {};
  add_plane(m.get(), plane);
  return finish(m.get());
}

std::vector<std::string> picture_md5s(const Picture& picture) {
  std::vector<std::string> out;
  for (const Plane& p : picture.planes) out.push_back(plane_md5(p));
  return out;
}

struct YuvMd5::Impl {
  Md5Ptr md5 = new_md5();
};

YuvMd5::YuvMd5() : impl_(std::make_unique<Impl>()) {}
YuvMd5::~YuvMd5() = default;

void YuvMd5::add(const Picture& picture) {
  if (!impl_->md5) return;
  for (const Plane& p : picture.planes) add_plane(impl_->md5.get(), p);
}

std::string YuvMd5::hex() { return impl_->md5 ? finish(impl_->md5.get()) : std::string{}; }

}  // namespace v3c::video
