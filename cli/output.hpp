// Output destinations and error reporting shared by the subcommands.
#pragma once

#include <cstdio>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "v3c/decoder/video/picture.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/syntax/sinks/json_sink.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::cli {

// Standard output, or the file named by -o. A regular file is written to a temporary file in
// its directory and renamed into place by commit(), so a command that fails (or is killed)
// leaves an existing file as it was and no partial one; devices and pipes are written directly.
// An output that is one of the command's inputs (same device and inode: links and symlinks
// count) is refused before anything is touched.
class Output {
 public:
  Output() = default;
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  ~Output();  // discards what was not committed

  // kOk, or (the error printed) kUsage for an output that is an input, kIo when it cannot be
  // created. "-" and no path are standard output.
  [[nodiscard]] int open(const std::optional<std::string>& path, bool binary,
                         std::initializer_list<const InputFile*> inputs);
  std::FILE* file() const { return file_; }
  // Flushes, closes and renames into place; false (printed) when anything failed to be written.
  [[nodiscard]] bool commit();
  // Drops the temporary file: an existing file of that name is left untouched.
  void discard();
  const std::string& name() const { return name_; }
  // Whether nothing reaches the destination before commit() (a regular file).
  bool deferred() const { return !temporary_.empty(); }

  // The name of the output opened last: where a write error thrown by a writer (fmt::print
  // throws std::system_error) happened.
  static const std::string& last_opened();

 private:
  int open_in_place(const std::string& path, bool binary);  // no temporary file
  std::FILE* file_ = nullptr;
  bool owned_ = false;
  std::string name_;
  std::filesystem::path target_, temporary_;  // temporary_ is empty for direct writes
};

// Whether `path` (an existing file, through any link) is one of `inputs`; the message says so.
std::optional<std::string> same_file_as_input(const std::filesystem::path& path,
                                              std::initializer_list<const InputFile*> inputs);

// `bytes` as the file `path`, through Output (a temporary file renamed into place); false when
// it failed, the error printed. Safe on worker threads.
bool write_whole_file(const std::filesystem::path& path, std::string_view bytes,
                      std::initializer_list<const InputFile*> inputs);

// A decoded picture as PNG bytes (BT.709 to RGB as the model converts its textures, zlib level
// `level`), handed to `consume` as encode_png does; the picture is released once converted.
// `what` names the file in an error.
Status encode_texture_png(video::Picture&& picture, int level,
                          const std::function<bool(std::span<const uint8_t>)>& consume,
                          const std::string& what);
// That PNG as the file `path`, through write_whole_file; false when it failed, the error
// printed.
bool write_texture_png(const std::filesystem::path& path, video::Picture&& picture, int level,
                       const InputFile* input);

void print_error(const std::string& message);
void print_note(const std::string& message);  // "v3c: note: ..."
// "error: byte B bit b in PATH: MESSAGE [CODE]" (no " in PATH" for an empty path): how a
// diagnostic or failure is printed on a line of its own.
std::string finding_line(std::string_view severity, std::string_view code, std::string_view message,
                         std::string_view path, uint64_t bit);
// The diagnostics on standard error: the errors (and with `verbose` the warnings and infos), at
// most `max` of them, then a line with the count of the rest.
void print_diagnostics(const DiagnosticCollector& diags, bool verbose, size_t max = 20);
void print_error(const Status& status);
Json error_json(const Error& e);

}  // namespace v3c::cli
