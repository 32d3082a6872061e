// NAL unit headers: the V3C one shared by the atlas, common-atlas, base-mesh and AC-displacement
// sub-bitstreams (ISO/IEC 23090-5 8.3.5.2), and the video ones of AVC, HEVC and VVC.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "v3c/syntax/v3c/names.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct NalUnitHeader {
  uint8_t nal_forbidden_zero_bit = 0;
  uint8_t nal_unit_type = 0;
  uint8_t nal_layer_id = 0;
  uint8_t nal_temporal_id_plus1 = 1;
};

template <class V, class H>
Status nal_unit_header(V& v, H& h, NameFn type_names);

enum class VideoCodec : uint8_t { avc, hevc, vvc };
const char* to_string(VideoCodec c);
// Number of bytes of the NAL unit header of the codec.
constexpr unsigned nal_header_bytes(VideoCodec c) { return c == VideoCodec::avc ? 1 : 2; }

// One struct for the three codecs; each uses its own fields.
struct VideoNalUnitHeader {
  uint8_t forbidden_zero_bit = 0;
  uint8_t nal_ref_idc = 0;  // AVC
  uint8_t nal_unit_type = 0;
  uint8_t nuh_reserved_zero_bit = 0;  // VVC
  uint8_t nuh_layer_id = 0;           // HEVC, VVC
  uint8_t nuh_temporal_id_plus1 = 1;  // HEVC, VVC
  bool operator==(const VideoNalUnitHeader&) const = default;
};

// ITU-T H.264 7.3.1, H.265 7.3.1.2, H.266 7.3.1.2.
template <class V, class H>
Status video_nal_unit_header(V& v, H& h, VideoCodec codec);

}  // namespace v3c
