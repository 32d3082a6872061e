#include "v3c/parser/input_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace v3c {

InputFile::InputFile(InputFile&& o) noexcept { *this = std::move(o); }

InputFile& InputFile::operator=(InputFile&& o) noexcept {
  if (this != &o) {
    close();
    path_ = std::move(o.path_);
    data_ = std::exchange(o.data_, nullptr);
    size_ = std::exchange(o.size_, 0);
    released_ = std::exchange(o.released_, 0);
    id_ = o.id_;
    buffer_ = std::move(o.buffer_);
  }
  return *this;
}

InputFile::~InputFile() { close(); }

void InputFile::close() {
  if (data_ && size_ && buffer_.empty()) munmap(const_cast<uint8_t*>(data_), size_);
  buffer_.clear();
  data_ = nullptr;
  size_ = 0;
}

Status InputFile::read_pipe(int fd) {
  uint8_t chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      return Status(Error{"cannot read " + path_ + ": " + std::strerror(errno), "", 0});
    }
    if (buffer_.size() + static_cast<size_t>(n) > kMaxStandardInput)
      return Status(Error{path_ + " is longer than " + std::to_string(kMaxStandardInput >> 30) +
                              " GiB: give the stream as a file",
                          "", 0});
    buffer_.insert(buffer_.end(), chunk, chunk + n);
  }
  data_ = buffer_.data();
  size_ = buffer_.size();
  return {};
}

Status InputFile::open(const std::string& path) {
  close();
  path_ = path;
  const bool standard_input = path == "-";
  if (standard_input) path_ = "standard input";
  const int fd = standard_input ? ::dup(STDIN_FILENO) : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status(Error{"cannot open " + path_ + ": " + std::strerror(errno), "", 0});
  struct stat st {};
  if (fstat(fd, &st) != 0) {
    ::close(fd);
    return Status(Error{"cannot open " + path_ + ": " + std::strerror(errno), "", 0});
  }
  if (standard_input && !S_ISREG(st.st_mode)) {
    Status read = read_pipe(fd);
    ::close(fd);
    return read;
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return Status(Error{path + " is not a regular file", "", 0});
  }
  size_ = static_cast<uint64_t>(st.st_size);
  id_ = {static_cast<uint64_t>(st.st_dev), static_cast<uint64_t>(st.st_ino)};
  if (size_ > 0) {
    void* p = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      const int err = errno;
      ::close(fd);
      size_ = 0;
      return Status(Error{"cannot map " + path + ": " + std::strerror(err), "", 0});
    }
    data_ = static_cast<const uint8_t*>(p);
    madvise(p, size_, MADV_SEQUENTIAL);
  }
  ::close(fd);
  return {};
}

void InputFile::release_before(uint64_t offset) {
  if (!buffer_.empty()) return;
  const auto page = static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
  const uint64_t end = (offset / page) * page;
  if (!data_ || end <= released_ + 64 * page) return;  // release in chunks, not page by page
  // A fault just past the released range can map a whole large page-cache folio again, pages
  // before the range included; starting again from a 2 MiB boundary drops those too.
  constexpr uint64_t kFolio = uint64_t{2} << 20;
  const uint64_t start = (released_ / kFolio) * kFolio;
  madvise(const_cast<uint8_t*>(data_) + start, end - start, MADV_DONTNEED);
  released_ = end;
}

}  // namespace v3c
