#include "v3c/decoder/sha256.hpp"

#include "v3c/decoder/md5.hpp"

extern "C" {
#include <libavutil/mem.h>
#include <libavutil/sha.h>
}

#include <memory>
#include <new>

namespace v3c::decoder {

std::string sha256_hex(std::span<const uint8_t> bytes) {
  const std::unique_ptr<AVSHA, decltype(&av_free)> sha(av_sha_alloc(), &av_free);
  if (!sha) throw std::bad_alloc();
  av_sha_init(sha.get(), 256);
  av_sha_update(sha.get(), bytes.data(), bytes.size());
  uint8_t digest[32];
  av_sha_final(sha.get(), digest);
  return hex_digest(digest);
}

}  // namespace v3c::decoder
