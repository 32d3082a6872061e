#include "v3c/syntax/v3c/v3c_parameter_set.hpp"

namespace v3c {

bool looks_like_typed_vps_extensions(const BitReader& at_count, bool prefer_typed) {
  BitReader br = at_count;
  const uint64_t count = br.read(8);
  if (!br.error() && count == 0) return prefer_typed;
  const uint64_t total = br.read_ue() + 1;
  if (br.error()) return false;
  uint64_t used = 0;
  for (uint64_t i = 0; i < count; ++i) {
    br.read(8);
    const uint64_t length = br.read(16);
    if (br.error()) return false;
    used += 3 + length;
    if (used > total || length * 8 > br.bits_left()) return false;
    br.seek(br.position() + length * 8);
  }
  return used == total;
}

}  // namespace v3c
