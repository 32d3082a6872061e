// Where access units begin in a video sub-bitstream (ITU-T H.265 7.4.2.4.4), for keeping only the
// whole ones of a sub-bitstream that the end of its file cuts.
#pragma once

#include <cstddef>

#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::video {

// The index of the first NAL unit of the last access unit of `video` (HEVC): the last slice
// segment with first_slice_segment_in_pic_flag set, with the parameter sets, delimiter and
// prefix SEI before it. nal_units.size() when there is none, or the codec is not HEVC.
size_t last_access_unit_start(const VideoSubBitstream& video);

}  // namespace v3c::video
