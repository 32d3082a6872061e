// v3c_make_big_stream IN OUT MIN_BYTES: writes a V3C sample stream of at least MIN_BYTES bytes
// made of the units of the sample stream IN repeated in order (VPS included each round), behind
// IN's sample-stream header. The units of IN are read once (payloads stay views into the mapped
// input, depth units); the output is written unit by unit and never held in memory.
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/parser/stream_writer.hpp"

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "v3c_make_big_stream: %s\n", message.c_str());
  return 1;
}

bool parse_size(std::string_view text, uint64_t& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc{} && ptr == end;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "Usage: v3c_make_big_stream IN OUT MIN_BYTES\n");
    return 1;
  }
  const std::string in_path = argv[1];
  const std::string out_path = argv[2];
  uint64_t min_bytes = 0;
  if (!parse_size(argv[3], min_bytes)) return fail(std::string("bad MIN_BYTES: ") + argv[3]);

  v3c::InputFile input;
  if (v3c::Status st = input.open(in_path); !st.ok()) return fail(st.error().message);

  // Framing only: each payload is kept as a view into the mapped input and written back as is.
  v3c::StreamParser parser(input.data(), v3c::ParseOptions{v3c::Depth::units});
  if (v3c::Status st = parser.read_header(); !st.ok()) return fail(in_path + ": " + st.describe());
  std::vector<v3c::SampleStreamV3cUnit> units;
  v3c::SampleStreamV3cUnit unit;
  v3c::Status st;
  while (parser.next(unit, st)) {
    if (!st.ok()) return fail(in_path + ": " + st.describe());
    if (!unit.payload_status.ok()) return fail(in_path + ": " + unit.payload_status.describe());
    units.push_back(std::move(unit));
  }
  if (units.empty()) return fail(in_path + " has no V3C units");

  std::FILE* out = std::fopen(out_path.c_str(), "wb");
  if (!out) return fail("cannot write " + out_path + ": " + std::strerror(errno));
  std::vector<char> buffer(size_t{1} << 20);
  std::setvbuf(out, buffer.data(), _IOFBF, buffer.size());

  v3c::StreamWriter writer(out);
  st = writer.write_header(parser.header());
  uint64_t rounds = 0;
  while (st.ok() && writer.bytes_written() < min_bytes) {
    for (const auto& u : units) {
      st = writer.write_unit(u);
      if (!st.ok()) break;
    }
    ++rounds;
  }
  const bool closed = std::fclose(out) == 0;
  if (!st.ok()) return fail(out_path + ": " + st.describe());
  if (!closed) return fail("writing " + out_path + " failed: " + std::strerror(errno));
  std::printf("%s: %llu bytes, %llu rounds of %zu units\n", out_path.c_str(),
              static_cast<unsigned long long>(writer.bytes_written()),
              static_cast<unsigned long long>(rounds), units.size());
  return 0;
}
