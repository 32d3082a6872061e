// A hash of a mesh that OBJ files hash alike whatever decoder printed them (at the precision
// they were printed with): the MD5 of the mesh as text, every value rounded to `digits`
// significant digits as printf's %.<digits>g prints it (docs/hashes.md).
#pragma once

#include <string>

#include "v3c/decoder/mesh/mesh.hpp"

namespace v3c::decoder {

std::string rounded_md5(const Mesh& mesh, int digits = 6);

}  // namespace v3c::decoder
