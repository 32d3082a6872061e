// --where KEY=VALUE for --select (element_select.cpp): matches wait, in stream order, until the
// scopes around them have closed and so said whether each condition holds.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "v3c/analyzer/element_select.hpp"

namespace v3c::analyzer::detail {

class WhereFilter {
 public:
  // `max_bytes`: the memory the waiting matches may take; past it, nothing more is passed on.
  WhereFilter(std::vector<SelectCondition> conditions, MatchWriter& out, uint64_t max_bytes);

  // The scopes in which SelectSink may still match something, as they open and close.
  void open_scope();
  void close_scope();
  // A fact of the innermost open scope (of the stream outside any scope when none is open).
  void fact(std::string_view key, std::string_view value);
  // A match at the current depth, passed on once decided, if every condition holds.
  void match(std::string_view path, const Element& e);
  void fact_match(std::string_view path, std::string_view value, bool text);

  uint64_t passed() const { return passed_; }
  // Whether the waiting matches outgrew max_bytes (the output stops where it was).
  bool overflowed() const { return overflowed_; }

 private:
  enum : int8_t { kUnknown = -1, kFails = 0, kHolds = 1 };
  struct Pending {
    std::string path;
    Element element;
    std::string fact_value;  // of a fact
    bool is_fact = false;
    bool text = false;
    size_t depth = 0;             // the open scopes around it
    uint64_t bytes = 0;           // of memory it takes
    std::vector<int8_t> verdict;  // per condition
  };
  // A new waiting match, or null past max_bytes (overflowed).
  Pending* add(std::string_view path, size_t extra_bytes);
  // The verdicts of the scope at `depth` (1: the outermost; 0: outside every scope).
  int8_t* scope_facts(size_t depth) { return &facts_[depth * conditions_.size()]; }
  void decide(size_t depth);  // the scope at `depth` closes
  void flush();

  std::vector<SelectCondition> conditions_;
  MatchWriter& out_;
  size_t depth_ = 0;
  std::vector<int8_t> facts_;  // per depth from 0, per condition
  std::deque<Pending> pending_;
  uint64_t pending_bytes_ = 0, max_bytes_;
  bool overflowed_ = false;
  uint64_t passed_ = 0;
};

}  // namespace v3c::analyzer::detail
