#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c {

StatsSink::Node StatsSink::child(std::string_view name, bool element) {
  const std::string* parent = open_.empty() ? nullptr : open_.back().node.key;
  const auto found = children_.find(ChildView{parent, name, element});
  if (found != children_.end()) return found->second;
  std::string key = parent ? *parent + "." + std::string(name) : std::string(name);
  auto& map = element ? elements_ : structures_;
  auto& slot = *map.try_emplace(std::move(key)).first;
  const Node node{&slot.first, &slot.second};
  children_.emplace(ChildKey{parent, std::string(name), element}, node);
  return node;
}

void StatsSink::begin(const Name& n) {
  const Node node = child(n.text, false);
  node.entry->count++;
  open_.push_back({node, 0});
}

void StatsSink::end() {
  if (open_.empty()) return;
  const Open closed = open_.back();
  open_.pop_back();
  closed.node.entry->bits += closed.bits;
  if (!open_.empty()) open_.back().bits += closed.bits;
}

void StatsSink::element(const Element& e) {
  const Node node = child(e.name.text, true);
  node.entry->count++;
  node.entry->bits += e.len;
  if (!open_.empty()) open_.back().bits += e.len;
  total_bits_ += e.len;
}

std::map<std::string, size_t> DiagnosticCap::over_cap() const {
  std::map<std::string, size_t> out;
  for (const auto& [code, n] : seen_)
    if (n > per_code_) out.emplace(code, n);
  return out;
}

void DiagnosticCollector::diagnostic(const Diagnostic& d) {
  if (cap_.admit(d)) all_.push_back(d);
  counts_[static_cast<size_t>(d.severity)]++;
}

}  // namespace v3c
