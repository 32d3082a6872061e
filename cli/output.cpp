#include "output.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

namespace v3c::cli {

Output::~Output() { close(); }

bool Output::open(const std::optional<std::string>& path, bool binary) {
  if (!path || *path == "-") {
    file_ = stdout;
    owned_ = false;
    name_ = "standard output";
    return true;
  }
  name_ = *path;
  file_ = std::fopen(path->c_str(), binary ? "wb" : "w");
  owned_ = file_ != nullptr;
  if (!file_) print_error(fmt::format("cannot write {}: {}", *path, std::strerror(errno)));
  return file_ != nullptr;
}

bool Output::close() {
  if (!file_) return true;
  bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  if (owned_) ok = std::fclose(file_) == 0 && ok;
  file_ = nullptr;
  if (!ok) print_error(fmt::format("writing {} failed: {}", name_, std::strerror(errno)));
  return ok;
}

void print_error(const std::string& message) { fmt::print(stderr, "v3c: error: {}\n", message); }

void print_error(const Status& status) { print_error(status.describe()); }

Json error_json(const Error& e) {
  Json j = Json::object();
  j["message"] = e.message;
  j["path"] = e.path;
  j["byte"] = e.bit / 8;
  j["bit"] = e.bit;
  return j;
}

}  // namespace v3c::cli
