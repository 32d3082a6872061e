// Sinks receive the events of a visitor: scopes, elements, diagnostics and plain attributes
// (facts that are not syntax elements, such as a unit's byte offset). Nothing in syntax/ prints.
#pragma once

#include <string_view>
#include <vector>

#include "v3c/syntax/event.hpp"

namespace v3c {

class Sink {
 public:
  virtual ~Sink() = default;
  virtual void begin(const Name& /*scope*/) {}
  virtual void end() {}
  virtual void element(const Element& /*e*/) {}
  virtual void diagnostic(const Diagnostic& /*d*/) {}
  virtual void attribute(std::string_view /*key*/, uint64_t /*value*/) {}
  virtual void attribute(std::string_view /*key*/, std::string_view /*value*/) {}
};

// Fans every event out to several sinks, in order.
class MultiSink final : public Sink {
 public:
  MultiSink() = default;
  explicit MultiSink(std::vector<Sink*> sinks) : sinks_(std::move(sinks)) {}
  void add(Sink* s) {
    if (s) sinks_.push_back(s);
  }
  void begin(const Name& n) override {
    for (auto* s : sinks_) s->begin(n);
  }
  void end() override {
    for (auto* s : sinks_) s->end();
  }
  void element(const Element& e) override {
    for (auto* s : sinks_) s->element(e);
  }
  void diagnostic(const Diagnostic& d) override {
    for (auto* s : sinks_) s->diagnostic(d);
  }
  void attribute(std::string_view k, uint64_t v) override {
    for (auto* s : sinks_) s->attribute(k, v);
  }
  void attribute(std::string_view k, std::string_view v) override {
    for (auto* s : sinks_) s->attribute(k, v);
  }

 private:
  std::vector<Sink*> sinks_;
};

}  // namespace v3c
