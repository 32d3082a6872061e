#include "v3c/decoder/video/annexb_split.hpp"

namespace v3c::video {

std::vector<std::span<const uint8_t>> split_annex_b(std::span<const uint8_t> s) {
  std::vector<std::span<const uint8_t>> out;
  const size_t n = s.size();
  size_t start = n;  // first byte of the NAL unit being collected; n: none yet
  size_t zeros = 0;
  for (size_t i = 0; i < n; ++i) {
    if (s[i] == 1 && zeros >= 2) {
      if (start < n) {
        // The zeros before the start code are trailing_zero_8bits or its leading zero_byte.
        const size_t end = i - zeros;
        if (end > start) out.push_back(s.subspan(start, end - start));
      }
      start = i + 1;
      zeros = 0;
    } else {
      zeros = s[i] == 0 ? zeros + 1 : 0;
    }
  }
  if (start < n) {
    size_t end = n;
    while (end > start && s[end - 1] == 0) --end;
    if (end > start) out.push_back(s.subspan(start, end - start));
  }
  return out;
}

}  // namespace v3c::video
