// Bit statistics: bits and counts per structure and per element, keyed by the scope names
// without subscripts ("v3c_parameter_set.profile_tier_level.ptl_level_idc").
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "v3c/syntax/sink.hpp"

namespace v3c {

class StatsSink final : public Sink {
 public:
  struct Entry {
    uint64_t count = 0;
    uint64_t bits = 0;
  };
  void begin(const Name& n) override;
  void end() override;
  void element(const Element& e) override;

  // Per element key, and the bits of all elements inside each structure key.
  const std::map<std::string, Entry>& elements() const { return elements_; }
  const std::map<std::string, Entry>& structures() const { return structures_; }
  uint64_t total_bits() const { return total_bits_; }

 private:
  std::vector<std::string> keys_;
  std::map<std::string, Entry> elements_;
  std::map<std::string, Entry> structures_;
  uint64_t total_bits_ = 0;
};

// Keeps the diagnostics (the first `keep` of them) and counts all of them by severity.
class DiagnosticCollector final : public Sink {
 public:
  explicit DiagnosticCollector(size_t keep = 10000) : keep_(keep) {}
  void diagnostic(const Diagnostic& d) override;
  const std::vector<Diagnostic>& kept() const { return all_; }
  size_t count(Severity s) const { return counts_[static_cast<size_t>(s)]; }
  size_t total() const { return counts_[0] + counts_[1] + counts_[2]; }

 private:
  size_t keep_;
  std::vector<Diagnostic> all_;
  size_t counts_[3] = {0, 0, 0};
};

}  // namespace v3c
