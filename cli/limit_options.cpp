#include "limit_options.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "output.hpp"

namespace v3c::cli {
namespace {

std::optional<uint64_t> parse_count(std::string_view text) {
  uint64_t n = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, n);
  if (text.empty() || ec != std::errc{} || ptr != end) return std::nullopt;
  return n;
}

bool size_option(const Args& args, const char* name, uint64_t& out) {
  const auto text = args.value(name);
  if (!text) return true;
  const auto n = parse_size(*text);
  if (!n || *n == 0) {
    print_error(fmt::format("{} takes a size in bytes such as 512M or 2G, not '{}'", name, *text));
    return false;
  }
  out = *n;
  return true;
}

}  // namespace

std::set<std::string> with_limit_options(std::set<std::string> names) {
  names.insert({kMaxMemoryOption, kMaxFrameMemoryOption, kMaxCountOption, kMaxFrameTimeOption});
  return names;
}

std::optional<uint64_t> parse_size(std::string_view text) {
  size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  const auto number = parse_count(text.substr(0, digits));
  if (!number) return std::nullopt;
  std::string_view suffix = text.substr(digits);
  unsigned shift = 0;
  if (!suffix.empty()) {
    const std::string_view units = "KMGT";
    const char c = static_cast<char>(suffix[0] & ~0x20);  // upper case
    const size_t unit = units.find(c);
    if (unit == std::string_view::npos) return std::nullopt;
    shift = 10 * static_cast<unsigned>(unit + 1);
    suffix.remove_prefix(1);
    if (suffix != "" && suffix != "B" && suffix != "b" && suffix != "iB") return std::nullopt;
  }
  if (shift && *number > (UINT64_MAX >> shift)) return std::nullopt;
  return *number << shift;
}

bool read_limits(const Args& args, Limits& limits) {
  if (!size_option(args, kMaxMemoryOption, limits.max_memory) ||
      !size_option(args, kMaxFrameMemoryOption, limits.max_frame_memory))
    return false;
  if (const auto text = args.value(kMaxCountOption)) {
    const auto n = parse_count(*text);
    if (!n || *n == 0) {
      print_error(fmt::format("{} takes a number of at least 1, not '{}'", kMaxCountOption, *text));
      return false;
    }
    limits.max_count = *n;
  }
  if (const auto text = args.value(kMaxFrameTimeOption)) {
    double seconds = 0;
    const char* end = text->data() + text->size();
    const auto [ptr, ec] = std::from_chars(text->data(), end, seconds);
    if (text->empty() || ec != std::errc{} || ptr != end || !std::isfinite(seconds) ||
        seconds <= 0) {
      print_error(fmt::format("{} takes a number of seconds above 0 such as 2.5, not '{}'",
                              kMaxFrameTimeOption, *text));
      return false;
    }
    limits.max_frame_time = seconds;
  }
  return true;
}

}  // namespace v3c::cli
