// Bit statistics: bits and counts per structure and per element, keyed by the scope names
// without subscripts ("v3c_parameter_set.profile_tier_level.ptl_level_idc").
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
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
  // An entry of elements_ or structures_, found by its parent structure and its own name
  // without building the dotted key each time.
  struct Node {
    const std::string* key = nullptr;  // the key in its map
    Entry* entry = nullptr;
  };
  struct ChildKey {
    const std::string* parent;  // nullptr at the top
    std::string name;
    bool element;
  };
  struct ChildView {
    const std::string* parent;
    std::string_view name;
    bool element;
  };
  struct ChildHash {
    using is_transparent = void;
    template <class K>
    size_t operator()(const K& k) const {
      return std::hash<std::string_view>{}(k.name) ^ (std::hash<const void*>{}(k.parent) * 31u) ^
             (k.element ? 0x9e3779b9u : 0u);
    }
  };
  struct ChildEqual {
    using is_transparent = void;
    template <class A, class B>
    bool operator()(const A& a, const B& b) const {
      return a.parent == b.parent && a.element == b.element &&
             std::string_view(a.name) == std::string_view(b.name);
    }
  };
  struct Open {
    Node node;
    uint64_t bits = 0;  // of the elements inside it so far; added to its entry at end()
  };
  Node child(std::string_view name, bool element);

  std::vector<Open> open_;
  std::unordered_map<ChildKey, Node, ChildHash, ChildEqual> children_;
  std::map<std::string, Entry> elements_;
  std::map<std::string, Entry> structures_;
  uint64_t total_bits_ = 0;
};

// How many diagnostics of one code a report lists: a stream that repeats one fault a million
// times gives a report of bounded size, with the count of the rest.
inline constexpr size_t kDiagnosticsListedPerCode = 100;

// Counts the diagnostics of each code, admitting the first `per_code` of each.
class DiagnosticCap {
 public:
  explicit DiagnosticCap(size_t per_code) : per_code_(per_code) {}
  bool admit(const Diagnostic& d) {
    if (++seen_[d.code] <= per_code_) return true;
    ++not_admitted_;
    return false;
  }
  size_t not_admitted() const { return not_admitted_; }
  // Per code, how many there were, of those not all admitted.
  std::map<std::string, size_t> over_cap() const;

 private:
  size_t per_code_;
  std::map<std::string, size_t> seen_;
  size_t not_admitted_ = 0;
};

// Keeps the diagnostics (the first `per_code` of each code) and counts all of them by severity.
class DiagnosticCollector final : public Sink {
 public:
  explicit DiagnosticCollector(size_t per_code = kDiagnosticsListedPerCode) : cap_(per_code) {}
  void diagnostic(const Diagnostic& d) override;
  const std::vector<Diagnostic>& kept() const { return all_; }
  size_t count(Severity s) const { return counts_[static_cast<size_t>(s)]; }
  size_t total() const { return counts_[0] + counts_[1] + counts_[2]; }
  size_t not_kept() const { return cap_.not_admitted(); }
  std::map<std::string, size_t> over_cap() const { return cap_.over_cap(); }

 private:
  DiagnosticCap cap_;
  std::vector<Diagnostic> all_;
  size_t counts_[3] = {0, 0, 0};
};

// Passes every event on to `inner`, and of the diagnostics the first `per_code` of each code:
// for the outputs that print diagnostics as they come (NDJSON, the text trace).
class DiagnosticCapSink final : public Sink {
 public:
  DiagnosticCapSink(Sink& inner, size_t per_code = kDiagnosticsListedPerCode)
      : inner_(inner), cap_(per_code) {}
  void begin(const Name& n) override { inner_.begin(n); }
  void end() override { inner_.end(); }
  void element(const Element& e) override { inner_.element(e); }
  void diagnostic(const Diagnostic& d) override {
    if (cap_.admit(d)) inner_.diagnostic(d);
  }
  void attribute(std::string_view k, uint64_t v) override { inner_.attribute(k, v); }
  void attribute(std::string_view k, std::string_view v) override { inner_.attribute(k, v); }

 private:
  Sink& inner_;
  DiagnosticCap cap_;
};

}  // namespace v3c
