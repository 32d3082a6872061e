// Builds a JSON tree (nlohmann ordered_json, spec order kept) from events. An element or
// structure with subscripts s1..sn lands at parent[name][s1]...[sn]; missing indices are null.
// Subscripts can be values read from the stream (a tile id, a patch index): an array that one
// of them would pad with more nulls than the document's budget allows (65536, and 8 for each
// event so far) becomes an object keyed by the subscripts in decimal, so that the document stays
// in proportion to the events (docs/json-schema.md).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <unordered_map>
#include <vector>

#include "v3c/syntax/sink.hpp"

namespace v3c {

using Json = nlohmann::ordered_json;

// What the JSON form of an element holds.
struct ElementRecord {
  uint64_t value = 0;  // two's complement when is_signed; the byte count of a bytes element
  uint64_t bit = 0;
  uint64_t len = 0;
  const char* value_name = nullptr;  // a NameFn's static string
  Desc desc = Desc::u;
  uint8_t width = 0;
  bool is_signed = false;
  bool inferred = false;
};
ElementRecord element_record(const Element& e);

// The JSON form of one element: {"value", "name"?, "bit", "len", "desc", "inferred"?}, or for a
// bytes element {"offset", "size", "bit", "len", "desc"}.
Json element_json(const ElementRecord& r);
inline Json element_json(const Element& e) { return element_json(element_record(e)); }

class JsonSink final : public Sink {
 public:
  // With `top_scope_is_root`, the outermost scope (say units[7]) is the root object itself, so
  // a document can be streamed one top-level entry at a time. With `element_records`, each
  // element is kept as its record, not as its JSON object: the tree holds the record's index in
  // records() as a floating-point number (a type nothing else in a stream's tree has, and one
  // stored without an allocation), for a writer that writes element_json() of the record without
  // building it (cli's JsonTextWriter).
  explicit JsonSink(bool top_scope_is_root = false, bool element_records = false)
      : flatten_top_(top_scope_is_root), element_records_(element_records) {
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
  // With element_records: the records of the tree take() handed over last.
  const std::vector<ElementRecord>& records() const { return taken_records_; }

 private:
  // An object being filled, and where its last member lookup ended.
  struct Open {
    Json* object = nullptr;
    size_t hint = 0;
  };
  Json& slot(const Name& n);
  // The entry of `sub` in `container`, an array or, once sparse, an object.
  Json& entry(Json& container, int64_t sub);
  // `places`: the object's entry in sparse_.
  Json& sparse_entry(Json::object_t& object, std::unordered_map<int64_t, size_t>& places,
                     int64_t sub);
  static constexpr uint64_t kPaddingBase = uint64_t{1} << 16;
  static constexpr uint64_t kPaddingPerEvent = 8;
  uint64_t events_ = 0;  // slots looked up since the last take()
  uint64_t padded_ = 0;  // nulls added to arrays since the last take()
  // The arrays made sparse, by their object's address (which moving the Json that holds it
  // keeps): the place of each subscript's member.
  std::unordered_map<const Json::object_t*, std::unordered_map<int64_t, size_t>> sparse_;
  bool flatten_top_;
  bool element_records_;
  std::vector<ElementRecord> records_, taken_records_;
  unsigned depth_ = 0;
  Json root_ = Json::object();
  std::vector<Open> stack_;
};

}  // namespace v3c
