#include "malformed/layout.hpp"

namespace v3c::malformed {
namespace {

uint64_t big_endian(std::span<const uint8_t> data, uint64_t at, unsigned n) {
  uint64_t x = 0;
  for (unsigned i = 0; i < n; ++i) x = (x << 8) | data[at + i];
  return x;
}

// ISO/IEC 23090-5 8.3.2.2 and 23090-29: the unit types and how their payloads are framed.
bool is_nal_sample_stream(unsigned type) {
  return type == 1 || type == 6 || type == 7 || type == 8;
}
bool is_video(unsigned type) { return type >= 2 && type <= 5; }

void walk_nals(std::span<const uint8_t> data, UnitLayout& u) {
  uint64_t pos = u.header + 4;
  const uint64_t end = u.header + u.size;
  if (is_nal_sample_stream(u.type)) {
    if (pos >= end) return;
    u.nal_size_bytes = (data[pos] >> 5) + 1u;  // ssnh_unit_size_precision_bytes_minus1
    ++pos;
  } else if (is_video(u.type)) {
    u.nal_size_bytes = 4;  // nal_unit_length
  } else {
    return;
  }
  while (pos + u.nal_size_bytes <= end) {
    NalLayout n;
    n.size_at = pos;
    n.header = pos + u.nal_size_bytes;
    n.size = big_endian(data, pos, u.nal_size_bytes);
    if (n.size > end - n.header) break;
    u.nals.push_back(n);
    pos = n.header + n.size;
  }
}

}  // namespace

StreamLayout layout_of(std::span<const uint8_t> data) {
  StreamLayout s;
  s.file_size = data.size();
  if (data.empty()) return s;
  s.size_bytes = (data[0] >> 5) + 1u;  // ssvh_unit_size_precision_bytes_minus1
  uint64_t pos = 1;
  while (pos + s.size_bytes < data.size()) {
    UnitLayout u;
    u.size_at = pos;
    u.header = pos + s.size_bytes;
    u.size = big_endian(data, pos, s.size_bytes);
    if (u.size > data.size() - u.header) break;
    u.type = data[u.header] >> 3;  // vuh_unit_type u(5)
    if (u.size >= 4) walk_nals(data, u);
    s.units.push_back(u);
    pos = u.header + u.size;
  }
  return s;
}

}  // namespace v3c::malformed
