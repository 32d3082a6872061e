#include "v3c/decoder/video/access_unit.hpp"

#include "v3c/syntax/video/hevc_nal_unit_types.hpp"

namespace v3c::video {
size_t last_access_unit_start(const VideoSubBitstream& video) {
  const auto& nals = video.nal_units;
  if (video.codec != VideoCodec::hevc) return nals.size();
  for (size_t i = nals.size(); i-- > 0;) {
    const VideoNalUnit& n = nals[i];
    // A VCL NAL unit whose slice segment header starts with first_slice_segment_in_pic_flag = 1.
    if (!is_hevc_vcl(n.header.nal_unit_type) || n.payload.size() == 0 ||
        !(n.payload.view()[0] & 0x80))
      continue;
    size_t start = i;
    while (start > 0 && opens_hevc_access_unit(nals[start - 1].header.nal_unit_type)) --start;
    return start;
  }
  return nals.size();
}

}  // namespace v3c::video
