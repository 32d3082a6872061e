#include "v3c/analyzer/stream_diff.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <deque>
#include <memory>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c::analyzer {

const char* to_string(Side s) { return s == Side::a ? "a" : "b"; }

const char* to_string(DiffEvent::Kind k) {
  switch (k) {
    case DiffEvent::Kind::element:
      return "element";
    case DiffEvent::Kind::structure:
      return "structure";
    case DiffEvent::Kind::structure_end:
      return "structure_end";
    case DiffEvent::Kind::unit_end:
      return "unit_end";
  }
  return "?";
}

const char* to_string(Difference::Kind k) {
  switch (k) {
    case Difference::Kind::value:
      return "value";
    case Difference::Kind::structure:
      return "structure";
    case Difference::Kind::only_in_a:
      return "only_in_a";
    case Difference::Kind::only_in_b:
      return "only_in_b";
    case Difference::Kind::moved:
      return "moved";
  }
  return "?";
}

namespace {

constexpr const char* kHeaderType = "sample_stream_v3c_header";

// One copy of each name and value name, shared by both streams: names compare by pointer, and
// outlive the events that carried them.
class Interner {
 public:
  const std::string* get(const char* text) {
    if (!text) return nullptr;
    auto [it, fresh] = by_pointer_.try_emplace(text, nullptr);
    if (fresh || *it->second != text) it->second = &*names_.emplace(text).first;
    return it->second;
  }

 private:
  std::unordered_set<std::string> names_;
  std::unordered_map<const char*, const std::string*> by_pointer_;  // names are mostly literals
};

// A scope or an element of one unit, as the comparison needs it.
struct Event {
  enum class Kind : uint8_t { begin, end, element };
  Kind kind = Kind::element;
  Desc desc = Desc::u;
  uint8_t width = 0;
  uint8_t sub_count = 0;
  bool is_signed = false;
  bool bytes_in_file = false;  // b(8): the payload is in the file, else in the unit's copy
  std::array<int32_t, 3> sub{};
  const std::string* text = nullptr;
  const std::string* value_name = nullptr;
  uint64_t bit = 0;  // scopes: the position of the next element
  uint64_t len = 0;
  uint64_t value = 0;
  uint64_t bytes_offset = 0;
};

bool same_name(const Event& x, const Event& y) {
  return x.kind == y.kind && x.text == y.text && x.sub_count == y.sub_count && x.sub == y.sub;
}

std::string name_string(const Event& e) {
  std::string s = e.text ? *e.text : std::string();
  for (uint8_t i = 0; i < e.sub_count; ++i) s += fmt::format("[{}]", e.sub[i]);
  return s;
}

// Collects the events of one unit (or of the sample stream header).
class UnitRecorder final : public Sink {
 public:
  UnitRecorder(std::span<const uint8_t> file, Interner& names) : file_(file), names_(names) {}

  void clear() {
    events_.clear();
    copies_.clear();
    pending_.clear();
    bits_ = 0;
    end_bit_ = 0;
    type_.clear();
  }

  void begin(const Name& n) override { add_scope(Event::Kind::begin, &n); }
  void end() override { add_scope(Event::Kind::end, nullptr); }

  void element(const Element& e) override {
    Event ev;
    ev.kind = Event::Kind::element;
    set_name(ev, e.name);
    ev.desc = e.desc;
    ev.width = e.width;
    ev.is_signed = e.is_signed;
    ev.value_name = names_.get(e.value_name);
    ev.bit = e.bit;
    ev.len = e.len;
    ev.value = e.value;
    if (e.desc == Desc::bytes) keep_bytes(ev, e.bytes);
    for (const size_t i : pending_) events_[i].bit = e.bit;
    pending_.clear();
    bits_ += e.len;
    end_bit_ = std::max(end_bit_, e.bit + e.len);
    if (type_.empty() && std::strcmp(e.name.text, "vuh_unit_type") == 0)
      type_ = e.value_name ? e.value_name : fmt::format("vuh_unit_type {}", e.value);
    events_.push_back(ev);
  }

  // Scopes after the last element are placed at the end of the unit.
  void finish() {
    for (const size_t i : pending_) events_[i].bit = end_bit_;
    pending_.clear();
  }

  const std::vector<Event>& events() const { return events_; }
  uint64_t bits() const { return bits_; }
  uint64_t end_bit() const { return end_bit_; }
  const std::string& type() const { return type_; }
  std::span<const uint8_t> bytes_of(const Event& e) const {
    const auto n = static_cast<size_t>(e.len / 8);
    const auto offset = static_cast<size_t>(e.bytes_offset);
    return e.bytes_in_file ? file_.subspan(offset, n) : std::span(copies_).subspan(offset, n);
  }

