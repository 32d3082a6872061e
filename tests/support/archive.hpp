// The reference archives next to the external streams (decoded OBJ files as .tar.xz), unpacked at
// test time by CMake's file(ARCHIVE_EXTRACT): never copied into the tree.
#pragma once

#include <filesystem>

namespace v3c::test {

// Unpacks `archive` into `destination` (created); false, with a test failure, when it cannot.
bool extract_archive(const std::filesystem::path& archive,
                     const std::filesystem::path& destination);

}  // namespace v3c::test
