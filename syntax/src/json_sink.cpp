#include "v3c/syntax/sinks/json_sink.hpp"

#include <cstddef>

namespace v3c {

Json element_json(const Element& e) {
  Json j = Json::object();
  // Room for every key: no reallocation while the object is filled.
  j.get_ref<Json::object_t&>().reserve(7);
  if (e.desc == Desc::bytes) {
    j["offset"] = e.bit / 8;
    j["size"] = e.value;
  } else if (e.is_signed) {
    j["value"] = e.signed_value();
  } else {
    j["value"] = e.value;
  }
  if (e.value_name) j["name"] = e.value_name;
  j["bit"] = e.bit;
  j["len"] = e.len;
  j["desc"] = desc_string(e.desc, e.width);
  if (e.inferred) j["inferred"] = true;
  return j;
}

namespace {

// parent[key], looked up first where the last lookup in this object ended: the elements of a
// loop body come in the same order in every iteration.
Json& member(Json::object_t& parent, size_t& hint, const char* key) {
  if (hint < parent.size() && parent.begin()[static_cast<std::ptrdiff_t>(hint)].first == key)
    return parent.begin()[static_cast<std::ptrdiff_t>(hint++)].second;
  for (auto it = parent.begin(); it != parent.end(); ++it) {
    if (it->first == key) {
      hint = static_cast<size_t>(it - parent.begin()) + 1;
      return it->second;
    }
  }
  // Not there: appended without a second search.
  auto& members = static_cast<Json::object_t::Container&>(parent);
  members.emplace_back(key, nullptr);
  hint = members.size();
  return members.back().second;
}

}  // namespace

Json& JsonSink::slot(const Name& n) {
  Open& open = stack_.back();
  Json* cur = &member(open.object->get_ref<Json::object_t&>(), open.hint, n.text);
  for (uint8_t i = 0; i < n.count; ++i) {
    if (!cur->is_array()) *cur = Json::array();
    const size_t idx = n.sub[i] < 0 ? 0 : static_cast<size_t>(n.sub[i]);
    while (cur->size() <= idx) cur->push_back(nullptr);
    cur = &(*cur)[idx];
  }
  return *cur;
}

void JsonSink::begin(const Name& n) {
  if (depth_++ == 0 && flatten_top_) {
    stack_.push_back({&root_});
    return;
  }
  Json& s = slot(n);
  if (!s.is_object()) s = Json::object();
  stack_.push_back({&s});
}

void JsonSink::end() {
  if (depth_) --depth_;
  if (stack_.size() > 1) stack_.pop_back();
}

void JsonSink::element(const Element& e) { slot(e.name) = element_json(e); }

void JsonSink::attribute(std::string_view key, uint64_t value) {
  (*stack_.back().object)[std::string(key)] = value;
}

void JsonSink::attribute(std::string_view key, std::string_view value) {
  (*stack_.back().object)[std::string(key)] = std::string(value);
}

Json JsonSink::take() {
  Json out = std::move(root_);
  root_ = Json::object();
  stack_.assign(1, Open{&root_});
  depth_ = 0;
  return out;
}

}  // namespace v3c
