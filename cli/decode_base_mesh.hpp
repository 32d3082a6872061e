// v3c decode --base-mesh: the base-mesh sub-bitstreams through the base-mesh decoder, written as
// the V-DMC reference decoder's base-mesh conformance log (docs/hashes.md).
#pragma once

#include <filesystem>
#include <string>

#include "v3c/parser/input_file.hpp"
#include "v3c/syntax/limits.hpp"

namespace v3c::cli {

// Writes DIR/<stem>_GOF_0_conformance_dec_basemesh_log.txt for atlas 0 (<stem>_atlas<j>_GOF_0_...
// for atlas j), creating DIR. An exit code: kOk, kIo, or kInvalid when a submesh could not be
// decoded (its slot then logs no vertices, and the error is printed).
int write_base_mesh_log(const InputFile& input, const std::filesystem::path& dir,
                        const std::string& stem, const Limits& limits);

}  // namespace v3c::cli
