// Output destinations and error reporting shared by the subcommands.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "v3c/syntax/sinks/json_sink.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::cli {

// stdout, or the file named by -o. Closed (and checked) by close().
class Output {
 public:
  Output() = default;
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  ~Output();
  bool open(const std::optional<std::string>& path, bool binary);
  std::FILE* file() const { return file_; }
  // Flushes and closes; false when anything failed to be written.
  bool close();
  const std::string& name() const { return name_; }

 private:
  std::FILE* file_ = nullptr;
  bool owned_ = false;
  std::string name_;
};

void print_error(const std::string& message);
void print_error(const Status& status);
Json error_json(const Error& e);

}  // namespace v3c::cli
