// The three output formats of `v3c parse`: one JSON document streamed unit by unit, NDJSON (one
// line per element) and a text trace.
#pragma once

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "v3c/syntax/sink.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::cli {

struct ParseSummary {
  std::string file_name;
  uint64_t file_size = 0;
  uint64_t units = 0;
  uint64_t unit_errors = 0;
  const Error* fatal = nullptr;  // the failure that ended parsing, if any
};

class ParseOutput {
 public:
  virtual ~ParseOutput() = default;
  // Events of the sample stream header, then of each unit in turn, go to sink().
  virtual Sink* sink() = 0;
  virtual void begin(const ParseSummary& s) = 0;
  virtual void header_done() = 0;
  // Whether the output had to cut the unit now complete (its events passed the memory limit),
  // as an error at `path`; ask before unit_done.
  virtual std::optional<Error> cut(const std::string& /*path*/) const { return std::nullopt; }
  // A unit is complete (or failed: `error` is its failure, else nullptr).
  virtual void unit_done(const Error* error) = 0;
  virtual void finish(const ParseSummary& s, const DiagnosticCollector& diags) = 0;
};

// The JSON tree of one unit is kept within `max_memory` (Limits::max_memory).
std::unique_ptr<ParseOutput> make_json_output(std::FILE* out, bool compact, uint64_t max_memory);
std::unique_ptr<ParseOutput> make_ndjson_output(std::FILE* out);
std::unique_ptr<ParseOutput> make_text_output(std::FILE* out);

}  // namespace v3c::cli