 private:
  void add_scope(Event::Kind kind, const Name* n) {
    Event ev;
    ev.kind = kind;
    if (n) set_name(ev, *n);
    ev.bit = end_bit_;
    pending_.push_back(events_.size());
    events_.push_back(ev);
  }
  void set_name(Event& ev, const Name& n) {
    ev.text = names_.get(n.text);
    ev.sub_count = n.count;
    ev.sub = n.sub;
  }
  // Payloads read in place stay in the file; those of a nested buffer (an RBSP) are copied,
  // since that buffer may move while the unit is read.
  void keep_bytes(Event& ev, std::span<const uint8_t> bytes) {
    const std::less<const uint8_t*> before;
    const uint8_t* begin = file_.data();
    const uint8_t* end = begin + file_.size();
    if (bytes.empty() ||
        (!before(bytes.data(), begin) && !before(end, bytes.data() + bytes.size()))) {
      ev.bytes_in_file = true;
      ev.bytes_offset = bytes.empty() ? 0 : static_cast<uint64_t>(bytes.data() - begin);
      return;
    }
    ev.bytes_offset = copies_.size();
    copies_.insert(copies_.end(), bytes.begin(), bytes.end());
  }

  std::span<const uint8_t> file_;
  Interner& names_;
  std::vector<Event> events_;
  std::vector<uint8_t> copies_;
  std::vector<size_t> pending_;  // scopes waiting for the position of the next element
  uint64_t bits_ = 0;
  uint64_t end_bit_ = 0;
  std::string type_;
};

// One stream: its parser, the events of its current unit, its bit statistics.
class StreamSide {
 public:
  StreamSide(std::span<const uint8_t> file, Interner& names, const Limits& limits)
      : recorder_(file, names),
        sinks_({&recorder_, &stats_}),
        parser_(file, ParseOptions{.depth = Depth::full, .limits = limits, .video_headers = true},
                &sinks_) {}

  [[nodiscard]] Status read_header() {
    recorder_.clear();
    Status st = parser_.read_header();
    recorder_.finish();
    return st;
  }
  // Reads the next unit; false at the end of the stream. `failure` is a framing failure or a
  // failure inside the unit. units() counts the units the framing delimits: one whose framing
  // failed (cut by the end of the file) is no unit of the stream.
  bool next(Status& failure) {
    recorder_.clear();
    if (!parser_.next(unit_, failure)) return false;
    if (failure.ok()) {
      failure = unit_.payload_status;
      ++units_;
    }
    recorder_.finish();
    return true;
  }

  const UnitRecorder& recorder() const { return recorder_; }
  const V3cUnitHeader& header() const { return unit_.unit.header; }
  const StatsSink& stats() const { return stats_; }
  uint64_t position() const { return parser_.position(); }
  uint64_t units() const { return units_; }

