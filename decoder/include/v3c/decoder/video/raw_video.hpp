// Raw video files (.yuv): the layout of their pictures from the file name, as `v3c decode
// --video` names them and FFmpeg reads them: "<anything>_<W>x<H>_<format>.yuv", the format one of
// FFmpeg's planar YUV or gray pixel formats (yuv420p, yuv420p10le, yuv444p, gray10le, ...).
// Pictures follow one another, planes in order, rows without padding, samples wider than 8 bits
// as 16-bit little-endian words.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "v3c/decoder/video/picture.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::video {

struct RawVideoLayout {
  std::string format;  // the FFmpeg name
  uint32_t width = 0, height = 0;
  uint8_t bit_depth = 8;
  ChromaFormat chroma_format = ChromaFormat::yuv420;
  std::vector<size_t> plane_bytes;  // of one picture, by plane
  size_t picture_bytes() const;
  // The name without "_<W>x<H>_<format>.yuv".
  std::string stem;
};

// None when the name does not end so, or names a format that is not planar YUV or gray, little-
// endian where wider than 8 bits.
std::optional<RawVideoLayout> raw_video_layout(std::string_view file_name);

// The MD5 of each plane of each picture of a raw video file, as the conformance picture logs hash
// them (docs/hashes.md): the plane's bytes; and, of 8-bit samples, each widened to a 16-bit word
// (TMC2's layout of geometry and attribute pictures).
struct RawPictureHashes {
  std::vector<std::string> planes, planes_as_words;
};
// Fails when the file cannot be read or is not a whole number of pictures.
[[nodiscard]] Status raw_video_hashes(const std::string& path, const RawVideoLayout& layout,
                                      std::vector<RawPictureHashes>& out);

}  // namespace v3c::video
