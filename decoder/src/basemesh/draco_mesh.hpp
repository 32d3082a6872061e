// A Draco mesh bitstream decoded through libdraco into the arrays the reference decoder takes
// from it (its dracoGeometryDecoder): every position and texture coordinate value in Draco's
// attribute-value order, as int32 converted to double, and each face's corners through the
// position and texture-coordinate maps.
#pragma once

#include <cstdint>
#include <span>

#include "v3c/decoder/mesh/mesh.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

[[nodiscard]] Status decode_draco_mesh(std::span<const uint8_t> bitstream, Mesh& out);

}  // namespace v3c::decoder
