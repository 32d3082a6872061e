// Writing conformance logs (decode --conformance-log): their directory and files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "v3c/parser/input_file.hpp"

namespace v3c::cli {

// Creates the directory (and its parents); false (the error printed) when it cannot.
bool make_output_directory(const std::filesystem::path& dir);

// The log's text; false (the error printed) on an I/O error. Never onto the input, written
// under a temporary name and renamed into place.
bool write_log(const std::filesystem::path& path, const std::string& text, const InputFile& input);

}  // namespace v3c::cli
