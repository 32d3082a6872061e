#include "v3c/analyzer/element_select.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "select_where.hpp"
#include "v3c/syntax/sinks/text_sinks.hpp"

namespace v3c::analyzer {
namespace {

constexpr int kSchemaVersion = 2;  // 2: "desc", as parse names it

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Reads a pattern left to right; positions in messages are 1-based.
class PatternParser {
 public:
  explicit PatternParser(std::string_view text) : text_(text) {}

  [[nodiscard]] Status pattern(SelectPattern& out) {
    out.text = std::string(text_);
    out.segments.clear();
    if (text_.empty()) return fail("empty pattern");
    for (;;) {
      SelectSegment s;
      TRY(segment(s));
      out.segments.push_back(std::move(s));
      if (at_end()) break;
      if (peek() != '.') return unexpected("'.' or '['");
      ++pos_;
    }
    // A bare name is that name anywhere.
    if (out.segments.size() == 1 && out.segments[0].kind == SelectSegment::Kind::name) {
      SelectSegment anywhere;
      anywhere.kind = SelectSegment::Kind::any_many;
      out.segments.insert(out.segments.begin(), std::move(anywhere));
    }
    return {};
  }

 private:
  [[nodiscard]] Status segment(SelectSegment& s) {
    if (at_end() || peek() == '.') return fail("empty segment");
    if (peek() == '*') return wildcard(s);
    const size_t start = pos_;
    while (!at_end() && is_name_char(peek())) ++pos_;
    if (pos_ == start) return unexpected("a name, '*' or '**'");
    s.kind = SelectSegment::Kind::name;
    s.name = std::string(text_.substr(start, pos_ - start));
    if (!at_end() && peek() == '*') return fail("'*' must be a whole segment");
    while (!at_end() && peek() == '[') TRY(subscript(s));
    return {};
  }

  [[nodiscard]] Status wildcard(SelectSegment& s) {
    ++pos_;
    s.kind = SelectSegment::Kind::any_one;
    if (!at_end() && peek() == '*') {
      ++pos_;
      s.kind = SelectSegment::Kind::any_many;
    }
    if (!at_end() && peek() != '.')
      return fail(fmt::format("'{}' must be a whole segment",
                              s.kind == SelectSegment::Kind::any_one ? "*" : "**"));
    return {};
  }

  [[nodiscard]] Status subscript(SelectSegment& s) {
    if (s.count == s.sub.size()) return fail("more than 3 subscripts");
    ++pos_;  // '['
    SelectSubscript& sub = s.sub[s.count];
    if (!at_end() && peek() == '*') {
      ++pos_;
      sub.any = true;
    } else {
      TRY(number(sub.value));
    }
    if (at_end() || peek() != ']') return unexpected("']'");
    ++pos_;
    s.subscripted = true;
    s.count++;
    return {};
  }

  [[nodiscard]] Status number(int32_t& value) {
    const size_t start = pos_;
    const bool negative = !at_end() && peek() == '-';
    if (negative) ++pos_;
    if (at_end() || !is_digit(peek())) {
      pos_ = start;
      return unexpected("a number or '*'");
    }
    int64_t v = 0;
    while (!at_end() && is_digit(peek())) {
      v = v * 10 + (peek() - '0');
      if (v > int64_t{std::numeric_limits<int32_t>::max()} + 1) {
        pos_ = start;
        return fail("subscript out of range");
      }
      ++pos_;
    }
    if (negative) v = -v;
    if (v > std::numeric_limits<int32_t>::max()) {
      pos_ = start;
      return fail("subscript out of range");
    }
    value = static_cast<int32_t>(v);
    return {};
  }

  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }

  [[nodiscard]] Status unexpected(std::string_view expected) const {
    if (at_end()) return fail(fmt::format("expected {}, found the end", expected));
    return fail(fmt::format("expected {}, found '{}'", expected, peek()));
  }
  [[nodiscard]] Status fail(std::string_view what) const {
    return Status(Error{fmt::format("{} at position {}", what, pos_ + 1), "", 0});
  }

  std::string_view text_;
  size_t pos_ = 0;
};

}  // namespace

Status parse_select_pattern(std::string_view text, SelectPattern& out) {
  return PatternParser(text).pattern(out);
}

Status parse_select_condition(std::string_view text, SelectCondition& out) {
  const size_t eq = text.find('=');
  if (eq == std::string_view::npos)
    return Status(Error{"expected KEY=VALUE, such as atlas_frame_index=1", "", 0});
  out.key = std::string(text.substr(0, eq));
  out.value = std::string(text.substr(eq + 1));
  if (out.key.empty() || !std::all_of(out.key.begin(), out.key.end(), is_name_char))
    return Status(Error{"KEY must be a fact's name, such as atlas_frame_index", "", 0});
  return {};
}

bool segment_matches(const SelectSegment& s, const Name& n) {
  if (s.kind != SelectSegment::Kind::name) return true;
  if (std::strcmp(s.name.c_str(), n.text) != 0) return false;
  if (!s.subscripted) return true;
  if (s.count != n.count) return false;
  for (uint8_t i = 0; i < s.count; ++i)
    if (!s.sub[i].any && s.sub[i].value != n.sub[i]) return false;
  return true;
}

