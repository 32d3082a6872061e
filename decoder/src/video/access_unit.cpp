#include "v3c/decoder/video/access_unit.hpp"

namespace v3c::video {
namespace {

// The NAL unit types that, before the first slice of a picture, belong to its access unit
// (H.265 7.4.2.4.4): VPS, SPS, PPS, access unit delimiter, prefix SEI, 41..44 and 48..55.
bool opens_access_unit(unsigned type) {
  return (type >= 32 && type <= 35) || type == 39 || (type >= 41 && type <= 44) ||
         (type >= 48 && type <= 55);
}

}  // namespace

size_t last_access_unit_start(const VideoSubBitstream& video) {
  const auto& nals = video.nal_units;
  if (video.codec != VideoCodec::hevc) return nals.size();
  for (size_t i = nals.size(); i-- > 0;) {
    const VideoNalUnit& n = nals[i];
    // A VCL NAL unit (types 0..31) whose slice segment header starts with
    // first_slice_segment_in_pic_flag = 1.
    if (n.header.nal_unit_type > 31 || n.payload.size() == 0 || !(n.payload.view()[0] & 0x80))
      continue;
    size_t start = i;
    while (start > 0 && opens_access_unit(nals[start - 1].header.nal_unit_type)) --start;
    return start;
  }
  return nals.size();
}

}  // namespace v3c::video
