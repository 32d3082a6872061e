#include "support/picture_log.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

namespace v3c::test {

namespace fs = std::filesystem;

std::vector<PictureLogSection> picture_log(const fs::path& dir) {
  std::vector<PictureLogSection> sections;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find("_conformance_dec_picture_log.txt") == std::string::npos) continue;
    std::ifstream in(e.path());
    const std::regex map_re(R"(MapIdx = (\d+))"), attr_re(R"(AttrIdx = (\d+))");
    const std::regex pic_re(
        R"(IdxOutOrderCntVal = (\d+),\s+MD5checksumChan0 = ([0-9a-f]{32}),\s+MD5checksumChan1 = ([0-9a-f]{32}),\s+MD5checksumChan2 = ([0-9a-f]{32}))");
    for (std::string line; std::getline(in, line);) {
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
      std::smatch m;
      if (line == "Geometry" || line == "Attribute" || line == "PackedVideo" ||
          line == "Occupancy") {
        PictureLogSection s;
        s.unit_type = line == "Geometry"    ? V3C_GVD
                      : line == "Attribute" ? V3C_AVD
                      : line == "Occupancy" ? V3C_OVD
                                            : V3C_PVD;
        sections.push_back(s);
      } else if (!sections.empty() && std::regex_search(line, m, pic_re)) {
        EXPECT_EQ(std::stoul(m[1]), sections.back().pictures.size()) << name << ": " << line;
        sections.back().pictures.push_back({m[2], m[3], m[4]});
      } else if (!sections.empty() && std::regex_search(line, m, map_re)) {
        sections.back().map = std::stoi(m[1]);
        if (std::regex_search(line, m, attr_re)) sections.back().attribute = std::stoi(m[1]);
      }
    }
  }
  return sections;
}

const PictureLogSection* find_section(const std::vector<PictureLogSection>& log,
                                      const V3cUnitHeader& h) {
  for (const PictureLogSection& s : log) {
    if (s.unit_type != h.vuh_unit_type) continue;
    if (h.vuh_unit_type == V3C_GVD && s.map != h.vuh_map_index) continue;
    if (h.vuh_unit_type == V3C_AVD &&
        (s.map != h.vuh_map_index || s.attribute != h.vuh_attribute_index))
      continue;
    return &s;
  }
  return nullptr;
}

}  // namespace v3c::test
