#include "v3c/syntax/rbsp.hpp"

#include <cstring>

namespace v3c {

namespace {

// Into an `out` whose vectors are empty.
[[gnu::always_inline]] inline void extract_into(std::span<const uint8_t> payload,
                                                uint64_t file_offset, Rbsp& out) {
  out.map.base_bit = file_offset * 8;
  out.bytes.resize(payload.size());
  const uint8_t* const src = payload.data();
  const size_t size = payload.size();
  uint8_t* dst = out.bytes.data();
  size_t n = 0;     // RBSP bytes so far
  size_t kept = 0;  // payload bytes before this one are copied or removed
  // Every 0x00 0x00 0x03 loses its 0x03. The zero bytes are found with memchr (coded payloads
  // hold few) and the runs between the bytes removed are copied whole.
  for (size_t i = 0; i + 2 < size;) {
    const auto* zero = static_cast<const uint8_t*>(std::memchr(src + i, 0, size - 2 - i));
    if (!zero) break;
    const auto z = static_cast<size_t>(zero - src);
    if (src[z + 1] != 0 || src[z + 2] != 0x03) {
      i = z + 1;
      continue;
    }
    const size_t at = z + 2;  // the 0x03
    std::memcpy(dst + n, src + kept, at - kept);
    n += at - kept;
    out.map.removed_before.push_back(n);
    if (at + 1 < size && src[at + 1] > 0x03) out.misplaced.push_back(at);
    kept = i = at + 1;
  }
  if (size > kept) std::memcpy(dst + n, src + kept, size - kept);
  n += size - kept;
  out.bytes.resize(n);
}

}  // namespace

Rbsp extract_rbsp(std::span<const uint8_t> payload, uint64_t file_offset) {
  Rbsp out;
  extract_into(payload, file_offset, out);
  return out;
}

void extract_rbsp(std::span<const uint8_t> payload, uint64_t file_offset, Rbsp& out) {
  out.map.removed_before.clear();
  out.misplaced.clear();
  extract_into(payload, file_offset, out);
}

std::vector<uint8_t> insert_emulation_prevention(std::span<const uint8_t> rbsp) {
  std::vector<uint8_t> out;
  out.reserve(rbsp.size() + rbsp.size() / 64 + 1);
  unsigned zeros = 0;
  for (uint8_t b : rbsp) {
    if (zeros >= 2 && b <= 0x03) {
      out.push_back(0x03);
      zeros = 0;
    }
    out.push_back(b);
    zeros = b == 0 ? zeros + 1 : 0;
  }
  if (zeros >= 2) out.push_back(0x03);
  return out;
}

bool lacks_emulation_prevention(std::span<const uint8_t> payload) {
  // From one 0x00 to the next with memchr: coded payloads hold few, and a byte loop here took
  // as long as all the rest of parsing a stream of large base meshes.
  const uint8_t* p = payload.data();
  const uint8_t* const end = p + payload.size();
  while (end - p >= 3) {
    p = static_cast<const uint8_t*>(std::memchr(p, 0, static_cast<size_t>(end - p - 2)));
    if (!p) return false;
    if (p[1] == 0 && p[2] <= 0x02) return true;
    ++p;
  }
  return false;
}

}  // namespace v3c
