// The V-DMC reference decoder's picture logs (*_conformance_dec_picture_log.txt): per video
// sub-bitstream, the MD5 of each plane of each picture in output order.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "v3c/syntax/v3c/v3c_unit_header.hpp"

namespace v3c::test {

using PlaneMd5s = std::vector<std::string>;  // Y, Cb, Cr

struct PictureLogSection {
  uint8_t unit_type = 0;  // V3C_GVD, V3C_AVD, V3C_OVD or V3C_PVD
  int map = 0;
  int attribute = 0;
  std::vector<PlaneMd5s> pictures;  // in output order
};

// Every section of the picture logs in `dir`.
std::vector<PictureLogSection> picture_log(const std::filesystem::path& dir);
// The section of the unit with this header, or nullptr.
const PictureLogSection* find_section(const std::vector<PictureLogSection>& log,
                                      const V3cUnitHeader& h);

}  // namespace v3c::test
