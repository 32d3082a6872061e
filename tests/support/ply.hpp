// PLY files read for the tests that compare meshes (through the decoder's reader), and the
// reference archives' .xz files unpacked.
#pragma once

#include <filesystem>
#include <string>

#include "v3c/decoder/mesh/mesh_reading.hpp"

namespace v3c::test {

using PlyMesh = decoder::PlyData;

// False, with `error` set, when the file is not PLY of that kind.
bool read_ply(const std::filesystem::path& path, PlyMesh& out, std::string& error);

// A .xz file decompressed to `out` (with xz -dc); false, with a test failure, when it cannot be.
bool decompress_xz(const std::filesystem::path& xz, const std::filesystem::path& out);

}  // namespace v3c::test