 private:
  UnitRecorder recorder_;
  StatsSink stats_;
  MultiSink sinks_;
  StreamParser parser_;
  SampleStreamV3cUnit unit_;
  uint64_t units_ = 0;
};

// The path of the structures open at an event, from the scope events on the stack.
std::string scope_path(const std::vector<const Event*>& stack) {
  std::string s;
  for (const Event* e : stack) {
    if (!s.empty()) s += '.';
    s += name_string(*e);
  }
  return s;
}

std::string joined(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}

DiffEvent element_event(const Event& e, const std::string& path) {
  DiffEvent d;
  d.kind = DiffEvent::Kind::element;
  d.path = path;
  d.bit = e.bit;
  d.desc = desc_string(e.desc, e.width);
  d.len = e.len;
  d.value = e.value;
  d.is_signed = e.is_signed;
  if (e.value_name) d.value_name = *e.value_name;
  return d;
}

// What one stream holds at event `i` where the paths part.
DiffEvent event_at(const UnitRecorder& r, size_t i, const std::vector<const Event*>& stack) {
  const std::string parent = scope_path(stack);
  if (i >= r.events().size()) {
    DiffEvent d;
    d.kind = DiffEvent::Kind::unit_end;
    d.path = r.events().empty() ? std::string("the stream") : name_string(r.events().front());
    d.bit = r.end_bit();
    return d;
  }
  const Event& e = r.events()[i];
  if (e.kind == Event::Kind::element) return element_event(e, joined(parent, name_string(e)));
  DiffEvent d;
  d.kind =
      e.kind == Event::Kind::begin ? DiffEvent::Kind::structure : DiffEvent::Kind::structure_end;
  d.path = e.kind == Event::Kind::begin ? joined(parent, name_string(e)) : parent;
  d.bit = e.bit;
  return d;
}

std::optional<uint64_t> first_mismatch(std::span<const uint8_t> x, std::span<const uint8_t> y) {
  const auto [px, py] = std::mismatch(x.begin(), x.end(), y.begin(), y.end());
  if (px == x.end() && py == y.end()) return std::nullopt;
  return static_cast<uint64_t>(px - x.begin());
}

// Compares two elements of the same path; the first differing payload byte goes to `byte`.
bool same_element(const UnitRecorder& ra, const Event& x, const UnitRecorder& rb, const Event& y,
                  std::optional<uint64_t>& byte) {
  if (x.desc != y.desc || x.width != y.width || x.len != y.len || x.value != y.value ||
      x.is_signed != y.is_signed)
    return false;
  if (x.desc != Desc::bytes) return true;
  byte = first_mismatch(ra.bytes_of(x), rb.bytes_of(y));
  return !byte;
}

// The differences inside one unit present in both streams: the first one, and how many.
// Where a comparison that parted at `from` (with `depth` scopes open) picks up again: the
// begin event of nal_units[k] at depth `at_depth`, none when its parent closes first.
std::optional<size_t> next_nal_unit(const std::vector<Event>& events, size_t from, size_t depth,
                                    size_t at_depth, int32_t k) {
  for (size_t j = from; j < events.size(); ++j) {
    const Event& e = events[j];
    if (e.kind == Event::Kind::begin) {
      if (depth == at_depth && e.text && *e.text == "nal_units" && e.sub_count == 1 &&
          e.sub[0] == k)
        return j;
      ++depth;
    } else if (e.kind == Event::Kind::end) {
      if (depth == 0 || --depth < at_depth) return std::nullopt;
    }
  }
  return std::nullopt;
}

std::optional<Difference> compare_unit(const UnitRecorder& ra, const UnitRecorder& rb) {
  std::optional<Difference> first;
  uint64_t count = 0;
  std::vector<const Event*> stack;
  const auto& ea = ra.events();
  const auto& eb = rb.events();
  size_t i = 0, k = 0;  // in A's events, in B's
  while (true) {
    for (; i < ea.size() && k < eb.size(); ++i, ++k) {
      const Event& x = ea[i];
      const Event& y = eb[k];
      // The unit's own scope (units[n]) is the same whatever its index in each stream.
      const bool unit_scope =
          i == 0 && x.kind == Event::Kind::begin && x.kind == y.kind && x.text == y.text;
      if (!unit_scope && !same_name(x, y)) break;
      if (x.kind == Event::Kind::begin) {
        stack.push_back(&x);
      } else if (x.kind == Event::Kind::end) {
        if (!stack.empty()) stack.pop_back();
      } else {
        std::optional<uint64_t> byte;
        if (same_element(ra, x, rb, y, byte)) continue;
        ++count;
        if (first) continue;
        const std::string path = joined(scope_path(stack), name_string(x));
        first = Difference{};
        first->kind = Difference::Kind::value;
        first->path = path;
        first->a = element_event(x, path);
        first->b = element_event(y, path);
        first->first_differing_byte = x.len == y.len ? byte : std::nullopt;
      }
    }
    if (i >= ea.size() && k >= eb.size()) break;
    // The paths part: once, named; then again from the next NAL unit of both, where the
    // parting is inside one.
    ++count;
    if (!first || !first->divergence) {
      Difference::Divergence at{event_at(ra, i, stack), event_at(rb, k, stack)};
      if (!first) {
        first = Difference{};
        first->kind = Difference::Kind::structure;
        first->path = i < ea.size() ? at.a.path : at.b.path;
        first->a = at.a;
        first->b = at.b;
      }
      first->divergence = std::move(at);
    }
    size_t nal = stack.size();
    while (nal > 0 && !(stack[nal - 1]->text && *stack[nal - 1]->text == "nal_units" &&
                        stack[nal - 1]->sub_count == 1))
      --nal;
    if (nal == 0) break;
    const size_t depth = nal - 1;
    const int32_t next = stack[depth]->sub[0] + 1;
    const auto ra_next = next_nal_unit(ea, i, stack.size(), depth, next);
    const auto rb_next = next_nal_unit(eb, k, stack.size(), depth, next);
    if (!ra_next || !rb_next) break;
    stack.resize(depth);
    i = *ra_next;
    k = *rb_next;
  }
  if (first) first->differing_elements = count;
  return first;
}

// A unit that only one stream has: one difference, at its first event.
Difference only_in(Side side, const UnitRecorder& r) {
  Difference d;
  d.kind = side == Side::a ? Difference::Kind::only_in_a : Difference::Kind::only_in_b;
  DiffEvent e = event_at(r, 0, {});
  d.path = e.path;
  (side == Side::a ? d.a : d.b) = std::move(e);
  d.differing_elements = 1;
  return d;
}

class Comparison {
 public:
  Comparison(const DiffOptions& options, DiffResult& result) : options_(options), r_(result) {}

