#include "conformance_logs.hpp"

#include <cstdio>

#include "args.hpp"
#include "output.hpp"

namespace v3c::cli {

namespace fs = std::filesystem;

bool make_output_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    print_error("cannot create the directory " + dir.string());
    return false;
  }
  return true;
}

bool write_log(const fs::path& path, const std::string& text, const InputFile& input) {
  Output out;
  if (out.open(path.string(), false, {&input}) != kOk) return false;
  if (std::fwrite(text.data(), 1, text.size(), out.file()) != text.size()) {
    print_error("cannot write " + path.string());
    return false;
  }
  return out.commit();
}

}  // namespace v3c::cli
