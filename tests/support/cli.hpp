// Running the v3c command from tests: a fixture with a temporary directory per test, the
// command's exit code and its captured standard output and error.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace v3c::test {

struct RunResult {
  int code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::filesystem::path& p);

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // `v3c ARGS` (ARGS as a shell would split them).
  RunResult run(const std::string& args) const;
  // Writes `data` to DIR/name and returns its path.
  std::filesystem::path write_copy(const std::string& name, const std::vector<uint8_t>& data) const;

  std::filesystem::path dir_;
};

}  // namespace v3c::test
