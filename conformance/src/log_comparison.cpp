#include "v3c/conformance/log_comparison.hpp"

#include <algorithm>

namespace v3c::conformance {
namespace {

std::string without_spaces(std::string_view s) {
  std::string out;
  for (char c : s)
    if (c != ' ' && c != '\t' && c != '\r') out += c;
  return out;
}

}  // namespace

bool is_frame_key(const std::string& key) {
  return key == "IdxOutOrderCntVal" || key == "AtlasFrameIndex";
}

std::vector<LogRecord> parse_log(std::string_view text) {
  std::vector<LogRecord> out;
  std::string frame;
  size_t number = 0;
  while (!text.empty()) {
    const size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++number;
    const std::string compact = without_spaces(line);
    if (compact.empty() || compact.front() == '*') continue;
    LogRecord r;
    r.line = number;
    size_t at = 0;
    while (at <= compact.size()) {
      const size_t comma = std::min(compact.find(',', at), compact.size());
      const std::string field = compact.substr(at, comma - at);
      at = comma + 1;
      if (field.empty()) continue;
      const size_t eq = field.find('=');
      if (eq == std::string::npos) {
        r.fields.emplace_back("", field);
      } else {
        r.fields.emplace_back(field.substr(0, eq), field.substr(eq + 1));
        if (is_frame_key(r.fields.back().first)) frame = r.fields.back().second;
      }
    }
    r.frame = frame;
    out.push_back(std::move(r));
  }
  return out;
}

LogComparison compare_logs(std::string_view expected, std::string_view actual) {
  const std::vector<LogRecord> e = parse_log(expected), a = parse_log(actual);
  LogComparison c;
  c.expected_records = e.size();
  c.actual_records = a.size();
  for (size_t i = 0; i < std::max(e.size(), a.size()); ++i) {
    LogMismatch m;
    if (i >= e.size() || i >= a.size()) {
      const LogRecord& present = i < e.size() ? e[i] : a[i];
      m.frame = present.frame;
      (i < e.size() ? m.expected_line : m.actual_line) = present.line;
      const std::string whole = present.fields.empty() ? "" : present.fields.front().second;
      (i < e.size() ? m.expected : m.actual) = whole;
      m.key = present.fields.empty() ? "" : present.fields.front().first;
      c.first = m;
      return c;
    }
    const LogRecord &x = e[i], &y = a[i];
    m.expected_line = x.line;
    m.actual_line = y.line;
    m.frame = x.frame;
    for (size_t k = 0; k < std::max(x.fields.size(), y.fields.size()); ++k) {
      const auto* fx = k < x.fields.size() ? &x.fields[k] : nullptr;
      const auto* fy = k < y.fields.size() ? &y.fields[k] : nullptr;
      if (fx && fy && *fx == *fy) continue;
      m.key = fx ? fx->first : fy->first;
      m.expected = fx ? fx->second : "";
      m.actual = fy ? (fy->first == m.key ? fy->second : fy->first + "=" + fy->second) : "";
      c.first = m;
      return c;
    }
    ++c.equal_records;
  }
  return c;
}

}  // namespace v3c::conformance
