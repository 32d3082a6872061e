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
  // indented by `base` more spaces. A tree of a JsonSink with element records comes with its
  // records(): each of its floating-point values is written as element_json() of its record.
  void write(const Json& j, bool compact, size_t base,
             const std::vector<ElementRecord>* records = nullptr);
  // Text as it is (punctuation between values).
  void raw(std::string_view text) { buffer_.append(text.data(), text.data() + text.size()); }
  void flush();

 private:
  void value(const Json& j, bool compact, size_t depth);
  void element(const ElementRecord& r, bool compact, size_t depth);
  void string(std::string_view s);
  void indent(size_t n);
  std::FILE* out_;
  fmt::memory_buffer buffer_;
  const std::vector<ElementRecord>* records_ = nullptr;  // of the tree being written
};

}  // namespace v3c::cli
