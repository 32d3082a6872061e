// v3c decode --atlas: the atlas sub-bitstreams through the atlas decoding process, written as
// the V-DMC reference decoder's conformance logs of the atlas (docs/hashes.md).
#pragma once

#include <filesystem>

#include "v3c/parser/input_file.hpp"
#include "v3c/syntax/limits.hpp"

namespace v3c::cli {

// Writes DIR/<stem>_GOF_0_conformance_dec_atlas_log.txt and ..._tile_log.txt for atlas 0
// (<stem>_atlas<j>_GOF_0_... for atlas j), creating DIR. An exit code: kOk, kIo, or kInvalid when
// a unit or a tile could not be decoded (the logs then hold what could).
int write_atlas_logs(const InputFile& input, const std::filesystem::path& dir,
                     const std::string& stem, const Limits& limits);

}  // namespace v3c::cli
