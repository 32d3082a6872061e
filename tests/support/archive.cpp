#include "support/archive.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace v3c::test {

bool extract_archive(const std::filesystem::path& archive,
                     const std::filesystem::path& destination) {
  std::filesystem::create_directories(destination);
  const std::string command = std::string("'") + V3C_CMAKE_COMMAND + "' -DARCHIVE='" +
                              archive.string() + "' -DDESTINATION='" + destination.string() +
                              "' -P '" + V3C_SOURCE_DIR + "/tests/support/extract_archive.cmake'";
  const int status = std::system(command.c_str());
  const bool ok = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  EXPECT_TRUE(ok) << "cannot unpack " << archive;
  return ok;
}

}  // namespace v3c::test