SelectSink::SelectSink(std::vector<SelectPattern> patterns, MatchWriter& out,
                       std::vector<SelectCondition> conditions, uint64_t max_waiting)
    : patterns_(std::move(patterns)), out_(out) {
  if (!conditions.empty())
    where_ = std::make_unique<detail::WhereFilter>(std::move(conditions), out_, max_waiting);
  for (const SelectPattern& p : patterns_) {
    std::vector<bool> accepting(p.segments.size() + 1, true);
    for (size_t i = p.segments.size(); i-- > 0;)
      accepting[i] = accepting[i + 1] && p.segments[i].kind == SelectSegment::Kind::any_many;
    accepting_.push_back(std::move(accepting));
  }
  frame_start_.push_back(0);
  pattern_matches_.assign(patterns_.size(), 0);
  counted_at_.assign(patterns_.size(), 0);
  for (size_t p = 0; p < patterns_.size(); ++p) add_state({static_cast<uint32_t>(p), 0});
}

SelectSink::~SelectSink() = default;

uint64_t SelectSink::matches() const { return where_ ? where_->passed() : matches_; }

bool SelectSink::conditions_overflowed() const { return where_ && where_->overflowed(); }

void SelectSink::add_state(State s) {
  const auto& segments = patterns_[s.pattern].segments;
  // A fully matched pattern is of no use to a scope: only an element can end a path.
  while (s.index < segments.size()) {
    bool present = false;
    for (size_t i = frame_start_.back(); i < states_.size() && !present; ++i)
      present = states_[i].pattern == s.pattern && states_[i].index == s.index;
    if (!present) states_.push_back(s);
    if (segments[s.index].kind != SelectSegment::Kind::any_many) return;
    s.index++;
  }
}

SelectSink::State SelectSink::advance(State s) const {
  if (segment(s).kind != SelectSegment::Kind::any_many) s.index++;
  return s;
}

void SelectSink::begin(const Name& n) {
  if (dead_depth_ > 0) {
    dead_depth_++;
    return;
  }
  const size_t from = frame_start_.back(), to = states_.size();
  frame_start_.push_back(to);
  for (size_t i = from; i < to; ++i) {
    const State s = states_[i];
    if (segment_matches(segment(s), n)) add_state(advance(s));
  }
  if (states_.size() == to) {
    frame_start_.pop_back();
    dead_depth_++;
    return;
  }
  scopes_.push_back(n);
  if (where_) where_->open_scope();
}

void SelectSink::end() {
  if (dead_depth_ > 0) {
    dead_depth_--;
    return;
  }
  if (scopes_.empty()) return;
  states_.resize(frame_start_.back());
  frame_start_.pop_back();
  scopes_.pop_back();
  if (where_) where_->close_scope();
}

bool SelectSink::matches_here(const Name& name) {
  bool matched = false;
  ++elements_;
  for (size_t i = frame_start_.back(); i < states_.size(); ++i) {
    const State& s = states_[i];
    if (!segment_matches(segment(s), name)) continue;
    const State next = advance(s);
    if (!accepting_[next.pattern][next.index]) continue;
    if (counted_at_[next.pattern] != elements_) {  // once per pattern and element
      counted_at_[next.pattern] = elements_;
      pattern_matches_[next.pattern]++;
    }
    matched = true;
  }
  return matched;
}

void SelectSink::element(const Element& e) {
  if (dead_depth_ == 0 && matches_here(e.name)) write_match(e);
}

void SelectSink::attribute(std::string_view key, uint64_t value) {
  fact(key, std::to_string(value), false);
}

void SelectSink::attribute(std::string_view key, std::string_view value) { fact(key, value, true); }

namespace {
void append_name(std::string& out, const Name& n) {
  if (!out.empty()) out += '.';
  out += n.text;
  for (uint8_t i = 0; i < n.count; ++i) fmt::format_to(std::back_inserter(out), "[{}]", n.sub[i]);
}
}  // namespace

void SelectSink::fact(std::string_view key, std::string_view value, bool text) {
  if (dead_depth_ > 0) return;
  if (where_) where_->fact(key, value);
  const std::string name(key);
  if (!matches_here(Name(name.c_str()))) return;
  path_.clear();
  for (const Name& n : scopes_) append_name(path_, n);
  append_name(path_, Name(name.c_str()));
  matches_++;
  if (where_)
    where_->fact_match(path_, value, text);
  else
    out_.fact(path_, value, text);
}

void SelectSink::write_match(const Element& e) {
  path_.clear();
  for (const Name& n : scopes_) append_name(path_, n);
  append_name(path_, e.name);
  matches_++;
  if (where_)
    where_->match(path_, e);
  else
    out_.match(path_, e);
}

