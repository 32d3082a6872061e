// Streaming text sinks: an NDJSON line per element and a human-readable trace. Both write to a
// FILE* through a buffer, so output of any size streams.
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <string>
#include <vector>

#include "v3c/syntax/sink.hpp"

namespace v3c {

// Tracks the dotted path of the scopes opened so far ("units[2].v3c_unit_header").
class PathTracker {
 public:
  void push(const Name& n);
  void pop();
  const std::string& path() const { return path_; }
  size_t depth() const { return lengths_.size(); }

 private:
  std::string path_;
  std::vector<size_t> lengths_;
};

class BufferedOutput {
 public:
  explicit BufferedOutput(std::FILE* out) : out_(out) {}
  BufferedOutput(const BufferedOutput&) = delete;
  BufferedOutput& operator=(const BufferedOutput&) = delete;
  ~BufferedOutput() { flush(); }
  fmt::memory_buffer& buf() { return buf_; }
  void maybe_flush() {
    if (buf_.size() > (1u << 16)) flush();
  }
  void flush();

 private:
  std::FILE* out_;
  fmt::memory_buffer buf_;
};

// {"path":"units[0].v3c_unit_header.vuh_unit_type","value":0,"name":"V3C_VPS","bit":8,"len":5,"desc":"u(5)"}
class NdjsonSink final : public Sink {
 public:
  explicit NdjsonSink(std::FILE* out) : out_(out) {}
  void begin(const Name& n) override { path_.push(n); }
  void end() override { path_.pop(); }
  void element(const Element& e) override;
  void diagnostic(const Diagnostic& d) override;
  void attribute(std::string_view key, uint64_t value) override;
  void attribute(std::string_view key, std::string_view value) override;
  void flush() { out_.flush(); }

 private:
  BufferedOutput out_;
  PathTracker path_;
};

// One line per element: byte.bit position, length, indented name, value, descriptor.
class TraceSink final : public Sink {
 public:
  explicit TraceSink(std::FILE* out) : out_(out) {}
  void begin(const Name& n) override;
  void end() override;
  void element(const Element& e) override;
  void diagnostic(const Diagnostic& d) override;
  void attribute(std::string_view key, uint64_t value) override;
  void attribute(std::string_view key, std::string_view value) override;
  void flush() { out_.flush(); }

 private:
  BufferedOutput out_;
  unsigned depth_ = 0;
};

}  // namespace v3c
