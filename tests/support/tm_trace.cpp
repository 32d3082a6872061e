#include "support/tm_trace.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <istream>
#include <limits>
#include <system_error>

namespace v3c::test::tm {

namespace {

constexpr std::string_view kBlanks = " \t\r\n";

std::string_view trim(std::string_view s) {
  const size_t b = s.find_first_not_of(kBlanks);
  if (b == std::string_view::npos) return {};
  const size_t e = s.find_last_not_of(kBlanks);
  return s.substr(b, e - b + 1);
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_lower(char c) { return c >= 'a' && c <= 'z'; }

template <class T>
std::optional<T> parse_number(std::string_view s) {
  if (s.empty()) return std::nullopt;
  T v{};
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || p != s.data() + s.size()) return std::nullopt;
  return v;
}

// "[   123-4]": the position in bits and the text after the bracket.
bool split_position(std::string_view line, uint64_t& bits, std::string_view& text) {
  if (line.empty() || line.front() != '[') return false;
  const size_t close = line.find(']');
  if (close == std::string_view::npos) return false;
  const std::string_view inside = trim(line.substr(1, close - 1));
  const size_t dash = inside.find('-');
  if (dash == std::string_view::npos) return false;
  const auto byte = parse_number<uint64_t>(inside.substr(0, dash));
  const auto bit = parse_number<unsigned>(inside.substr(dash + 1));
  if (!byte || !bit || *bit > 7 || *byte > std::numeric_limits<uint64_t>::max() / 8) return false;
  bits = *byte * 8 + *bit;
  text = line.substr(close + 1);
  return true;
}

// "Name ........ = value   u(5)", the name possibly with inner spaces, indented, or followed by
// blanks before the dots.
std::optional<TraceElement> parse_element_text(std::string_view text) {
  std::string_view rest = trim(text);
  size_t cut = rest.find_last_of(kBlanks);
  if (cut == std::string_view::npos) return std::nullopt;
  const std::string_view desc = rest.substr(cut + 1);
  if (!parse_descriptor(desc)) return std::nullopt;
  rest = trim(rest.substr(0, cut));
  cut = rest.find_last_of(kBlanks);
  if (cut == std::string_view::npos) return std::nullopt;
  const auto value = parse_number<int64_t>(rest.substr(cut + 1));
  if (!value) return std::nullopt;
  rest = trim(rest.substr(0, cut));
  if (rest.empty() || rest.back() != '=') return std::nullopt;
  rest = trim(rest.substr(0, rest.size() - 1));
  if (rest.empty() || rest.back() != '.') return std::nullopt;
  while (!rest.empty() && rest.back() == '.') rest.remove_suffix(1);
  rest = trim(rest);
  if (rest.empty()) return std::nullopt;
  TraceElement e;
  e.name = std::string(rest);
  e.value = *value;
  e.desc = std::string(desc);
  return e;
}

bool has_component(std::string_view path, std::string_view name, bool strip_subscripts) {
  size_t start = 0;
  while (start <= path.size()) {
    size_t slash = path.find('/', start);
    if (slash == std::string_view::npos) slash = path.size();
    std::string_view c = path.substr(start, slash - start);
    if (c == name) return true;
    if (strip_subscripts) {
      const size_t b = c.find('[');
      if (b != std::string_view::npos && c.substr(0, b) == name) return true;
    }
    start = slash + 1;
  }
  return false;
}

bool fixed_kind(std::string_view k) { return k == "u" || k == "f"; }

bool descriptors_agree(std::string_view trace, std::string_view ours) {
  const auto t = parse_descriptor(trace);
  const auto o = parse_descriptor(ours);
  if (!t || !o) return false;
  if (fixed_kind(t->kind) && fixed_kind(o->kind)) return t->width && t->width == o->width;
  return t->kind == o->kind && t->width == o->width;
}

}  // namespace

std::string position_string(uint64_t bits) {
  return std::to_string(bits / 8) + "-" + std::to_string(bits % 8);
}

std::optional<Descriptor> parse_descriptor(std::string_view s) {
  const size_t open = s.find('(');
  if (open == 0 || open == std::string_view::npos || s.size() < open + 3 || s.back() != ')')
    return std::nullopt;
  const std::string_view kind = s.substr(0, open);
  if (!std::all_of(kind.begin(), kind.end(), is_lower)) return std::nullopt;
  const std::string_view arg = s.substr(open + 1, s.size() - open - 2);
  Descriptor d;
  d.kind = std::string(kind);
  if (arg != "v") {
    if (!std::all_of(arg.begin(), arg.end(), is_digit)) return std::nullopt;
    d.width = parse_number<unsigned>(arg);
    if (!d.width) return std::nullopt;
  }
  return d;
}

std::string_view TraceElement::innermost() const {
  const size_t slash = scope.rfind('/');
  return slash == std::string::npos ? std::string_view(scope)
                                    : std::string_view(scope).substr(slash + 1);
}

bool TraceElement::within(std::string_view scope_name) const {
  return has_component(scope, scope_name, false);
}

const TraceScope* TraceBlock::find_scope(std::string_view scope_name) const {
  for (const auto& s : scopes)
    if (s.name == scope_name) return &s;
  return nullptr;
}

std::vector<const TraceScope*> TraceBlock::scopes_named(std::string_view scope_name) const {
  std::vector<const TraceScope*> out;
  for (const auto& s : scopes)
    if (s.name == scope_name) out.push_back(&s);
  return out;
}

std::vector<TraceElement> TraceBlock::elements_within(std::string_view scope_name) const {
  std::vector<TraceElement> out;
  for (const auto& e : elements)
    if (e.within(scope_name)) out.push_back(e);
  return out;
}

std::vector<const TraceBlock*> Trace::blocks_named(std::string_view block_name) const {
  std::vector<const TraceBlock*> out;
  for (const auto& b : blocks)
    if (b.name() == block_name) out.push_back(&b);
  return out;
}

Trace parse_trace(std::istream& in, std::string_view source_name) {
  Trace t;
  const std::string src(source_name);
  std::vector<size_t> open;  // indices into the current block's scopes, outermost first
  std::string raw;
  size_t n = 0;
  auto where = [&] { return src + ":" + std::to_string(n); };
  auto close_scope = [&](TraceBlock& b, size_t index, uint64_t pos, bool explicitly) {
    TraceScope& s = b.scopes[index];
    s.close = pos;
    s.end_element = b.elements.size();
    s.closed_explicitly = explicitly;
  };

  while (std::getline(in, raw)) {
    ++n;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    uint64_t pos = 0;
    std::string_view text;
    if (!split_position(line, pos, text)) {
      t.problems.push_back(where() + ": no [byte-bit] position: " + std::string(line));
      continue;
    }
    const std::string_view body = trim(text);

    if (body.size() > 3 && body.substr(body.size() - 3) == "(){") {
      const std::string name(trim(body.substr(0, body.size() - 3)));
      TraceScope s;
      s.name = name;
      s.open = pos;
      s.line = n;
      if (open.empty()) {
        t.blocks.emplace_back();
        s.path = name;
        t.blocks.back().scopes.push_back(std::move(s));
        open.assign(1, 0);
        continue;
      }
      TraceBlock& b = t.blocks.back();
      s.parent = open.back();
      s.path = b.scopes[open.back()].path + "/" + name;
      s.first_element = b.elements.size();
      b.scopes.push_back(std::move(s));
      open.push_back(b.scopes.size() - 1);
      continue;
    }

    if (!body.empty() && body.front() == '}') {
      constexpr std::string_view kTag = "} //~";
      if (body.substr(0, kTag.size()) != kTag) {
        t.problems.push_back(where() + ": unreadable closing line: " + std::string(body));
        continue;
      }
      const std::string_view rest = body.substr(kTag.size());
      const size_t blank = rest.find_first_of(kBlanks);
      const std::string_view name = rest.substr(0, blank);
      const std::string_view note =
          blank == std::string_view::npos ? std::string_view{} : trim(rest.substr(blank));
      if (open.empty()) {
        t.problems.push_back(where() + ": closes " + std::string(name) + " outside any block");
        continue;
      }
      TraceBlock& b = t.blocks.back();
      size_t depth = open.size();
      while (depth > 0 && b.scopes[open[depth - 1]].name != name) --depth;
      if (depth == 0) {
        t.problems.push_back(where() + ": closes " + std::string(name) + ", which is not open");
        continue;
      }
      while (open.size() > depth) {
        const size_t inner = open.back();
        open.pop_back();
        close_scope(b, inner, pos, false);
        t.notes.push_back(where() + ": " + b.scopes[inner].path + " (opened at line " +
                          std::to_string(b.scopes[inner].line) + ") left open, closed by ~" +
                          std::string(name));
      }
      close_scope(b, open.back(), pos, true);
      b.scopes[open.back()].close_note = std::string(note);
      open.pop_back();
      continue;
    }

    if (open.empty()) {
      t.problems.push_back(where() + ": outside any block: " + std::string(body));
      continue;
    }
    TraceBlock& b = t.blocks.back();
    if (auto e = parse_element_text(body)) {
      e->scope = b.scopes[open.back()].path;
      e->scope_index = open.back();
      e->end = pos;
      e->line = n;
      b.elements.push_back(std::move(*e));
    } else {
      TraceComment c;
      c.text = std::string(body);
      c.pos = pos;
      c.scope_index = open.back();
      c.element_index = b.elements.size();
      c.line = n;
      b.comments.push_back(std::move(c));
    }
  }
  if (!open.empty()) {
    TraceBlock& b = t.blocks.back();
    t.problems.push_back(src + ": " + b.name() + " (line " + std::to_string(b.scopes[0].line) +
                         ") is not closed at the end of the file");
    const uint64_t last = b.elements.empty() ? b.scopes[0].open : b.elements.back().end;
    while (!open.empty()) {
      close_scope(b, open.back(), last, false);
      open.pop_back();
    }
  }
  return t;
}

Trace read_trace(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) {
    Trace t;
    t.problems.push_back("cannot open " + p.string());
    return t;
  }
  return parse_trace(in, p.filename().string());
}

