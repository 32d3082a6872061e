#include "command_line.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "output.hpp"

namespace v3c::cli {

std::optional<Args> read_command_line(const std::vector<std::string>& argv, const CommandSpec& spec,
                                      int& exit) {
  std::set<std::string> switches = spec.switches;
  switches.insert("--help");
  Args args(argv, spec.with_value, switches);
  exit = kUsage;
  if (!args.ok()) {
    print_error(fmt::format("{} (see v3c {} --help)", args.error(), spec.name));
    return std::nullopt;
  }
  if (args.has("--help")) {
    fmt::print("{}", spec.help);
    exit = kOk;
    return std::nullopt;
  }
  bool complete =
      spec.inputs == 0 ? !args.positional().empty() : args.positional().size() == spec.inputs;
  for (const std::string& option : spec.required) complete = complete && args.has(option);
  if (!complete) {
    print_error(fmt::format("{} takes {} (see v3c {} --help)", spec.name, spec.usage, spec.name));
    return std::nullopt;
  }
  return args;
}

std::string cut_unit(const std::string& where, const SampleStreamV3cUnit& unit) {
  return fmt::format("{} is cut by the end of the file ({} of its {} bytes are there)", where,
                     unit.present_bytes, unit.ssvu_v3c_unit_size);
}

bool open_input(const std::string& path, InputFile& input) {
  if (Status st = input.open(path); !st.ok()) {
    print_error(st.error().message);
    return false;
  }
  return true;
}

std::optional<std::string> format_option(const Args& args, std::vector<std::string> allowed) {
  const std::string format = args.value("--format").value_or(allowed.front());
  if (std::find(allowed.begin(), allowed.end(), format) != allowed.end()) return format;
  std::string list;
  for (size_t i = 0; i < allowed.size(); ++i)
    list += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + allowed[i];
  print_error("unknown format '" + format + "': use " + list);
  return std::nullopt;
}

bool number_option(const Args& args, const std::string& name, uint64_t min, uint64_t max,
                   std::optional<uint64_t>& out) {
  const auto text = args.value(name);
  if (!text) return true;
  uint64_t n = 0;
  const char* end = text->data() + text->size();
  const auto [ptr, ec] = std::from_chars(text->data(), end, n);
  if (ec == std::errc{} && ptr == end && !text->empty() && n >= min && n <= max) {
    out = n;
    return true;
  }
  if (max == UINT64_MAX)
    print_error(fmt::format("{} takes a number of at least {}, not '{}'", name, min, *text));
  else
    print_error(fmt::format("{} takes a number from {} to {}, not '{}'", name, min, max, *text));
  return false;
}

}  // namespace v3c::cli
