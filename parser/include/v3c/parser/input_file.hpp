// A read-only memory map of an input file. Pages already parsed can be released, so memory
// stays flat however long the file is.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "v3c/syntax/status.hpp"

namespace v3c {

// A file's identity: two paths (through links or symlinks) name one file when these are equal.
struct FileId {
  uint64_t device = 0;
  uint64_t inode = 0;
  bool operator==(const FileId&) const = default;
};

class InputFile {
 public:
  InputFile() = default;
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  InputFile(InputFile&& o) noexcept;
  InputFile& operator=(InputFile&& o) noexcept;
  ~InputFile();

  // Opens and maps `path`. An empty file maps to an empty span. "-" is standard input: mapped
  // when it is a regular file, else read into memory (at most kMaxStandardInput bytes).
  [[nodiscard]] Status open(const std::string& path);
  static constexpr uint64_t kMaxStandardInput = uint64_t{16} << 30;
  std::span<const uint8_t> data() const { return {data_, size_}; }
  uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }
  const FileId& id() const { return id_; }
  // Drops the pages wholly before byte `offset` from memory; they are read again if touched.
  void release_before(uint64_t offset);

 private:
  void close();
  Status read_pipe(int fd);
  std::string path_;
  FileId id_;
  std::vector<uint8_t> buffer_;  // standard input read from a pipe
  const uint8_t* data_ = nullptr;
  uint64_t size_ = 0;
  uint64_t released_ = 0;
};

}  // namespace v3c