// ---------------------------------------------------------------------------------------------

bool RecordedElement::within(std::string_view scope_name) const {
  return has_component(path, scope_name, true);
}

std::string RecordedElement::path_to(std::string_view scope_name) const {
  size_t start = 0;
  while (start <= path.size()) {
    size_t slash = path.find('/', start);
    if (slash == std::string::npos) slash = path.size();
    const std::string_view c = std::string_view(path).substr(start, slash - start);
    if (has_component(c, scope_name, true)) return path.substr(0, slash);
    start = slash + 1;
  }
  return {};
}

void RecordingSink::begin(const Name& scope) {
  path_.push_back(to_string(scope));
  if (path_.size() == 1) groups_.push_back({path_.front(), {}});
}

void RecordingSink::end() {
  if (!path_.empty()) path_.pop_back();
}

void RecordingSink::element(const Element& e) {
  if (path_.empty() && (groups_.empty() || !groups_.back().scope.empty()))
    groups_.push_back({"", {}});
  RecordedElement r;
  r.name = to_string(e.name);
  r.base = e.name.text;
  r.desc = desc_string(e.desc, e.width);
  r.kind = e.desc;
  r.width = e.width;
  r.bit = e.bit;
  r.len = e.len;
  r.raw = e.value;
  r.value = e.signed_value();
  r.inferred = e.inferred;
  if (e.value_name) r.value_name = e.value_name;
  for (size_t i = 0; i < path_.size(); ++i) {
    if (i) r.path += '/';
    r.path += path_[i];
  }
  groups_.back().elements.push_back(std::move(r));
}