  void header(const StreamSide& a, const StreamSide& b) {
    if (auto d = compare_unit(a.recorder(), b.recorder()))
      add(std::move(*d), std::nullopt, kHeaderType);
  }
  // A's unit `index` against B's unit `index_b`.
  void unit(uint64_t index, uint64_t index_b, const UnitRecorder& a, const UnitRecorder& b) {
    ++r_.units_compared;
    count_bits(&a, &b);
    // Out of order: B has it before a unit that pairs with an earlier one of A. (Units after one
    // that only one stream has are shifted, not moved.)
    const bool reordered = last_b_ && index_b < *last_b_;
    last_b_ = std::max(last_b_.value_or(0), index_b);
    if (auto d = compare_unit(a, b)) {
      if (index_b != index) d->unit_b = index_b;
      add(std::move(*d), index, type_of(a));
    } else if (reordered) {
      Difference moved;
      moved.kind = Difference::Kind::moved;
      moved.unit_b = index_b;
      moved.a = event_at(a, 0, {});
      moved.b = event_at(b, 0, {});
      moved.path = moved.a->path;
      moved.differing_elements = 1;
      add(std::move(moved), index, type_of(a));
    }
  }
  void only(Side side, uint64_t index, const UnitRecorder& r) {
    count_bits(side == Side::a ? &r : nullptr, side == Side::b ? &r : nullptr);
    add(only_in(side, r), index, type_of(r));
  }
  void failure(Side side, const Status& st) {
    if (!st.ok()) r_.failures.push_back({side, st.error()});
  }

 private:
  static std::string type_of(const UnitRecorder& r) {
    return r.type().empty() ? "unknown" : r.type();
  }
  void count_bits(const UnitRecorder* a, const UnitRecorder* b) {
    if (a) r_.by_unit_type[type_of(*a)].a += a->bits();
    if (b) r_.by_unit_type[type_of(*b)].b += b->bits();
  }
  void add(Difference d, std::optional<uint64_t> unit, const std::string& type) {
    d.unit = unit;
    d.type = type;
    if (unit) ++r_.differing_units;
    r_.differing_elements += d.differing_elements;
    if (!r_.first_difference) r_.first_difference = d;
    if (options_.max_differences == 0 || r_.differences.size() < options_.max_differences)
      r_.differences.push_back(std::move(d));
  }

  const DiffOptions& options_;
  DiffResult& r_;
  std::optional<uint64_t> last_b_;  // the latest of B's units paired so far
};

void count_structures(const StreamSide& a, const StreamSide& b, DiffResult& r) {
  for (const auto& [key, entry] : a.stats().structures()) r.by_structure[key].a = entry.bits;
  for (const auto& [key, entry] : b.stats().structures()) r.by_structure[key].b = entry.bits;
  r.bits = {a.stats().total_bits(), b.stats().total_bits()};
  r.units_a = a.units();
  r.units_b = b.units();
}

Status first_failure(const DiffResult& r) {
  if (r.failures.empty()) return {};
  const ParseFailure& f = r.failures.front();
  Error e = f.error;
  e.message =
      fmt::format("stream {} cannot be parsed: {}", f.side == Side::a ? 'A' : 'B', e.message);
  return Status(std::move(e));
}

// The units a stream's framing delimits, counted at the depth of unit headers (fast).
uint64_t framed_units(std::span<const uint8_t> file, const Limits& limits) {
  StreamParser parser(file, ParseOptions{Depth::units, limits});
  if (!parser.read_header().ok()) return 0;
  SampleStreamV3cUnit unit;
  Status framing;
  uint64_t n = 0;
  while (parser.next(unit, framing) && framing.ok()) ++n;
  return n;
}

// What pairs units: their type, atlas, attribute, map and auxiliary flag (then their order).
using UnitKey = std::tuple<uint8_t, uint32_t, uint32_t, uint32_t, bool>;
UnitKey key_of(const V3cUnitHeader& h) {
  return {h.vuh_unit_type, h.vuh_atlas_id, h.vuh_attribute_index, h.vuh_map_index,
          h.vuh_auxiliary_video_flag};
}

// B's units read ahead of A's, waiting for the unit of A they pair with.
struct PendingUnit {
  UnitKey key;
  uint64_t index = 0;
  std::unique_ptr<UnitRecorder> recorder;
};
// How far B is read ahead for A's unit before it is taken as A's only.
constexpr size_t kMaxReadAhead = 64;

// Reads the next unit of a stream that has not ended; false when it has.
bool advance(StreamSide& s, bool& ended, Status& failure) {
  if (ended) return false;
  ended = !s.next(failure);
  return !ended;
}

}  // namespace

