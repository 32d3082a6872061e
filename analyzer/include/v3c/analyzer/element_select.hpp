// Element selection (`v3c parse --select PATH`): path patterns over the parse events, a sink
// that passes on the elements whose path matches, and writers for the matches.
//
// A pattern is segments joined by '.', matched against the scope names of an element followed
// by the element's own name:
//   name          that name, with any subscripts (vps_frame_width matches vps_frame_width[0])
//   name[1][*]    that name with exactly these subscripts; [*] is any one subscript
//   *             any one segment
//   **            any number of segments, none included
// The whole path must match: units[*].v3c_unit_header.vuh_unit_type, **.nal_unit_type. A pattern
// of one name alone is that name anywhere: ath_type is **.ath_type. The facts the parser states
// of a scope (a unit's or NAL unit's offset and size, a video unit's codec, a submesh layer's
// submesh_id, an atlas tile layer's atlas_frame_index, ...) are selected by name as elements are:
// units[2].size, **.atlas_frame_index.
//
// A condition KEY=VALUE (--where) keeps only the matches inside a scope whose fact KEY is VALUE,
// the nearest scope with that fact deciding (atlas_frame_index=1: the elements of the atlas tile
// layers of frame 1, their headers included); a match inside no scope with the fact is dropped.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "v3c/syntax/sink.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::analyzer {

struct SelectSubscript {
  bool any = false;  // [*]
  int32_t value = 0;
};

struct SelectSegment {
  enum class Kind : uint8_t { name, any_one, any_many };
  Kind kind = Kind::name;
  std::string name;
  // Written with subscripts: the element's or scope's subscripts must then match them exactly.
  bool subscripted = false;
  std::array<SelectSubscript, 3> sub{};
  uint8_t count = 0;
};

struct SelectPattern {
  std::string text;
  std::vector<SelectSegment> segments;
};

struct SelectCondition {
  std::string key;    // a fact's name: atlas_frame_index, submesh_id, offset, ...
  std::string value;  // its value as the output prints it: 1, I, V3C_AD, ...
};
// "KEY=VALUE"; fails naming what is missing.
[[nodiscard]] Status parse_select_condition(std::string_view text, SelectCondition& out);

namespace detail {
class WhereFilter;
}

// Parses `text` into `out`. A malformed pattern fails with a message naming the 1-based
// character position: "expected ']' at position 9".
[[nodiscard]] Status parse_select_pattern(std::string_view text, SelectPattern& out);

// Whether one segment matches one scope or element name.
bool segment_matches(const SelectSegment& s, const Name& n);

// Receives the selected elements in stream order. `path` is the full path with subscripts,
// "units[0].v3c_parameter_set.vps_frame_width[0]"; it lives only during the call.
class MatchWriter {
 public:
  virtual ~MatchWriter() = default;
  virtual void begin() {}
  virtual void match(std::string_view path, const Element& e) = 0;
  // A fact of a scope: a number, or with `text` a string.
  virtual void fact(std::string_view path, std::string_view value, bool text) = 0;
  // Completes the output (closes the JSON document) and flushes it.
  virtual void finish() {}
};

// Passes each element whose path matches any of the patterns, once, to the writer. Matching
// runs segment by segment as scopes open: each open scope keeps the pattern states still alive
// there, so below a scope where none is alive an event costs a counter update, and a path string
// is only built for a match.
class SelectSink final : public Sink {
 public:
  // With `conditions`, matches wait for the facts of their scopes, in at most `max_waiting`
  // bytes of memory.
  SelectSink(std::vector<SelectPattern> patterns, MatchWriter& out,
             std::vector<SelectCondition> conditions = {}, uint64_t max_waiting = 256u << 20);
  ~SelectSink() override;
  void begin(const Name& n) override;
  void end() override;
  void element(const Element& e) override;
  void attribute(std::string_view key, uint64_t value) override;
  void attribute(std::string_view key, std::string_view value) override;

  // The matches written (those the conditions keep).
  uint64_t matches() const;
  // Whether the matches waiting for the conditions' facts outgrew their memory: the output
  // stops there.
  bool conditions_overflowed() const;
  // The elements pattern k matched, before the conditions (each written once, however many
  // patterns match it).
  uint64_t matches_of(size_t k) const { return pattern_matches_[k]; }
  const std::vector<SelectPattern>& patterns() const { return patterns_; }

 private:
  // A pattern with `index` of its segments matched so far.
  struct State {
    uint32_t pattern;
    uint32_t index;
  };
  void add_state(State s);  // with the states that skip the `**` at s.index
  const SelectSegment& segment(const State& s) const {
    return patterns_[s.pattern].segments[s.index];
  }
  // The state after `s` consumed a segment: the next one, or still its `**`.
  State advance(State s) const;
  void write_match(const Element& e);
  // Whether an element or fact of this name matches (counting it per pattern).
  bool matches_here(const Name& name);
  void fact(std::string_view key, std::string_view value, bool text);

  std::vector<SelectPattern> patterns_;
  // accepting_[p][i]: segments i.. of pattern p are all `**`, so a path may end there.
  std::vector<std::vector<bool>> accepting_;
  MatchWriter& out_;
  // The live states of every open scope that has some, one frame after another.
  std::vector<State> states_;
  std::vector<size_t> frame_start_;
  std::vector<Name> scopes_;  // the open scopes of those frames
  size_t dead_depth_ = 0;     // scopes open below the last frame with live states
  std::string path_;
  uint64_t matches_ = 0;
  std::vector<uint64_t> pattern_matches_;
  std::vector<uint64_t> counted_at_;  // per pattern, the serial of the element last counted
  uint64_t elements_ = 0;
  std::unique_ptr<detail::WhereFilter> where_;  // none without conditions
};

// "PATH = VALUE (NAME)" a line, or with `values_only` "VALUE"; b(8) payloads give their size,
// "N bytes".
std::unique_ptr<MatchWriter> make_text_match_writer(std::FILE* out, bool values_only);
// {"schema_version":2,"matches":[{"path","value","name"?,"desc","bit","len"}, ...]}; a fact:
// {"path","value","fact":true}
std::unique_ptr<MatchWriter> make_json_match_writer(std::FILE* out);
// One match object a line.
std::unique_ptr<MatchWriter> make_ndjson_match_writer(std::FILE* out);

}  // namespace v3c::analyzer
