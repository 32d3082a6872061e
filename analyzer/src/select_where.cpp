#include "select_where.hpp"

#include <algorithm>

namespace v3c::analyzer::detail {

WhereFilter::WhereFilter(std::vector<SelectCondition> conditions, MatchWriter& out,
                         uint64_t max_bytes)
    : conditions_(std::move(conditions)),
      out_(out),
      facts_(conditions_.size(), kUnknown),
      max_bytes_(max_bytes) {}

void WhereFilter::open_scope() {
  ++depth_;
  facts_.resize((depth_ + 1) * conditions_.size(), kUnknown);
}

void WhereFilter::close_scope() {
  if (depth_ == 0) return;
  decide(depth_);
  --depth_;
  facts_.resize((depth_ + 1) * conditions_.size());
  if (depth_ == 0) decide(0);
  flush();
}

void WhereFilter::fact(std::string_view key, std::string_view value) {
  int8_t* facts = scope_facts(depth_);
  for (size_t c = 0; c < conditions_.size(); ++c)
    if (conditions_[c].key == key) facts[c] = conditions_[c].value == value ? kHolds : kFails;
}

WhereFilter::Pending* WhereFilter::add(std::string_view path, size_t extra_bytes) {
  const uint64_t bytes = sizeof(Pending) + path.size() + conditions_.size() + extra_bytes;
  if (overflowed_ || pending_bytes_ + bytes > max_bytes_) {
    overflowed_ = true;
    pending_.clear();
    pending_bytes_ = 0;
    return nullptr;
  }
  pending_bytes_ += bytes;
  Pending& p = pending_.emplace_back();
  p.path = path;
  p.depth = depth_;
  p.bytes = bytes;
  p.verdict.assign(conditions_.size(), kUnknown);
  return &p;
}

void WhereFilter::match(std::string_view path, const Element& e) {
  Pending* p = add(path, 0);
  if (!p) return;
  p->element = e;
  p->element.bytes = {};  // the writers print a payload's size, not its bytes
  if (depth_ == 0) {
    decide(0);
    flush();
  }
}

void WhereFilter::fact_match(std::string_view path, std::string_view value, bool text) {
  Pending* p = add(path, value.size());
  if (!p) return;
  p->is_fact = true;
  p->fact_value = value;
  p->text = text;
  if (depth_ == 0) {
    decide(0);
    flush();
  }
}

// The nearest scope with the fact decides: inner scopes close, and decide, first. The matches
// inside the closing scope are the last ones queued.
void WhereFilter::decide(size_t depth) {
  const int8_t* facts = scope_facts(depth);
  for (auto it = pending_.rbegin(); it != pending_.rend() && it->depth >= depth; ++it) {
    for (size_t c = 0; c < conditions_.size(); ++c) {
      if (it->verdict[c] == kUnknown) it->verdict[c] = facts[c];
      // Outside every scope: no scope had the fact.
      if (depth == 0 && it->verdict[c] == kUnknown) it->verdict[c] = kFails;
    }
    if (depth > 0) it->depth = depth - 1;
  }
}

void WhereFilter::flush() {
  while (!pending_.empty()) {
    const Pending& p = pending_.front();
    if (std::find(p.verdict.begin(), p.verdict.end(), kUnknown) != p.verdict.end()) return;
    if (std::all_of(p.verdict.begin(), p.verdict.end(), [](int8_t v) { return v == kHolds; })) {
      ++passed_;
      if (p.is_fact)
        out_.fact(p.path, p.fact_value, p.text);
      else
        out_.match(p.path, p.element);
    }
    pending_bytes_ -= p.bytes;
    pending_.pop_front();
  }
}

}  // namespace v3c::analyzer::detail
