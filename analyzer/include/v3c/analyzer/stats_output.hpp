// `v3c stats` documents: the whole analysis of a stream (analyze_stream) and its JSON, CSV and
// text forms (docs/stats.md).
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "v3c/analyzer/bit_allocation.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/syntax/limits.hpp"

namespace v3c::analyzer {

struct AnalyzeResult {
  Status fatal;  // a framing failure that ended the stream
  uint64_t units = 0;
  std::vector<std::string> errors;  // units whose payload failed to parse, with where and why
};

// Parses the whole stream (full depth, within `limits`) into `allocation`. `progress` (may be
// empty) gets the byte position after each unit.
AnalyzeResult analyze_stream(std::span<const uint8_t> data, BitAllocation& allocation,
                             const Limits& limits = {},
                             const std::function<void(uint64_t)>& progress = {});
// The same of a mapped file, releasing the parsed pages as it goes.
AnalyzeResult analyze_stream(InputFile& input, BitAllocation& allocation, const Limits& limits = {},
                             const std::function<void(uint64_t)>& progress = {});

constexpr int kStatsSchemaVersion = 2;

// The whole document; without rows, "units", "frames", "groups" and "pictures" are empty
// arrays.
nlohmann::ordered_json stats_json(const BitAllocation& a, const std::string& file_name,
                                  bool with_rows = true);
// The same document written as it is made, row by row (memory: one row, not the document).
// False when writing failed.
bool write_stats_json(const BitAllocation& a, const std::string& file_name, std::FILE* out,
                      bool compact);
// Text as it is made, in pieces (memory: a few rows, not the text).
using TextOut = std::function<void(std::string_view)>;
// One row per frame and component: frame,component,bits.
void stats_csv(const BitAllocation& a, const TextOut& out);
std::string stats_csv(const BitAllocation& a);
// The tables of the JSON document by name, row by row: units, frames, groups and pictures as
// they are written (memory: one row), the others from the document. "frame_components" is the
// CSV's default (frame, component, bits); "tree" is the roll-up, one row per node with its
// path. False for a name that is none of stats_table_names().
const std::vector<std::string>& stats_table_names();
bool stats_rows(const BitAllocation& a, std::string_view table,
                const std::function<void(const nlohmann::ordered_json&)>& put);
// One table as CSV: a header row of the columns (nested members as parent.member), then a row
// per row of the table. False for an unknown table.
bool stats_csv_table(const BitAllocation& a, std::string_view table, const TextOut& out);
// One table as aligned text, under its name.
bool stats_text_table(const BitAllocation& a, std::string_view table, const TextOut& out);

// Tables for a terminal.
void stats_text(const BitAllocation& a, const std::string& file_name, const TextOut& out);
std::string stats_text(const BitAllocation& a, const std::string& file_name);

}  // namespace v3c::analyzer
