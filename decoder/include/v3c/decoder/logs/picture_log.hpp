// The reference decoder's picture log (V-DMC test model v14, *_conformance_dec_picture_log.txt):
// per decoded video, in output order, the MD5 of each plane of each picture (docs/hashes.md),
// then the video's picture size. The model logs the packed video, the geometry video (map 0)
// and each texture attribute video, in that order.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace v3c::decoder {

inline constexpr const char* kPictureLogHeader = "**********VIDEO BITSTREAMS**********";

struct PictureLogSection {
  enum class Kind { packed, geometry, attribute };  // the model's order
  Kind kind = Kind::geometry;
  uint32_t attribute_index = 0;                      // vuh_attribute_index of an attribute video
  uint32_t attribute_type = 0;                       // its ai_attribute_type_id
  std::vector<std::array<std::string, 3>> pictures;  // plane MD5s, in output order
  uint32_t width = 0, height = 0;                    // of its pictures
};

// The lines after the header: the sections in the model's order (packed, geometry, then the
// attributes as given), each with its kind's lines, a line a picture and the size line, every
// trailing space where the model prints one.
std::vector<std::string> picture_log_lines(const std::vector<PictureLogSection>& sections);

}  // namespace v3c::decoder
