#include "support/streams.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace v3c::test {

std::filesystem::path streams_dir() {
  if (const char* env = std::getenv("V3C_STREAMS_DIR"); env && *env) return env;
  return V3C_STREAMS_DIR_DEFAULT;
}

bool streams_available() { return std::filesystem::is_regular_file(streams_dir() / "MANIFEST.md"); }

std::vector<std::filesystem::path> all_v3c_streams() {
  std::vector<std::filesystem::path> out;
  const auto dir = streams_dir();
  if (std::filesystem::is_directory(dir / "vpcc"))
    for (const auto& e : std::filesystem::directory_iterator(dir / "vpcc"))
      if (e.path().extension() == ".vpcc") out.push_back(e.path());
  if (std::filesystem::is_directory(dir / "vdmc"))
    for (const auto& d : std::filesystem::directory_iterator(dir / "vdmc"))
      if (d.is_directory())
        for (const auto& e : std::filesystem::directory_iterator(d.path()))
          if (e.path().extension() == ".vdmc") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<uint8_t> read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace v3c::test

namespace v3c::test {

std::filesystem::path conformance_log(const std::filesystem::path& stream,
                                      const std::string& kind) {
  const std::string suffix = "_conformance_dec_" + kind + ".txt";
  for (const auto& e : std::filesystem::directory_iterator(stream.parent_path()))
    if (e.path().filename().string().ends_with(suffix)) return e.path();
  return {};
}

}  // namespace v3c::test
