// v3c rewrite: parse a stream, then write it back through the Writer.
#include <fmt/format.h>

#include "command_line.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_check.hpp"

namespace v3c::cli {
namespace {

constexpr const char* kHelp = R"(Usage: v3c rewrite FILE -o OUT

Parses a V3C sample stream and writes it back through the syntax writer. For every valid
stream OUT is byte-identical to FILE: a check of the parser and writer on real data. OUT is
written only when the whole stream was rewritten; it may not be FILE.

Options:
  -o, --output OUT   the file to write (required)
  -h, --help         this help

Exit codes: 0 ok, 1 usage, 2 input/output error, 3 invalid bitstream.
)";

}  // namespace

int rewrite_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line = read_command_line(argv,
                                              {.name = "rewrite",
                                               .help = kHelp,
                                               .with_value = {"--output"},
                                               .switches = {},
                                               .inputs = 1,
                                               .required = {"--output"},
                                               .usage = "one input file and -o OUT"},
                                              exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  InputFile input;
  if (!open_input(args.positional()[0], input)) return kIo;
  Output out;
  if (const int e = out.open(args.value("--output"), true, {&input}); e != kOk) return e;

  const Status st = write_back(input, out.file(), {});
  if (!st.ok()) {
    // A partial rewrite looks like a stream cut short: nothing is written.
    print_error(st);
    if (out.deferred()) print_note(out.name() + " is not written");
    return kInvalid;
  }
  if (!out.commit()) return kIo;
  return kOk;
}

}  // namespace v3c::cli
