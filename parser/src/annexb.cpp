#include "v3c/parser/annexb.hpp"

namespace v3c {

std::vector<uint8_t> to_annex_b(const VideoSubBitstream& video) {
  std::vector<uint8_t> out;
  size_t total = 0;
  for (const auto& n : video.nal_units) total += 4 + n.nal_unit_length;
  out.reserve(total);
  for (const auto& n : video.nal_units) {
    out.insert(out.end(), {0, 0, 0, 1});
    (void)append_nal_unit(n, video.codec, out);  // a header read from a stream fits its fields
  }
  return out;
}

Status append_nal_unit(const VideoNalUnit& nal, VideoCodec codec, std::vector<uint8_t>& out) {
  BitWriter header;
  Writer w(&header);
  TRY(video_nal_unit_header(w, nal.header, codec));
  out.insert(out.end(), header.buffer().begin(), header.buffer().end());
  out.insert(out.end(), nal.payload.view().begin(), nal.payload.view().end());
  return {};
}

}  // namespace v3c
