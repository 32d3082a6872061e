#include "output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "args.hpp"
#include "v3c/decoder/video/png_writer.hpp"
#include "v3c/decoder/video/yuv_to_rgb.hpp"

namespace v3c::cli {
namespace {

namespace fs = std::filesystem;

// Per thread: what the main thread's writer was writing when it threw, not a worker's file.
std::string& last_opened_name() {
  thread_local std::string name = "standard output";
  return name;
}

std::optional<std::string> same_as_input(const struct stat& st, const std::string& what,
                                         std::initializer_list<const InputFile*> inputs) {
  if (!S_ISREG(st.st_mode)) return std::nullopt;
  const FileId id{static_cast<uint64_t>(st.st_dev), static_cast<uint64_t>(st.st_ino)};
  for (const InputFile* input : inputs) {
    if (input && input->id() == id)
      return fmt::format("{} is the input file {}: refusing to write over an input", what,
                         input->path());
  }
  return std::nullopt;
}

// The permissions a file created now gets: 0666 less the process's umask.
mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

std::optional<std::string> same_file_as_input(const fs::path& path,
                                              std::initializer_list<const InputFile*> inputs) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return same_as_input(st, "the output " + path.string(), inputs);
}

bool write_whole_file(const fs::path& path, std::string_view bytes,
                      std::initializer_list<const InputFile*> inputs) {
  Output out;
  if (out.open(path.string(), true, inputs) != kOk) return false;
  if (std::fwrite(bytes.data(), 1, bytes.size(), out.file()) != bytes.size()) {
    print_error(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
    return false;
  }
  return out.commit();
}

Status encode_texture_png(video::Picture&& picture, int level,
                          const std::function<bool(std::span<const uint8_t>)>& consume,
                          const std::string& what) {
  video::RgbImage rgb;
  TRY(video::yuv_to_rgb_bt709(picture, rgb));
  picture = {};  // its samples are in rgb now
  return video::encode_png(std::move(rgb), level, consume, what);
}

bool write_texture_png(const fs::path& path, video::Picture&& picture, int level,
                       const InputFile* input) {
  bool written = false;
  const Status st = encode_texture_png(
      std::move(picture), level,
      [&](std::span<const uint8_t> bytes) {
        written = true;
        return write_whole_file(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()},
                                {input});
      },
      path.string());
  if (!st.ok() && !written) print_error(st.error().message);  // it names the file
  return st.ok();
}

const std::string& Output::last_opened() { return last_opened_name(); }

Output::~Output() { discard(); }

int Output::open_in_place(const std::string& path, bool binary) {
  file_ = std::fopen(path.c_str(), binary ? "wb" : "w");
  if (!file_) {
    print_error(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
    return kIo;
  }
  owned_ = true;
  return kOk;
}

int Output::open(const std::optional<std::string>& path, bool binary,
                 std::initializer_list<const InputFile*> inputs) {
  if (!path || *path == "-") {
    name_ = "standard output";
    last_opened_name() = name_;
    struct stat st {};
    if (::fstat(STDOUT_FILENO, &st) == 0) {
      if (auto same = same_as_input(st, name_, inputs)) {
        print_error(*same);
        return kUsage;
      }
    }
    file_ = stdout;
    owned_ = false;
    return kOk;
  }
  name_ = *path;
  last_opened_name() = name_;
  struct stat st {};
  const bool exists = ::stat(path->c_str(), &st) == 0;
  if (exists) {
    if (auto same = same_as_input(st, "the output " + *path, inputs)) {
      print_error(*same);
      return kUsage;
    }
    if (S_ISDIR(st.st_mode)) {
      print_error(fmt::format("cannot write {}: it is a directory", *path));
      return kIo;
    }
  }
  if (exists && !S_ISREG(st.st_mode)) return open_in_place(*path, binary);  // a device, a pipe
  // A symlink is followed: the file it names is replaced, the link stays.
  target_ = *path;
  if (exists) {
    if (char* real = ::realpath(path->c_str(), nullptr)) {
      target_ = real;
      std::free(real);
    }
  }
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  // Built by appending: GCC 12 at -O3 warns falsely (-Wrestrict) about "." + a string.
  std::string hidden = ".";
  hidden += target_.filename().string();
  hidden += ".v3c-XXXXXX";
  std::string pattern = (parent / hidden).string();
  const int fd = ::mkstemp(pattern.data());
  // A writable file in a directory we may not write to: written in place, as it must be.
  if (fd < 0 && exists && (errno == EACCES || errno == EROFS) && ::access(path->c_str(), W_OK) == 0)
    return open_in_place(*path, binary);
  if (fd < 0) {
    print_error(fmt::format("cannot write {}: {}", *path, std::strerror(errno)));
    return kIo;
  }
  temporary_ = pattern;
  // mkstemp makes the file 0600: give it the old file's permissions, or a new file's.
  (void)::fchmod(fd, exists ? (st.st_mode & 07777) : new_file_mode());
  file_ = ::fdopen(fd, binary ? "wb" : "w");
  if (!file_) {
    print_error(fmt::format("cannot write {}: {}", *path, std::strerror(errno)));
    ::close(fd);
    discard();
    return kIo;
  }
  owned_ = true;
  return kOk;
}

bool Output::commit() {
  if (!file_) return true;
  errno = 0;
  bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  int err = ok ? 0 : errno;
  if (owned_ && std::fclose(file_) != 0) {
    if (ok) err = errno;
    ok = false;
  }
  file_ = nullptr;
  if (ok && !temporary_.empty()) {
    ok = std::rename(temporary_.c_str(), target_.c_str()) == 0;
    if (!ok) err = errno;
  }
  if (!ok) {
    print_error(fmt::format("writing {} failed: {}", name_,
                            err ? std::strerror(err) : "a write did not complete"));
    discard();
    return false;
  }
  temporary_.clear();
  return true;
}

void Output::discard() {
  if (file_ && owned_) std::fclose(file_);
  file_ = nullptr;
  if (!temporary_.empty()) {
    std::error_code ec;
    fs::remove(temporary_, ec);
    temporary_.clear();
  }
}

void print_error(const std::string& message) { fmt::print(stderr, "v3c: error: {}\n", message); }

void print_error(const Status& status) { print_error(status.describe()); }

void print_note(const std::string& message) { fmt::print(stderr, "v3c: note: {}\n", message); }

std::string finding_line(std::string_view severity, std::string_view code, std::string_view message,
                         std::string_view path, uint64_t bit) {
  return fmt::format("{}: byte {} bit {}{}{}: {} [{}]", severity, bit / 8, bit % 8,
                     path.empty() ? "" : " in ", path, message, code);
}

void print_diagnostics(const DiagnosticCollector& diags, bool verbose, size_t max) {
  size_t printed = 0;
  for (const Diagnostic& d : diags.kept()) {
    if (d.severity != Severity::error && !verbose) continue;
    if (printed == max) break;
    fmt::print(stderr, "v3c: {}\n",
               finding_line(to_string(d.severity), d.code, d.message, d.path, d.bit));
    ++printed;
  }
  const size_t all = verbose ? diags.total() : diags.count(Severity::error);
  if (all > printed)
    fmt::print(stderr, "v3c: ... and {} more {}\n", all - printed,
               verbose ? "diagnostics" : "error diagnostics");
}

Json error_json(const Error& e) {
  Json j = Json::object();
  j["message"] = e.message;
  j["path"] = e.path;
  j["byte"] = e.bit / 8;
  j["bit"] = e.bit;
  return j;
}

}  // namespace v3c::cli
