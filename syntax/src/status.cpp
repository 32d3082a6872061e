#include "v3c/syntax/status.hpp"

#include <fmt/format.h>

namespace v3c {

std::string Status::describe() const {
  if (ok()) return "ok";
  const Error& e = *error_;
  std::string where = fmt::format("byte {} bit {}", e.bit / 8, e.bit % 8);
  if (!e.path.empty()) where += " in " + e.path;
  return where + ": " + e.message;
}

}  // namespace v3c
