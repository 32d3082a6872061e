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
