#include "v3c/parser/annexb.hpp"

namespace v3c {

std::vector<uint8_t> to_annex_b(const VideoSubBitstream& video) {
  std::vector<uint8_t> out;
  size_t total = 0;
  for (const auto& n : video.nal_units) total += 4 + n.nal_unit_length;
  out.reserve(total);
  for (const auto& n : video.nal_units) {
    out.insert(out.end(), {0, 0, 0, 1});
    BitWriter header;
    Writer w(&header);
    Status st = video_nal_unit_header(w, n.header, video.codec);
    (void)st;  // a header read from a stream always fits its fields
    out.insert(out.end(), header.buffer().begin(), header.buffer().end());
    out.insert(out.end(), n.payload.view().begin(), n.payload.view().end());
  }
  return out;
}

}  // namespace v3c
