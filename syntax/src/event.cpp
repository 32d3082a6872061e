#include "v3c/syntax/event.hpp"

#include <fmt/format.h>

namespace v3c {

std::string to_string(const Name& n) {
  std::string s = n.text;
  for (uint8_t i = 0; i < n.count; ++i) s += fmt::format("[{}]", n.sub[i]);
  return s;
}

std::string desc_string(Desc d, unsigned width) {
  switch (d) {
    case Desc::u:
      return fmt::format("u({})", width);
    case Desc::f:
      return fmt::format("f({})", width);
    case Desc::ue:
      return "ue(v)";
    case Desc::se:
      return "se(v)";
    case Desc::bytes:
      return "b(8)";
    case Desc::inferred:
      return "inferred";
  }
  return "?";
}

const char* to_string(Severity s) {
  switch (s) {
    case Severity::info:
      return "info";
    case Severity::warning:
      return "warning";
    case Severity::error:
      return "error";
  }
  return "?";
}

}  // namespace v3c
