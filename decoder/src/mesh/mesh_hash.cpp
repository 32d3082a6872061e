#include "v3c/decoder/mesh/mesh_hash.hpp"

#include <fmt/format.h>

#include "v3c/decoder/md5.hpp"

namespace v3c::decoder {

std::string rounded_md5(const Mesh& mesh, int digits) {
  std::string text;
  auto it = std::back_inserter(text);
  for (const auto& p : mesh.positions)
    fmt::format_to(it, "v {:.{}g} {:.{}g} {:.{}g}\n", p[0], digits, p[1], digits, p[2], digits);
  for (const auto& t : mesh.triangles) fmt::format_to(it, "f {} {} {}\n", t[0], t[1], t[2]);
  for (const auto& uv : mesh.texcoords)
    fmt::format_to(it, "vt {:.{}g} {:.{}g}\n", uv[0], digits, uv[1], digits);
  for (const auto& t : mesh.texcoord_triangles)
    fmt::format_to(it, "ft {} {} {}\n", t[0], t[1], t[2]);
  return md5_hex({reinterpret_cast<const uint8_t*>(text.data()), text.size()});
}

}  // namespace v3c::decoder
