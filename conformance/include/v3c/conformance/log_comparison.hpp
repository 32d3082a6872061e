// The reference decoder's conformance logs compared as its own checker compares them: line by
// line, each line's `Key = value` pairs (separated by commas) key by key, spaces and header lines
// (`****...`) ignored; the first difference named by its frame, key and both values.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace v3c::conformance {

// One line of a log: its number in the file (from 1) and its fields, in order. A line without
// `=` (a section name, as the picture log's "Geometry") is one field with an empty key.
struct LogRecord {
  size_t line = 0;
  std::vector<std::pair<std::string, std::string>> fields;
  // The frame it belongs to: the last IdxOutOrderCntVal or AtlasFrameIndex up to it ("" before
  // any).
  std::string frame;
};

std::vector<LogRecord> parse_log(std::string_view text);

// Whether a key starts a frame's lines (IdxOutOrderCntVal, AtlasFrameIndex): LogRecord::frame.
bool is_frame_key(const std::string& key);

struct LogMismatch {
  size_t expected_line = 0, actual_line = 0;  // 0 where the record is missing on that side
  std::string frame;
  std::string key;  // the first key that differs (a field present on one side only counts)
  std::string expected, actual;
};

struct LogComparison {
  size_t expected_records = 0, actual_records = 0;
  size_t equal_records = 0;  // records equal, from the first, up to the first difference
  std::optional<LogMismatch> first;
  bool equal() const { return !first; }
};

LogComparison compare_logs(std::string_view expected, std::string_view actual);

}  // namespace v3c::conformance