namespace {

using Buffer = fmt::memory_buffer;

void append_value(Buffer& b, const Element& e) {
  if (e.is_signed) {
    fmt::format_to(std::back_inserter(b), "{}", e.signed_value());
  } else {
    fmt::format_to(std::back_inserter(b), "{}", e.value);
  }
}

void append_json_string(Buffer& b, std::string_view s) {
  auto it = std::back_inserter(b);
  *it++ = '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      *it++ = '\\';
      *it++ = c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      fmt::format_to(it, "\\u{:04x}", static_cast<unsigned>(c));
    } else {
      *it++ = c;
    }
  }
  *it++ = '"';
}

// {"path":...,"value":...,"name":...,"desc":"u(5)","bit":...,"len":...}
void append_match_json(Buffer& b, std::string_view path, const Element& e) {
  auto it = std::back_inserter(b);
  fmt::format_to(it, "{{\"path\":");
  append_json_string(b, path);
  fmt::format_to(it, ",\"value\":");
  append_value(b, e);
  if (e.value_name) {
    fmt::format_to(it, ",\"name\":");
    append_json_string(b, e.value_name);
  }
  fmt::format_to(it, ",\"desc\":\"{}\",\"bit\":{},\"len\":{}}}", desc_string(e.desc, e.width),
                 e.bit, e.len);
}

// {"path":...,"value":123 or "text","fact":true}
void append_fact_json(Buffer& b, std::string_view path, std::string_view value, bool text) {
  auto it = std::back_inserter(b);
  fmt::format_to(it, "{{\"path\":");
  append_json_string(b, path);
  fmt::format_to(it, ",\"value\":");
  if (text)
    append_json_string(b, value);
  else
    fmt::format_to(it, "{}", value);
  fmt::format_to(it, ",\"fact\":true}}");
}

class TextMatchWriter final : public MatchWriter {
 public:
  TextMatchWriter(std::FILE* out, bool values_only) : out_(out), values_only_(values_only) {}
  void match(std::string_view path, const Element& e) override {
    Buffer& b = out_.buf();
    auto it = std::back_inserter(b);
    if (!values_only_) fmt::format_to(it, "{} = ", path);
    append_value(b, e);
    if (!values_only_) {
      if (e.desc == Desc::bytes) fmt::format_to(it, " bytes");
      if (e.value_name) fmt::format_to(it, " ({})", e.value_name);
    }
    b.push_back('\n');
    out_.maybe_flush();
  }
  void fact(std::string_view path, std::string_view value, bool) override {
    Buffer& b = out_.buf();
    if (!values_only_) fmt::format_to(std::back_inserter(b), "{} = ", path);
    fmt::format_to(std::back_inserter(b), "{}\n", value);
    out_.maybe_flush();
  }
  void finish() override { out_.flush(); }

 private:
  BufferedOutput out_;
  bool values_only_;
};

class JsonMatchWriter final : public MatchWriter {
 public:
  explicit JsonMatchWriter(std::FILE* out) : out_(out) {}
  void begin() override {
    fmt::format_to(std::back_inserter(out_.buf()), "{{\"schema_version\":{},\"matches\":[",
                   kSchemaVersion);
  }
  void match(std::string_view path, const Element& e) override {
    Buffer& b = out_.buf();
    fmt::format_to(std::back_inserter(b), "{}\n", first_ ? "" : ",");
    first_ = false;
    append_match_json(b, path, e);
    out_.maybe_flush();
  }
  void fact(std::string_view path, std::string_view value, bool text) override {
    Buffer& b = out_.buf();
    fmt::format_to(std::back_inserter(b), "{}\n", first_ ? "" : ",");
    first_ = false;
    append_fact_json(b, path, value, text);
    out_.maybe_flush();
  }
  void finish() override {
    fmt::format_to(std::back_inserter(out_.buf()), "{}]}}\n", first_ ? "" : "\n");
    out_.flush();
  }

 private:
  BufferedOutput out_;
  bool first_ = true;
};

class NdjsonMatchWriter final : public MatchWriter {
 public:
  explicit NdjsonMatchWriter(std::FILE* out) : out_(out) {}
  void match(std::string_view path, const Element& e) override {
    append_match_json(out_.buf(), path, e);
    out_.buf().push_back('\n');
    out_.maybe_flush();
  }
  void fact(std::string_view path, std::string_view value, bool text) override {
    append_fact_json(out_.buf(), path, value, text);
    out_.buf().push_back('\n');
    out_.maybe_flush();
  }
  void finish() override { out_.flush(); }

 private:
  BufferedOutput out_;
};

}  // namespace

std::unique_ptr<MatchWriter> make_text_match_writer(std::FILE* out, bool values_only) {
  return std::make_unique<TextMatchWriter>(out, values_only);
}
std::unique_ptr<MatchWriter> make_json_match_writer(std::FILE* out) {
  return std::make_unique<JsonMatchWriter>(out);
}
std::unique_ptr<MatchWriter> make_ndjson_match_writer(std::FILE* out) {
  return std::make_unique<NdjsonMatchWriter>(out);
}

}  // namespace v3c::analyzer
