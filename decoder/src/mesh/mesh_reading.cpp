#include "v3c/decoder/mesh/mesh_reading.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstring>
#include <map>
#include <sstream>
#include <string>

#include "../failure.hpp"

namespace v3c::decoder {
namespace {

size_t size_of(const std::string& type) {
  static const std::map<std::string, size_t> sizes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

double value_of(const std::string& type, const uint8_t* p) {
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

Status read_ply(std::span<const uint8_t> bytes, PlyData& out) {
  out = PlyData{};
  const std::string_view data(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const size_t end = data.find("end_header\n");
  if (!data.starts_with("ply\n") || end == std::string_view::npos) return failure("not a PLY file");
  std::vector<Element> elements;
  std::istringstream header{std::string(data.substr(0, end))};
  for (std::string line; std::getline(header, line);) {
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format") {
      words >> word;
      if (word != "binary_little_endian") return failure("not binary little-endian PLY");
    } else if (word == "element") {
      Element e;
      words >> e.name >> e.count;
      elements.push_back(e);
    } else if (word == "property" && !elements.empty()) {
      Property p;
      words >> p.type;
      if (p.type == "list") words >> p.count_type >> p.type;
      words >> p.name;
      if (!size_of(p.type) || (!p.count_type.empty() && !size_of(p.count_type)))
        return failure("unknown property type in: " + line);
      elements.back().properties.push_back(p);
    }
  }
  size_t at = end + 11;
  const auto* base = bytes.data();
  auto need = [&](size_t n) { return at + n <= bytes.size(); };
  // Where the data stops short: the element, its entry and the byte.
  auto ends = [&](const Element& e, size_t i) {
    return failure(fmt::format("the file ends inside {} {} of {} (byte {} of {})", e.name, i,
                               e.count, at, bytes.size()));
  };
  for (const Element& e : elements) {
    for (size_t i = 0; i < e.count; ++i) {
      std::array<double, 3> xyz{}, normal{};
      std::array<double, 2> uv{};
      bool has_normal = false;
      for (const Property& p : e.properties) {
        if (p.count_type.empty()) {
          if (!need(size_of(p.type))) return ends(e, i);
          const double v = value_of(p.type, base + at);
          at += size_of(p.type);
          if (e.name == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z"))
            xyz[static_cast<size_t>(p.name[0] - 'x')] = v;
          if (e.name == "vertex" && (p.name == "nx" || p.name == "ny" || p.name == "nz")) {
            normal[static_cast<size_t>(p.name[1] - 'x')] = v;
            has_normal = true;
          }
          if (e.name == "texcoord" && (p.name == "u" || p.name == "v"))
            uv[p.name == "u" ? 0 : 1] = v;
          continue;
        }
        if (!need(size_of(p.count_type))) return ends(e, i);
        const auto n = static_cast<size_t>(value_of(p.count_type, base + at));
        at += size_of(p.count_type);
        if (!need(n * size_of(p.type))) return ends(e, i);
        std::vector<double> list;
        for (size_t k = 0; k < n; ++k, at += size_of(p.type))
          list.push_back(value_of(p.type, base + at));
        auto integers = [&] {
          std::vector<int64_t> v;
          for (double x : list) v.push_back(static_cast<int64_t>(x));
          return v;
        };
        if (e.name == "face" && p.name == "vertex_indices") out.faces.push_back(integers());
        if (e.name == "face" && p.name == "texcoord_indices")
          out.texcoord_faces.push_back(integers());
        if (e.name == "face" && p.name == "texcoord") out.face_texcoords.push_back(std::move(list));
      }
      if (e.name == "vertex") out.positions.push_back(xyz);
      if (e.name == "vertex" && has_normal) out.normals.push_back(normal);
      if (e.name == "texcoord") out.texcoords.push_back(uv);
    }
  }
  return {};
}

Status ply_mesh(const PlyData& ply, Mesh& out) {
  out = Mesh{};
  out.positions = ply.positions;
  out.normals = ply.normals;
  auto triangle = [](const std::vector<int64_t>& f, std::array<int32_t, 3>& t) {
    if (f.size() != 3) return false;
    for (size_t k = 0; k < 3; ++k) t[k] = static_cast<int32_t>(f[k]);
    return true;
  };
  for (const auto& f : ply.faces) {
    std::array<int32_t, 3> t{};
    if (!triangle(f, t)) return failure("a face is not a triangle");
    out.triangles.push_back(t);
  }
  if (!ply.texcoord_faces.empty()) {
    out.texcoords = ply.texcoords;
    for (const auto& f : ply.texcoord_faces) {
      std::array<int32_t, 3> t{};
      if (!triangle(f, t)) return failure("a texture-coordinate face is not a triangle");
      out.texcoord_triangles.push_back(t);
    }
    return {};
  }
  // Per-corner values only: numbered by first use.
  std::map<std::array<double, 2>, int32_t> index;
  for (const auto& corners : ply.face_texcoords) {
    if (corners.size() != 6) return failure("a face has no 3 texture coordinates");
    std::array<int32_t, 3> t{};
    for (size_t k = 0; k < 3; ++k) {
      const std::array<double, 2> uv{corners[2 * k], corners[2 * k + 1]};
      const auto [it, added] = index.try_emplace(uv, static_cast<int32_t>(out.texcoords.size()));
      if (added) out.texcoords.push_back(uv);
      t[k] = it->second;
    }
    out.texcoord_triangles.push_back(t);
  }
  return {};
}

Status read_obj(std::string_view text, Mesh& out) {
  out = Mesh{};
  size_t number = 0;
  while (!text.empty()) {
    const size_t end = text.find('\n');
    std::string line(text.substr(0, end));
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++number;
    std::istringstream words(line);
    std::string kind;
    words >> kind;
    auto bad = [&] { return failure(fmt::format("line {}: cannot read \"{}\"", number, line)); };
    if (kind == "v" || kind == "vn") {
      std::array<double, 3> p{};
      if (!(words >> p[0] >> p[1] >> p[2])) return bad();
      (kind == "v" ? out.positions : out.normals).push_back(p);
    } else if (kind == "vt") {
      std::array<double, 2> uv{};
      if (!(words >> uv[0] >> uv[1])) return bad();
      out.texcoords.push_back(uv);
    } else if (kind == "f") {
      std::array<int32_t, 3> t{}, u{};
      bool with_uv = true;
      for (size_t k = 0; k < 3; ++k) {
        std::string corner;
        if (!(words >> corner)) return bad();
        const size_t slash = corner.find('/');
        int64_t v = 0, w = 0;
        const auto r =
            std::from_chars(corner.data(), corner.data() + std::min(slash, corner.size()), v);
        if (r.ec != std::errc{} || v < 1) return bad();
        t[k] = static_cast<int32_t>(v - 1);
        if (slash == std::string::npos || slash + 1 >= corner.size() || corner[slash + 1] == '/') {
          with_uv = false;
          continue;
        }
        const auto s = std::from_chars(corner.data() + slash + 1, corner.data() + corner.size(), w);
        if (s.ec != std::errc{} || w < 1) return bad();
        u[k] = static_cast<int32_t>(w - 1);
      }
      std::string more;
      if (words >> more) return failure(fmt::format("line {}: a face is not a triangle", number));
      out.triangles.push_back(t);
      if (with_uv) out.texcoord_triangles.push_back(u);
    }
  }
  if (!out.texcoord_triangles.empty() && out.texcoord_triangles.size() != out.triangles.size())
    return failure("some faces have texture coordinates and others not");
  return {};
}

namespace {
std::string lower_extension(std::string_view file_name) {
  const size_t dot = file_name.rfind('.');
  std::string ext(dot == std::string_view::npos ? "" : file_name.substr(dot));
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return ext;
}
}  // namespace

bool is_mesh_file_name(std::string_view file_name) {
  const std::string ext = lower_extension(file_name);
  return ext == ".ply" || ext == ".obj";
}

Status read_mesh_file(std::string_view file_name, std::span<const uint8_t> bytes, Mesh& out) {
  const std::string ext = lower_extension(file_name);
  if (ext == ".obj")
    return read_obj({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, out);
  if (ext != ".ply") return failure("not a mesh file (.ply, .obj)");
  PlyData ply;
  TRY(read_ply(bytes, ply));
  return ply_mesh(ply, out);
}

}  // namespace v3c::decoder