std::vector<const RecordedGroup*> RecordingSink::units() const {
  std::vector<const RecordedGroup*> out;
  for (const auto& g : groups_)
    if (g.scope.rfind("units[", 0) == 0) out.push_back(&g);
  return out;
}

const RecordedGroup* RecordingSink::group(std::string_view scope) const {
  for (const auto& g : groups_)
    if (g.scope == scope) return &g;
  return nullptr;
}

std::vector<RecordedElement> coded_elements(std::span<const RecordedElement> elements,
                                            std::span<const std::string_view> split) {
  std::vector<RecordedElement> out;
  out.reserve(elements.size());
  for (const auto& e : elements) {
    if (e.inferred) continue;
    const bool expand = e.len > 1 && e.len <= 64 && (e.kind == Desc::u || e.kind == Desc::f) &&
                        std::find(split.begin(), split.end(), e.base) != split.end();
    if (!expand) {
      out.push_back(e);
      continue;
    }
    for (uint64_t i = 0; i < e.len; ++i) {
      RecordedElement b = e;
      b.bit = e.bit + i;
      b.len = 1;
      b.width = 1;
      b.kind = Desc::f;
      b.desc = desc_string(Desc::f, 1);
      b.raw = (e.raw >> (e.len - 1 - i)) & 1u;
      b.value = static_cast<int64_t>(b.raw);
      b.value_name.clear();
      out.push_back(std::move(b));
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------

std::string describe(const TraceElement& e) {
  return e.name + " = " + std::to_string(e.value) + " " + e.desc + " ending at " +
         position_string(e.end) + " (trace line " + std::to_string(e.line) + ", " + e.scope + ")";
}

std::string describe(const RecordedElement& e) {
  std::string s = e.name + " = " + std::to_string(e.value);
  if (!e.value_name.empty()) s += " (" + e.value_name + ")";
  return s + " " + e.desc + " at bit " + std::to_string(e.bit) + " (" + e.path + ")";
}

Comparison compare_elements(std::span<const TraceElement> trace,
                            std::span<const RecordedElement> ours, const CompareOptions& options) {
  Comparison c;
  size_t total_failures = 0;
  auto fail = [&](const std::string& message) {
    ++total_failures;
    if (c.failures.size() < options.max_failures)
      c.failures.push_back(options.context + ": " + message);
  };

  const size_t n = std::min(trace.size(), ours.size());
  for (size_t i = 0; i < n; ++i) {
    const TraceElement& t = trace[i];
    const RecordedElement& o = ours[i];
    ++c.compared;
    std::vector<std::string> what;
    if (t.value != o.value) what.push_back("value");
    if (!descriptors_agree(t.desc, o.desc)) what.push_back("descriptor");
    if (!options.names.empty()) {
      const NameRule* rule = nullptr;
      for (const auto& r : options.names)
        if (r.trace_name == t.name && r.trace_scope == t.innermost()) {
          rule = &r;
          break;
        }
      if (!rule)
        for (const auto& r : options.names)
          if (r.trace_name == t.name && r.trace_scope == "*") {
            rule = &r;
            break;
          }
      if (!rule) {
        if (options.require_names) {
          std::string key = std::string(t.innermost()) + "/" + t.name;
          if (std::find(c.unmapped.begin(), c.unmapped.end(), key) == c.unmapped.end())
            c.unmapped.push_back(std::move(key));
        }
      } else {
        bool match = false;
        std::string_view alts = rule->ours;
        while (!match) {
          const size_t bar = alts.find('|');
          if (alts.substr(0, bar) == o.base) match = true;
          if (bar == std::string_view::npos) break;
          alts.remove_prefix(bar + 1);
        }
        if (!match) what.push_back("name (expected " + std::string(rule->ours) + ")");
      }
    }
    if (options.origin) {
      const uint64_t origin = options.origin(o);
      if (origin > o.end() || o.end() - origin != t.end)
        what.push_back("end position (ours " +
                       (origin > o.end() ? std::string("before the origin")
                                         : position_string(o.end() - origin)) +
                       ")");
    }
    if (!what.empty()) {
      std::string list;
      for (const auto& w : what) list += (list.empty() ? "" : ", ") + w;
      fail("element " + std::to_string(i) + ": " + list + " differ: trace " + describe(t) +
           " vs ours " + describe(o));
    }
  }
  if (trace.size() != ours.size()) {
    std::string m = "the trace has " + std::to_string(trace.size()) + " elements, ours " +
                    std::to_string(ours.size()) + "; first unmatched: ";
    m += trace.size() > ours.size()
             ? "trace element " + std::to_string(n) + " " + describe(trace[n])
             : "our element " + std::to_string(n) + " " + describe(ours[n]);
    fail(m);
  }
  if (total_failures > c.failures.size())
    c.failures.push_back(options.context + ": (" +
                         std::to_string(total_failures - c.failures.size()) +
                         " more failures not shown)");
  return c;
}

}  // namespace v3c::test::tm
