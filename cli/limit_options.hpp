// The resource-limit options that parse, stats, decode and diff share (docs/limits.md).
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "args.hpp"
#include "v3c/syntax/limits.hpp"

namespace v3c::cli {

// The lines of --help that describe them, for the option list of each command.
#define V3C_LIMIT_OPTIONS_HELP                                                                  \
  "  --max-memory SIZE          memory for one stream beyond the input (default 2G); SIZE is\n" \
  "                             bytes with an optional K, M, G or T (powers of 1024)\n"         \
  "  --max-frame-memory SIZE    memory for one decoded picture (default 256M)\n"                \
  "  --max-count N              entries in any one list the stream counts (default 1048576)\n"  \
  "  --max-frame-time SECONDS   decoding time of one picture (default 60)\n"

// `names` and the limit options: the with_value set of a command that takes them.
std::set<std::string> with_limit_options(std::set<std::string> names);

// "512M" -> 536870912: digits, then an optional K, M, G or T (either case, powers of 1024),
// optionally followed by B or iB.
std::optional<uint64_t> parse_size(std::string_view text);

// The limits the options give, the defaults for the others; false, with the error printed,
// when one is malformed.
bool read_limits(const Args& args, Limits& limits);

}  // namespace v3c::cli
