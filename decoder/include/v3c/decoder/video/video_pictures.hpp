// The pictures of an HEVC video sub-bitstream: its NAL units grouped into access units
// (ITU-T H.265 7.4.2.4.4), each with its picture order count (8.3.1), its coded video sequence,
// its output order and its bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/status.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::video {

struct VideoPicture {
  uint64_t decode_index = 0;  // decoding order within the sub-bitstream
  uint64_t output_index =
      0;             // output order within the sub-bitstream (across coded video sequences)
  int64_t poc = 0;   // PicOrderCntVal (H.265 8.3.1)
  uint32_t cvs = 0;  // coded video sequence, counted from 0
  uint8_t nal_unit_type = 0;  // of the picture's first VCL NAL unit
  char slice_type = '?';      // 'I', 'P' or 'B' of its first slice segment
  // PicOutputFlag (8.1.3): false for a RASL picture of an IRAP picture with NoRaslOutputFlag 1
  // (a decoder does not output it, and may not decode it) or when pic_output_flag is 0. Such a
  // picture still has an output_index, its rank by (cvs, poc).
  bool pic_output_flag = true;
  size_t first_nal = 0;  // NAL units [first_nal, first_nal + nal_count) of the sub-bitstream
  size_t nal_count = 0;  //   make up its access unit (H.265 7.4.2.4.4), prefix non-VCL included
  uint64_t bits = 0;     // 8 * sum of (4-byte nal_unit_length field + nal_unit_length) over them
};

// The pictures of an HEVC video sub-bitstream in decoding order, `out` replaced.
//
// Access units follow H.265 7.4.2.4.4: one starts at the first AUD, VPS, SPS, PPS, prefix SEI,
// or NAL unit of type 41..44 or 48..55 after the last VCL NAL unit of the previous picture, else
// at the next slice segment with first_slice_segment_in_pic_flag 1; NAL units before the first
// picture belong to it, so every NAL unit belongs to exactly one picture. A sub-bitstream without
// a slice segment has no pictures. Pictures are those of the base layer (nuh_layer_id 0); NAL
// units of other layers, of reserved VCL types (10..15, 22..31) and NAL units too short to hold a
// header belong to the access unit they are in and do not start one.
//
// The SPS and PPS are read as they come (a set re-sent or updated replaces the earlier one), and
// of each slice segment header only what the picture needs. Fails, naming the NAL unit index and
// why, on a parameter set or slice segment header that cannot be read, a slice segment that
// refers to a PPS (or a PPS to an SPS) not received, a sub-bitstream whose first slice segment
// has first_slice_segment_in_pic_flag 0, or a codec other than HEVC ("not supported"); `out` is
// then empty. The error's bit position is relative to the start of the sub-bitstream (the unit's
// payload; add its file position for an absolute one). Each parameter set is read within
// `limits`.
[[nodiscard]] Status video_pictures(const VideoSubBitstream& video, std::vector<VideoPicture>& out,
                                    const Limits& limits = {});

}  // namespace v3c::video
