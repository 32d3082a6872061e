#include "v3c/syntax/rbsp.hpp"

namespace v3c {

Rbsp extract_rbsp(std::span<const uint8_t> payload, uint64_t file_offset) {
  Rbsp out;
  out.map.base_bit = file_offset * 8;
  out.bytes.resize(payload.size());
  uint8_t* dst = out.bytes.data();
  size_t n = 0;
  unsigned zeros = 0;
  for (size_t i = 0; i < payload.size(); ++i) {
    const uint8_t b = payload[i];
    if (zeros >= 2 && b == 0x03) {
      out.map.removed_before.push_back(n);
      if (i + 1 < payload.size() && payload[i + 1] > 0x03) out.misplaced.push_back(i);
      zeros = 0;
      continue;
    }
    dst[n++] = b;
    zeros = b == 0 ? zeros + 1 : 0;
  }
  out.bytes.resize(n);
  return out;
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
  unsigned zeros = 0;
  for (const uint8_t b : payload) {
    if (zeros >= 2 && b <= 0x02) return true;
    zeros = b == 0 ? zeros + 1 : 0;
  }
  return false;
}

}  // namespace v3c
