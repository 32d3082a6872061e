// The stats tables as CSV and aligned text, from their rows (stats_rows).
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "v3c/analyzer/stats_output.hpp"

namespace v3c::analyzer {
namespace {

using Json = nlohmann::ordered_json;
using Cells = std::vector<std::pair<std::string, const Json*>>;

// A row's scalar members by column: a nested object's members as parent.member.
void flatten(const Json& value, const std::string& prefix, Cells& out) {
  for (const auto& [key, member] : value.items()) {
    const std::string column = prefix.empty() ? key : prefix + "." + key;
    if (member.is_object() && !member.empty()) {
      flatten(member, column, out);
    } else {
      out.emplace_back(column, &member);
    }
  }
}

std::string cell(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (const char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Writes rows through `line`, the columns of the first row fixing the header: a later row's
// member missing from it is an empty field.
template <class Line>
bool table_lines(const BitAllocation& a, std::string_view table, Line line) {
  std::vector<std::string> columns;
  return stats_rows(a, table, [&](const Json& row) {
    Cells cells;
    flatten(row, "", cells);
    if (columns.empty()) {
      for (const auto& c : cells) columns.push_back(c.first);
      line(columns, true);
    }
    std::vector<std::string> values(columns.size());
    for (size_t k = 0; k < cells.size(); ++k) {
      const auto& [column, v] = cells[k];
      // The rows of a table mostly have the first row's members in its order.
      if (k < columns.size() && columns[k] == column) {
        values[k] = cell(*v);
        continue;
      }
      const auto at = std::find(columns.begin(), columns.end(), column);
      if (at != columns.end()) values[static_cast<size_t>(at - columns.begin())] = cell(*v);
    }
    line(values, false);
  });
}

}  // namespace

bool stats_csv_table(const BitAllocation& a, std::string_view table, const TextOut& out) {
  std::string text;
  const bool known = table_lines(a, table, [&](const std::vector<std::string>& fields, bool) {
    for (size_t i = 0; i < fields.size(); ++i) {
      if (i) text += ',';
      text += csv_field(fields[i]);
    }
    text += "\n";
    if (text.size() > (size_t{1} << 16)) {
      out(text);
      text.clear();
    }
  });
  out(text);
  return known;
}

bool stats_text_table(const BitAllocation& a, std::string_view table, const TextOut& out) {
  std::string text = fmt::format("{}\n", table);
  std::vector<size_t> widths;
  const bool known =
      table_lines(a, table, [&](const std::vector<std::string>& fields, bool header) {
        if (header) {
          // A column is as wide as its name, and at least 8.
          for (const std::string& f : fields) widths.push_back(std::max<size_t>(f.size(), 8));
        }
        for (size_t i = 0; i < fields.size(); ++i)
          text += fmt::format("{}{:>{}}", i ? " " : "  ", fields[i], widths[i]);
        text += "\n";
        if (text.size() > (size_t{1} << 16)) {
          out(text);
          text.clear();
        }
      });
  if (widths.empty()) text += "  (empty)\n";
  out(text);
  return known;
}

}  // namespace v3c::analyzer
