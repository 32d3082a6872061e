#include "v3c/decoder/md5.hpp"

extern "C" {
#include <libavutil/md5.h>
#include <libavutil/mem.h>
}

#include <new>

namespace v3c::decoder {

struct Md5::Impl {
  AVMD5* md5 = nullptr;
};

Md5::Md5() : impl_(std::make_unique<Impl>()) {
  impl_->md5 = av_md5_alloc();
  if (!impl_->md5) throw std::bad_alloc();
  av_md5_init(impl_->md5);
}

Md5::~Md5() { av_free(impl_->md5); }

void Md5::add(std::span<const uint8_t> bytes) {
  av_md5_update(impl_->md5, bytes.data(), bytes.size());
}

std::array<uint8_t, 16> Md5::digest() {
  std::array<uint8_t, 16> out{};
  av_md5_final(impl_->md5, out.data());
  return out;
}

std::string Md5::hex() { return hex_digest(digest()); }

std::string hex_digest(std::span<const uint8_t> digest) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s;
  for (uint8_t b : digest) {
    s += kHex[b >> 4];
    s += kHex[b & 15];
  }
  return s;
}

std::string md5_hex(std::span<const uint8_t> bytes) {
  Md5 m;
  m.add(bytes);
  return m.hex();
}

std::array<uint8_t, 16> md5_digest(std::span<const uint8_t> bytes) {
  Md5 m;
  m.add(bytes);
  return m.digest();
}

}  // namespace v3c::decoder
