#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c {

void StatsSink::begin(const Name& n) {
  keys_.push_back(keys_.empty() ? std::string(n.text) : keys_.back() + "." + n.text);
  structures_[keys_.back()].count++;
}

void StatsSink::end() {
  if (!keys_.empty()) keys_.pop_back();
}

void StatsSink::element(const Element& e) {
  const std::string key =
      keys_.empty() ? std::string(e.name.text) : keys_.back() + "." + e.name.text;
  auto& entry = elements_[key];
  entry.count++;
  entry.bits += e.len;
  for (const auto& k : keys_) structures_[k].bits += e.len;
  total_bits_ += e.len;
}

void DiagnosticCollector::diagnostic(const Diagnostic& d) {
  if (all_.size() < keep_) all_.push_back(d);
  counts_[static_cast<size_t>(d.severity)]++;
}

}  // namespace v3c
