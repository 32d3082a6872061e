#include "v3c/decoder/logs/picture_log.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace v3c::decoder {

std::vector<std::string> picture_log_lines(const std::vector<PictureLogSection>& sections) {
  std::vector<const PictureLogSection*> ordered;
  for (const PictureLogSection& s : sections) ordered.push_back(&s);
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto* a, const auto* b) { return a->kind < b->kind; });
  std::vector<std::string> lines;
  for (const PictureLogSection* s : ordered) {
    switch (s->kind) {
      case PictureLogSection::Kind::packed:
        lines.push_back("PackedVideo");
        break;
      case PictureLogSection::Kind::geometry:
        lines.push_back("Geometry");
        lines.push_back("MapIdx = 0, AuxiliaryVideoFlag = 0");
        break;
      case PictureLogSection::Kind::attribute:
        lines.push_back("Attribute");
        lines.push_back(fmt::format(
            "MapIdx = 0, AuxiliaryVideoFlag = 0, AttrIdx = {}, AttrPartIdx = 0, AttrTypeID = {}",
            s->attribute_index, s->attribute_type));
        break;
    }
    for (size_t i = 0; i < s->pictures.size(); ++i)
      lines.push_back(
          fmt::format(" IdxOutOrderCntVal = {},  MD5checksumChan0 = {},  MD5checksumChan1 = {},  "
                      "MD5checksumChan2 = {} ",
                      i, s->pictures[i][0], s->pictures[i][1], s->pictures[i][2]));
    lines.push_back(fmt::format("Width =  {}, Height = {} ", s->width, s->height));
  }
  return lines;
}

}  // namespace v3c::decoder
