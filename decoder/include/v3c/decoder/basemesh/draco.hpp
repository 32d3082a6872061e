// Draco bitstreams decoded through libdraco. decode_draco() gives any Draco geometry, mesh or
// point cloud, as libdraco holds it; decode_draco_mesh() turns a mesh into the arrays the
// reference decoder takes from it (its dracoGeometryDecoder): every position and texture
// coordinate value in Draco's attribute-value order, converted to int32 and then to double, and
// each face's corners through the position and texture-coordinate maps.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "v3c/decoder/mesh/mesh.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

struct DracoGeometry {
  bool mesh = false;  // a triangle mesh; a point cloud otherwise
  uint32_t points = 0;
  std::vector<std::array<double, 3>> positions;  // the POSITION attribute's values
  std::vector<uint32_t> point_positions;         // the position value of each point
  std::vector<std::array<double, 2>> texcoords;  // the TEX_COORD attribute's, where present
  std::vector<uint32_t> point_texcoords;
  std::vector<std::array<uint32_t, 3>> faces;  // a mesh's faces, by point
};

[[nodiscard]] Status decode_draco(std::span<const uint8_t> bitstream, DracoGeometry& out);
// The version of the libdraco v3c is built with ("1.5.5": its headers say it).
const char* draco_version();
[[nodiscard]] Status decode_draco_mesh(std::span<const uint8_t> bitstream, Mesh& out);

}  // namespace v3c::decoder
