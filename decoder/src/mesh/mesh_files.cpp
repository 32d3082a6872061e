#include "v3c/decoder/mesh/mesh_files.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <iterator>

namespace v3c::decoder {
namespace {

static_assert(std::endian::native == std::endian::little, "PLY is written little-endian");

template <class T>
void append_binary(std::string& out, const T& value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

std::string obj_text(const Mesh& mesh, const ObjOptions& options) {
  std::string out;
  // Room for typical lines ("v" and "f" lines of some 30 characters): few reallocations.
  out.reserve(32 * (mesh.positions.size() + mesh.texcoords.size() + mesh.normals.size()) +
              40 * mesh.triangles.size());
  auto it = std::back_inserter(out);
  if (!options.material_library.empty())
    fmt::format_to(it, "mtllib {}\n", options.material_library);
  const int d = options.precision;
  if (d == 6) {  // the common case: a format compiled once, no precision argument per value
    for (const auto& p : mesh.positions)
      fmt::format_to(it, FMT_COMPILE("v {:g} {:g} {:g}\n"), p[0], p[1], p[2]);
    for (const auto& t : mesh.texcoords)
      fmt::format_to(it, FMT_COMPILE("vt {:g} {:g}\n"), t[0], t[1]);
    for (const auto& n : mesh.normals)
      fmt::format_to(it, FMT_COMPILE("vn {:g} {:g} {:g}\n"), n[0], n[1], n[2]);
  } else {
    for (const auto& p : mesh.positions)
      fmt::format_to(it, "v {:.{}g} {:.{}g} {:.{}g}\n", p[0], d, p[1], d, p[2], d);
    for (const auto& t : mesh.texcoords)
      fmt::format_to(it, "vt {:.{}g} {:.{}g}\n", t[0], d, t[1], d);
    for (const auto& n : mesh.normals)
      fmt::format_to(it, "vn {:.{}g} {:.{}g} {:.{}g}\n", n[0], d, n[1], d, n[2], d);
  }
  const bool with_texcoords =
      !mesh.texcoord_triangles.empty() && mesh.texcoord_triangles.size() == mesh.triangles.size();
  // Faces name normals only by their own index (as the model writes: normals that share the
  // positions' index are listed, not named).
  const bool with_normals =
      !mesh.normal_triangles.empty() && mesh.normal_triangles.size() == mesh.triangles.size();
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    if (with_normals) {
      const auto& n = mesh.normal_triangles[f];
      out += 'f';
      for (size_t k = 0; k < 3; ++k) {
        fmt::format_to(it, " {}/", int64_t{t[k]} + 1);
        if (with_texcoords) fmt::format_to(it, "{}", int64_t{mesh.texcoord_triangles[f][k]} + 1);
        fmt::format_to(it, "/{}", int64_t{n[k]} + 1);
      }
      out += '\n';
    } else if (with_texcoords) {
      const auto& u = mesh.texcoord_triangles[f];
      fmt::format_to(it, FMT_COMPILE("f {}/{} {}/{} {}/{}\n"), int64_t{t[0]} + 1, int64_t{u[0]} + 1,
                     int64_t{t[1]} + 1, int64_t{u[1]} + 1, int64_t{t[2]} + 1, int64_t{u[2]} + 1);
    } else {
      fmt::format_to(it, FMT_COMPILE("f {} {} {}\n"), int64_t{t[0]} + 1, int64_t{t[1]} + 1,
                     int64_t{t[2]} + 1);
    }
  }
  return out;
}

std::string ply_bytes(const Mesh& mesh, const PlyOptions& options) {
  const bool with_texcoords =
      !mesh.texcoord_triangles.empty() && mesh.texcoord_triangles.size() == mesh.triangles.size();
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by v3c decode\n";
  if (!options.texture_file.empty()) out += "comment TextureFile " + options.texture_file + "\n";
  const bool with_normals = !mesh.normals.empty() && mesh.normals.size() == mesh.positions.size();
  out += fmt::format("element vertex {}\nproperty double x\nproperty double y\nproperty double z\n",
                     mesh.positions.size());
  if (with_normals) out += "property double nx\nproperty double ny\nproperty double nz\n";
  out += fmt::format("element face {}\nproperty list uchar int vertex_indices\n",
                     mesh.triangles.size());
  if (with_texcoords)
    out += fmt::format(
        "property list uchar double texcoord\nproperty list uchar int texcoord_indices\n"
        "element texcoord {}\nproperty double u\nproperty double v\n",
        mesh.texcoords.size());
  out += "end_header\n";
  out.reserve(out.size() + mesh.positions.size() * (with_normals ? 48 : 24) +
              mesh.triangles.size() * (with_texcoords ? 75 : 13) + mesh.texcoords.size() * 16);
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    for (double x : mesh.positions[v]) append_binary(out, x);
    if (with_normals)
      for (double x : mesh.normals[v]) append_binary(out, x);
  }
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    append_binary(out, uint8_t{3});
    for (int32_t v : mesh.triangles[f]) append_binary(out, v);
    if (!with_texcoords) continue;
    append_binary(out, uint8_t{6});
    for (int32_t corner : mesh.texcoord_triangles[f]) {
      // A corner's index outside the texture coordinates (a damaged mesh) writes zeros.
      const bool valid = corner >= 0 && static_cast<size_t>(corner) < mesh.texcoords.size();
      const std::array<double, 2> uv =
          valid ? mesh.texcoords[static_cast<size_t>(corner)] : std::array<double, 2>{0, 0};
      append_binary(out, uv[0]);
      append_binary(out, uv[1]);
    }
    append_binary(out, uint8_t{3});
    for (int32_t corner : mesh.texcoord_triangles[f]) append_binary(out, corner);
  }
  if (with_texcoords)
    for (const auto& uv : mesh.texcoords) {
      append_binary(out, uv[0]);
      append_binary(out, uv[1]);
    }
  return out;
}

}  // namespace v3c::decoder
