// JSON text of an nlohmann tree, appended to a buffer that is reused from unit to unit: the same
// bytes as Json::dump (indented by 2, or compact), nested `base` spaces deep, without building a
// string for each value or indenting it again afterwards.
#pragma once

#include <fmt/format.h>

#include "v3c/syntax/sinks/json_sink.hpp"

namespace v3c::cli {

// Writes JSON text to a file through a buffer kept from call to call (and emptied into the file
// whenever it holds 1 MiB, so a unit's JSON of any size takes no more).
class JsonTextWriter {
 public:
  explicit JsonTextWriter(std::FILE* out) : out_(out) {}
  JsonTextWriter(const JsonTextWriter&) = delete;
  JsonTextWriter& operator=(const JsonTextWriter&) = delete;
  ~JsonTextWriter() { flush(); }
  // `compact`: as dump() (no whitespace); else as dump(2) with every line after the first
  // indented by `base` more spaces.
  void write(const Json& j, bool compact, size_t base);
  // Text as it is (punctuation between values).
  void raw(std::string_view text) { buffer_.append(text.data(), text.data() + text.size()); }
  void flush();

 private:
  void value(const Json& j, bool compact, size_t depth);
  void string(const std::string& s);
  void indent(size_t n);
  std::FILE* out_;
  fmt::memory_buffer buffer_;
};

}  // namespace v3c::cli
