// Builds a JSON tree (nlohmann ordered_json, spec order kept) from events. An element or
// structure with subscripts s1..sn lands at parent[name][s1]...[sn]; missing indices are null.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "v3c/syntax/sink.hpp"

namespace v3c {

using Json = nlohmann::ordered_json;

// The JSON form of one element: {"value", "name"?, "bit", "len", "desc", "inferred"?}.
Json element_json(const Element& e);

class JsonSink final : public Sink {
 public:
  // With `top_scope_is_root`, the outermost scope (say units[7]) is the root object itself, so
  // a document can be streamed one top-level entry at a time.
  explicit JsonSink(bool top_scope_is_root = false) : flatten_top_(top_scope_is_root) {
    stack_.push_back({&root_});
  }
  void begin(const Name& n) override;
  void end() override;
  void element(const Element& e) override;
  void attribute(std::string_view key, uint64_t value) override;
  void attribute(std::string_view key, std::string_view value) override;

  // The tree built so far; take() hands it over and starts a new one.
  const Json& root() const { return root_; }
  Json take();

 private:
  // An object being filled, and where its last member lookup ended.
  struct Open {
    Json* object = nullptr;
    size_t hint = 0;
  };
  Json& slot(const Name& n);
  bool flatten_top_;
  unsigned depth_ = 0;
  Json root_ = Json::object();
  std::vector<Open> stack_;
};

}  // namespace v3c
