// Writing conformance logs under the reference decoder's names (decode --conformance-log).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "v3c/parser/input_file.hpp"

namespace v3c::cli {

// DIR/<stem>_GOF_0_conformance_dec_<kind>.txt for atlas 0, <stem>_atlas<j>_GOF_0_... for atlas j.
std::filesystem::path conformance_log_path(const std::filesystem::path& dir,
                                           const std::string& stem, uint32_t atlas,
                                           const std::string& kind);

// Creates the directory (and its parents); false (the error printed) when it cannot.
bool make_output_directory(const std::filesystem::path& dir);

// The log's text; false (the error printed) on an I/O error. Never onto the input, written
// under a temporary name and renamed into place.
bool write_log(const std::filesystem::path& path, const std::string& text, const InputFile& input);

}  // namespace v3c::cli
