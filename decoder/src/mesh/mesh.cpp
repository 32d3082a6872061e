#include "v3c/decoder/mesh/mesh.hpp"

#include <bit>
#include <cstring>
#include <span>

#include "v3c/decoder/md5.hpp"

namespace v3c::decoder {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the conformance hashes are over little-endian values");

template <class T, size_t N>
void add(Md5& md5, const std::vector<std::array<T, N>>& values) {
  md5.add({reinterpret_cast<const uint8_t*>(values.data()), values.size() * sizeof(values[0])});
}

}  // namespace

std::string conformance_md5(const Mesh& mesh) {
  Md5 md5;
  add(md5, mesh.positions);
  add(md5, mesh.triangles);
  add(md5, mesh.texcoords);
  add(md5, mesh.texcoord_triangles);
  return md5.hex();
}

}  // namespace v3c::decoder
