// What every subcommand does first: read its options, answer --help, check the usage, open the
// input, read numeric options.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "args.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::cli {

struct CommandSpec {
  const char* name;                      // "parse"
  const char* help;                      // printed by --help
  std::set<std::string> with_value;      // options taking a value ("-o" is "--output")
  std::set<std::string> switches;        // options without one ("--help" is implied)
  size_t inputs = 1;                     // positional arguments (0: one or more)
  std::vector<std::string> required;     // options that must be given, e.g. "--output"
  const char* usage = "one input file";  // what the command takes, for usage errors
};

// The arguments, or nullopt when the command is done: `exit` is then kOk after --help and
// kUsage after a usage error (printed).
std::optional<Args> read_command_line(const std::vector<std::string>& argv, const CommandSpec& spec,
                                      int& exit);

// "WHERE is cut by the end of the file (P of its S bytes are there)": the start of what extract
// and decode say of a unit the parser read as far as it goes (cut_by_end_of_file).
std::string cut_unit(const std::string& where, const SampleStreamV3cUnit& unit);

// Opens (maps) an input file; false, with the error printed, when it cannot.
bool open_input(const std::string& path, InputFile& input);

// --format: one of `allowed` (the first is the default), or nullopt (printed) for another.
std::optional<std::string> format_option(const Args& args, std::vector<std::string> allowed);

// A decimal option in [min, max]; false, with the error printed, when it is not one. `out` is
// left alone when the option is absent.
bool number_option(const Args& args, const std::string& name, uint64_t min, uint64_t max,
                   std::optional<uint64_t>& out);

}  // namespace v3c::cli
