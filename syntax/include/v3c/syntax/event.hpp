// The vocabulary shared by visitors and sinks: element names with subscripts, descriptor kinds,
// element events and diagnostics.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>

namespace v3c {

// A spec name with up to three subscripts: vps_frame_width[j], pin_region_tile_id[j][i].
struct Name {
  const char* text = "";
  std::array<int32_t, 3> sub{};
  uint8_t count = 0;

  Name() = default;
  Name(const char* t) : text(t) {}  // NOLINT: implicit on purpose, plain names read best
  template <class... I>
  requires(sizeof...(I) >= 1 && sizeof...(I) <= 3 && (std::is_integral_v<I> && ...))
      Name(const char* t, I... idx)
      : text(t), sub{static_cast<int32_t>(idx)...}, count(static_cast<uint8_t>(sizeof...(I))) {}
};

// "vps_frame_width[0]"
std::string to_string(const Name& n);

enum class Desc : uint8_t { u, ue, se, f, bytes, inferred };

// "u(5)", "ue(v)", "se(v)", "f(1)", "b(8)", "inferred"
std::string desc_string(Desc d, unsigned width);

// Names a coded value (an enumeration); nullptr where the value has no name.
using NameFn = const char* (*)(uint64_t);

struct Element {
  Name name;
  Desc desc = Desc::u;
  uint8_t width = 0;   // n of u(n) and f(n)
  uint64_t bit = 0;    // absolute position of the first bit in the file
  uint64_t len = 0;    // length in bits
  uint64_t value = 0;  // raw value; two's complement when is_signed
  bool is_signed = false;
  bool inferred = false;
  const char* value_name = nullptr;
  std::span<const uint8_t> bytes;  // Desc::bytes only

  int64_t signed_value() const { return static_cast<int64_t>(value); }
};

enum class Severity : uint8_t { info, warning, error };
const char* to_string(Severity s);

// A conformance finding that does not stop parsing. `code` is stable (documented in docs/).
struct Diagnostic {
  Severity severity = Severity::error;
  std::string code;    // e.g. "reserved-value"
  std::string clause;  // spec clause, e.g. "ISO/IEC 23090-5 8.4.2"
  std::string message;
  std::string path;
  uint64_t bit = 0;
};

}  // namespace v3c
