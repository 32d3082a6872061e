// Whole-stream checks that need no expected output: is the stream valid (every unit parses to
// its end, no diagnostic of severity error), and does writing it back give its bytes.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "v3c/parser/input_file.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c {

struct StreamFinding {
  std::string severity, code, message, path;
  uint64_t bit = 0;
};

struct StreamValidity {
  bool complete = true;  // every unit parsed to its end
  uint64_t units = 0, errors = 0, warnings = 0;
  // The first `max_listed` errors (and warnings, where asked), in file order.
  std::vector<StreamFinding> listed;
  bool valid() const { return errors == 0; }
};

// Parses the whole stream (Depth::full), releasing the pages read as it goes.
StreamValidity check_stream(InputFile& input, const Limits& limits, bool list_warnings,
                            size_t max_listed);

// The stream parsed (Depth::full) and written back to `out` through StreamWriter, one unit at a
// time (the pages read are released as it goes); fails on the first unit that does not parse.
// `edit`, when given, may change each unit before it is written (keeping its sizes right).
using UnitEdit = std::function<Status(SampleStreamV3cUnit&)>;
[[nodiscard]] Status write_back(InputFile& input, std::FILE* out, const Limits& limits,
                                const UnitEdit& edit = {});

// Writes the parsed stream back through StreamWriter and compares: none when the bytes are the
// input's, else the first byte that differs (or the size where one is a prefix of the other),
// or, in `error`, why it could not be written.
std::optional<uint64_t> rewrite_difference(InputFile& input, const Limits& limits,
                                           std::string& error);

}  // namespace v3c
