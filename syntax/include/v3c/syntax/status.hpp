// Status: the one way a syntax or parsing step reports failure. Cheap when ok (one null pointer).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace v3c {

// Where and why a step failed. `bit` is the absolute bit position in the input file.
struct Error {
  std::string message;
  std::string path;  // structure path, e.g. "units[3].v3c_parameter_set.profile_tier_level"
  uint64_t bit = 0;
};

class [[nodiscard]] Status {
 public:
  Status() = default;
  explicit Status(Error e) : error_(std::make_shared<Error>(std::move(e))) {}

  bool ok() const { return error_ == nullptr; }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return *error_; }

  // Human-readable: "byte 123 bit 4 in units[1].v3c_unit_header: message".
  std::string describe() const;

 private:
  std::shared_ptr<const Error> error_;
};

}  // namespace v3c

// Propagates a failed Status out of the enclosing function.
#define TRY(expr)                              \
  do {                                         \
    ::v3c::Status try_status_ = (expr);        \
    if (!try_status_.ok()) return try_status_; \
  } while (0)
