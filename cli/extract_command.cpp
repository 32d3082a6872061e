// v3c extract: one video sub-bitstream of a V3C sample stream as an Annex-B byte stream.
#include <fmt/format.h>

#include <cctype>
#include <optional>

#include "command_line.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "v3c/parser/annexb.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c::cli {
namespace {

constexpr const char* kExtractHelp =
    R"(Usage: v3c extract FILE --unit avd|gvd|ovd|pvd [options] -o OUT.hevc

Writes the video sub-bitstream of the chosen V3C units as an Annex-B byte stream (every NAL
unit behind a start code), ready for any HEVC decoder. All matching units are concatenated in
stream order.

Options:
  --unit avd|gvd|ovd|pvd  attribute, geometry, occupancy or packed video (required; any case)
  --atlas N               only units of atlas N (vuh_atlas_id)
  --attribute N           only attribute units of attribute N (vuh_attribute_index)
  --map N                 only units of map N (vuh_map_index)
  -o, --output OUT        the file to write (required; - for standard output)
  -h, --help              this help

Exit codes: 0 ok, 1 usage, 2 input/output error, 3 invalid bitstream or no matching unit.
)";

std::optional<uint8_t> unit_type_of(std::string name) {
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (name == "ovd") return V3C_OVD;
  if (name == "gvd") return V3C_GVD;
  if (name == "avd") return V3C_AVD;
  if (name == "pvd") return V3C_PVD;
  return std::nullopt;
}

// A non-negative integer option; false (and a message) when malformed.
}  // namespace

int extract_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line =
      read_command_line(argv,
                        {.name = "extract",
                         .help = kExtractHelp,
                         .with_value = {"--unit", "--atlas", "--attribute", "--map", "--output"},
                         .switches = {},
                         .inputs = 1,
                         .required = {"--unit", "--output"},
                         .usage = "one input file, --unit and -o OUT"},
                        exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  const auto type = unit_type_of(*args.value("--unit"));
  if (!type) {
    print_error("unknown unit '" + *args.value("--unit") + "': use avd, gvd, ovd or pvd");
    return kUsage;
  }
  std::optional<uint64_t> atlas, attribute, map;
  if (!number_option(args, "--atlas", 0, 63, atlas) ||
      !number_option(args, "--attribute", 0, 127, attribute) ||
      !number_option(args, "--map", 0, 15, map))
    return kUsage;

  InputFile input;
  if (!open_input(args.positional()[0], input)) return kIo;
  Output out;
  if (const int e = out.open(args.value("--output"), true, {&input}); e != kOk) return e;

  StreamParser parser(input.data(),
                      ParseOptions{.depth = Depth::nal, .limits = {}, .salvage_cut_unit = true});
  Status fatal = parser.read_header();
  SampleStreamV3cUnit unit;
  size_t matched = 0;
  int code = kOk;
  while (fatal.ok() && parser.next(unit, fatal)) {
    // A unit the end of the file cuts: its whole NAL units are written, the rest is named.
    const bool cut = !fatal.ok() && unit.cut_by_end_of_file;
    if (!fatal.ok() && !cut) break;
    const V3cUnitHeader& h = unit.unit.header;
    if (h.vuh_unit_type != *type || (atlas && h.vuh_atlas_id != *atlas) ||
        (attribute && h.vuh_attribute_index != *attribute) || (map && h.vuh_map_index != *map))
      continue;
    if (cut) {
      uint64_t kept = 4;  // the unit header
      for (const VideoNalUnit& n : unit.unit.video.nal_units) kept += 4 + n.nal_unit_length;
      print_error(
          cut_unit(fmt::format("unit {} at byte {}", parser.unit_index(), parser.unit_offset()),
                   unit) +
          fmt::format(": its {} whole NAL units are written, its last {} bytes are lost",
                      unit.unit.video.nal_units.size(), unit.ssvu_v3c_unit_size - kept));
      fatal = {};  // reported
      code = kInvalid;
      if (unit.unit.video.nal_units.empty()) break;
    } else if (!unit.payload_status.ok()) {
      print_error(fmt::format("unit {} at byte {}: {}", parser.unit_index(), parser.unit_offset(),
                              unit.payload_status.describe()));
      code = kInvalid;
      continue;
    }
    const std::vector<uint8_t> bytes = to_annex_b(unit.unit.video);
    if (std::fwrite(bytes.data(), 1, bytes.size(), out.file()) != bytes.size()) break;
    ++matched;
    input.release_before(parser.position());
  }
  if (!fatal.ok()) {
    print_error(fatal);
    code = kInvalid;
  }
  if (matched == 0) {
    if (code == kOk) print_error("no " + *args.value("--unit") + " unit matches");
    if (out.deferred()) print_note(out.name() + " is not written");
    return kInvalid;
  }
  if (!out.commit()) return kIo;
  return code;
}

}  // namespace v3c::cli
