// Passes the events of one unit on to a sink that keeps them all (the JSON tree of `v3c parse
// --format json`) while their estimated memory stays within Limits::max_memory; past it, only
// the scope ends that keep the tree balanced, and the unit is reported as cut.
#pragma once

#include <cstdint>
#include <optional>

#include "v3c/syntax/sink.hpp"

namespace v3c::cli {

class CappedSink final : public Sink {
 public:
  // What one event (a scope, an element, an attribute) may cost in the JSON tree: about 600
  // bytes were measured (nlohmann::ordered_json, a crafted stream of 100000 tiny NAL units).
  static constexpr uint64_t kBytesPerEvent = 1024;

  CappedSink(Sink& next, uint64_t max_bytes)
      : next_(next), max_events_(max_bytes / kBytesPerEvent) {}

  // Starts the next unit.
  void reset() {
    events_ = 0;
    cut_bit_.reset();
  }
  // The file bit of the first event dropped in this unit, if any was.
  const std::optional<uint64_t>& cut_bit() const { return cut_bit_; }

  void begin(const Name& n) override {
    if (take()) {
      next_.begin(n);
    } else {
      ++dropped_depth_;
    }
  }
  void end() override {
    if (dropped_depth_ > 0) {
      --dropped_depth_;
    } else {
      next_.end();
    }
  }
  void element(const Element& e) override {
    last_bit_ = e.bit;
    if (take()) next_.element(e);
  }
  void diagnostic(const Diagnostic& d) override {
    if (take()) next_.diagnostic(d);
  }
  void attribute(std::string_view key, uint64_t value) override {
    if (take()) next_.attribute(key, value);
  }
  void attribute(std::string_view key, std::string_view value) override {
    if (take()) next_.attribute(key, value);
  }

 private:
  bool take() {
    if (events_ >= max_events_) {
      if (!cut_bit_) cut_bit_ = last_bit_;
      return false;
    }
    ++events_;
    return true;
  }

  Sink& next_;
  uint64_t max_events_;
  uint64_t events_ = 0;
  uint64_t dropped_depth_ = 0;
  uint64_t last_bit_ = 0;
  std::optional<uint64_t> cut_bit_;
};

}  // namespace v3c::cli