Status diff_streams(std::span<const uint8_t> a, std::span<const uint8_t> b,
                    const DiffOptions& options, DiffResult& result) {
  result = {};
  Interner names;
  StreamSide sa(a, names, options.limits);
  StreamSide sb(b, names, options.limits);
  Comparison cmp(options, result);

  const Status ha = sa.read_header();
  const Status hb = sb.read_header();
  cmp.header(sa, sb);
  cmp.failure(Side::a, ha);
  cmp.failure(Side::b, hb);

  const bool headers_read = result.complete();
  bool ended_a = !headers_read;
  bool ended_b = !headers_read;
  // Each unit of A pairs with B's next unit of its key: B is read ahead (at most kMaxReadAhead
  // units) past units of other keys, which wait for A's.
  std::deque<PendingUnit> pending;
  uint64_t index_b = 0;
  for (uint64_t index = 0; result.complete(); ++index) {
    Status fa;
    if (!advance(sa, ended_a, fa)) {
      cmp.failure(Side::a, fa);
      break;
    }
    const UnitKey key = key_of(sa.header());
    size_t match = 0;  // in `pending` (a position: pushing invalidates iterators)
    while (match < pending.size() && pending[match].key != key) ++match;
    while (match == pending.size() && result.complete() && pending.size() < kMaxReadAhead) {
      Status fb;
      if (!advance(sb, ended_b, fb)) {
        cmp.failure(Side::b, fb);
        break;
      }
      pending.push_back(
          {key_of(sb.header()), index_b++, std::make_unique<UnitRecorder>(sb.recorder())});
      cmp.failure(Side::b, fb);
      // A unit that fails (its header maybe unread) ends the comparison: compared as it is.
      if (fb.ok() && pending.back().key != key) ++match;
    }
    if (match < pending.size()) {
      cmp.unit(index, pending[match].index, sa.recorder(), *pending[match].recorder);
      pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(match));
    } else {
      cmp.only(Side::a, index, sa.recorder());
    }
    cmp.failure(Side::a, fa);
    if (options.consumed) options.consumed(sa.position(), sb.position());
  }
  // B's units no unit of A paired with, in B's order.
  for (const PendingUnit& p : pending) cmp.only(Side::b, p.index, *p.recorder);
  for (Status fb; result.complete() && advance(sb, ended_b, fb); fb = {}) {
    cmp.only(Side::b, index_b++, sb.recorder());
    cmp.failure(Side::b, fb);
    if (options.consumed) options.consumed(sa.position(), sb.position());
  }
  count_structures(sa, sb, result);
  // A failure ends the comparison; each stream's own unit count still covers all of it.
  if (!result.complete()) {
    result.units_a = framed_units(a, options.limits);
    result.units_b = framed_units(b, options.limits);
  }
  return first_failure(result);
}

std::vector<std::pair<std::string, BitPair>> differing_rows(
    const std::map<std::string, BitPair>& table) {
  std::vector<std::pair<std::string, BitPair>> rows;
  for (const auto& [key, bits] : table)
    if (bits.a != bits.b) rows.emplace_back(key, bits);
  std::stable_sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) {
    const auto dx = x.second.delta() < 0 ? -x.second.delta() : x.second.delta();
    const auto dy = y.second.delta() < 0 ? -y.second.delta() : y.second.delta();
    return dx > dy;
  });
  return rows;
}

}  // namespace v3c::analyzer
