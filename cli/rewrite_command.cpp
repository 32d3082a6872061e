// v3c rewrite: parse a stream, then write it back through the Writer.
#include <fmt/format.h>

#include "command_line.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "v3c/decoder/atlas/atlas_hash_stream.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_check.hpp"

namespace v3c::cli {
namespace {

constexpr const char* kRewriteHelp = R"(Usage: v3c rewrite FILE -o OUT [--hash-sei md5|crc|checksum]

Parses a V3C sample stream and writes it back through the syntax writer. For every valid
stream OUT is byte-identical to FILE: a check of the parser and writer on real data. OUT is
written only when the whole stream was rewritten; it may not be FILE.

With --hash-sei, every atlas frame gets a decoded atlas information hash SEI message (a suffix
SEI NAL unit after its last tile) of that hash type, over its high-level syntax, its patches
and its block-to-patch map (V-PCC), whole and per tile, in place of any it had; `v3c conform`
and `v3c check` verify such messages. Frames whose hashes v3c does not compute (V-PCC inter
patches, several V-PCC tiles) get none, and a note says how many.

Options:
  -o, --output OUT        the file to write (required)
      --hash-sei TYPE     add hash SEI messages: md5, crc or checksum
  -h, --help              this help

Exit codes: 0 ok, 1 usage, 2 input/output error, 3 invalid bitstream.
)";

}  // namespace

int rewrite_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line = read_command_line(argv,
                                              {.name = "rewrite",
                                               .help = kRewriteHelp,
                                               .with_value = {"--output", "--hash-sei"},
                                               .switches = {},
                                               .inputs = 1,
                                               .required = {"--output"},
                                               .usage = "one input file and -o OUT"},
                                              exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  std::optional<decoder::AtlasHashInserter> hashes;
  if (args.has("--hash-sei")) {
    const std::string type = *args.value("--hash-sei");
    const int code = type == "md5" ? 0 : type == "crc" ? 1 : type == "checksum" ? 2 : -1;
    if (code < 0) {
      print_error("--hash-sei takes md5, crc or checksum, not '" + type + "'");
      return kUsage;
    }
    hashes.emplace(static_cast<uint8_t>(code));
  }
  InputFile input;
  if (!open_input(args.positional()[0], input)) return kIo;
  Output out;
  if (const int e = out.open(args.value("--output"), true, {&input}); e != kOk) return e;

  UnitEdit edit;
  if (hashes) edit = [&hashes](SampleStreamV3cUnit& unit) { return hashes->edit(unit); };
  const Status st = write_back(input, out.file(), {}, edit);
  if (!st.ok()) {
    // A partial rewrite looks like a stream cut short: nothing is written.
    print_error(st);
    if (out.deferred()) print_note(out.name() + " is not written");
    return kInvalid;
  }
  if (!out.commit()) return kIo;
  if (hashes && hashes->unhashed() > 0)
    print_note(fmt::format("{} of {} atlas frames have no hash SEI message; the first: {}",
                           hashes->unhashed(), hashes->unhashed() + hashes->hashed(),
                           hashes->first_unhashed()));
  return kOk;
}

}  // namespace v3c::cli
