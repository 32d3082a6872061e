#include "support/ply.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

namespace v3c::test {

bool read_ply(const std::filesystem::path& path, PlyMesh& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> data((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  const Status st = decoder::read_ply(data, out);
  if (!st.ok()) error = st.error().message;
  return st.ok();
}

bool decompress_xz(const std::filesystem::path& xz, const std::filesystem::path& out) {
  const std::string command = "xz -dc '" + xz.string() + "' > '" + out.string() + "'";
  const int status = std::system(command.c_str());
  const bool ok = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  EXPECT_TRUE(ok) << "cannot decompress " << xz << " (xz-utils)";
  return ok;
}

}  // namespace v3c::test
