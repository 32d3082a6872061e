#include "support/ply.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace v3c::test {
namespace {

size_t size_of(const std::string& type) {
  static const std::map<std::string, size_t> sizes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

double value_of(const std::string& type, const char* p) {
  auto get = [&](auto v) {
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  };
  if (type == "char" || type == "int8") return get(int8_t{});
  if (type == "uchar" || type == "uint8") return get(uint8_t{});
  if (type == "short" || type == "int16") return get(int16_t{});
  if (type == "ushort" || type == "uint16") return get(uint16_t{});
  if (type == "int" || type == "int32") return get(int32_t{});
  if (type == "uint" || type == "uint32") return get(uint32_t{});
  if (type == "float" || type == "float32") return get(float{});
  return get(double{});
}

struct Property {
  std::string name, type, count_type;  // count_type: a list's
};
struct Element {
  std::string name;
  size_t count = 0;
  std::vector<Property> properties;
};

}  // namespace

bool read_ply(const std::filesystem::path& path, PlyMesh& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t end = data.find("end_header\n");
  if (!data.starts_with("ply\n") || end == std::string::npos) {
    error = "not a PLY file";
    return false;
  }
  std::vector<Element> elements;
  std::istringstream header(data.substr(0, end));
  for (std::string line; std::getline(header, line);) {
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format") {
      words >> word;
      if (word != "binary_little_endian") {
        error = "not binary little-endian PLY";
        return false;
      }
    } else if (word == "element") {
      Element e;
      words >> e.name >> e.count;
      elements.push_back(e);
    } else if (word == "property" && !elements.empty()) {
      Property p;
      words >> p.type;
      if (p.type == "list") words >> p.count_type >> p.type;
      words >> p.name;
      if (!size_of(p.type) || (!p.count_type.empty() && !size_of(p.count_type))) {
        error = "unknown property type in: " + line;
        return false;
      }
      elements.back().properties.push_back(p);
    }
  }
  size_t at = end + 11;
  auto need = [&](size_t bytes) {
    if (at + bytes <= data.size()) return true;
    error = "the file ends inside its data";
    return false;
  };
  for (const Element& e : elements) {
    for (size_t i = 0; i < e.count; ++i) {
      std::array<double, 3> xyz{}, normal{};
      bool has_normal = false;
      for (const Property& p : e.properties) {
        if (p.count_type.empty()) {
          if (!need(size_of(p.type))) return false;
          const double v = value_of(p.type, data.data() + at);
          at += size_of(p.type);
          if (e.name == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z"))
            xyz[static_cast<size_t>(p.name[0] - 'x')] = v;
          if (e.name == "vertex" && (p.name == "nx" || p.name == "ny" || p.name == "nz")) {
            normal[static_cast<size_t>(p.name[1] - 'x')] = v;
            has_normal = true;
          }
          continue;
        }
        if (!need(size_of(p.count_type))) return false;
        const auto n = static_cast<size_t>(value_of(p.count_type, data.data() + at));
        at += size_of(p.count_type);
        if (!need(n * size_of(p.type))) return false;
        std::vector<double> list;
        for (size_t k = 0; k < n; ++k, at += size_of(p.type))
          list.push_back(value_of(p.type, data.data() + at));
        if (e.name == "face" && p.name == "vertex_indices") {
          std::vector<int64_t>& face = out.faces.emplace_back();
          for (double v : list) face.push_back(static_cast<int64_t>(v));
        }
        if (e.name == "face" && p.name == "texcoord") out.face_texcoords.push_back(std::move(list));
      }
      if (e.name == "vertex") out.positions.push_back(xyz);
      if (e.name == "vertex" && has_normal) out.normals.push_back(normal);
    }
  }
  return true;
}

bool decompress_xz(const std::filesystem::path& xz, const std::filesystem::path& out) {
  const std::string command = "xz -dc '" + xz.string() + "' > '" + out.string() + "'";
  const int status = std::system(command.c_str());
  const bool ok = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  EXPECT_TRUE(ok) << "cannot decompress " << xz << " (xz-utils)";
  return ok;
}

}  // namespace v3c::test
