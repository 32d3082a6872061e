// Access to the external test streams (../shared/streams by default). Tests that need them call
// require_streams(), which skips the test with a clear message when the directory is absent.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace v3c::test {

// V3C_STREAMS_DIR from the environment, else the directory configured at build time.
std::filesystem::path streams_dir();
bool streams_available();
// Every V3C sample stream in the directory: vpcc/*.vpcc and vdmc/*/*.vdmc, sorted.
std::vector<std::filesystem::path> all_v3c_streams();
std::vector<uint8_t> read_file(const std::filesystem::path& p);
// The reference decoder's conformance log of this kind ("tile_log", "basemesh_log", ...) next to
// a V-DMC stream (<stream>_GOF_0_conformance_dec_<kind>.txt), or an empty path.
std::filesystem::path conformance_log(const std::filesystem::path& stream, const std::string& kind);

}  // namespace v3c::test

// Skips the current test when the external streams are not there.
#define V3C_REQUIRE_STREAMS()                                                             \
  do {                                                                                    \
    if (!::v3c::test::streams_available())                                                \
      GTEST_SKIP() << "external test streams not found at " << ::v3c::test::streams_dir() \
                   << " (set V3C_STREAMS_DIR or configure -DV3C_STREAMS_DIR=...)";        \
  } while (0)
