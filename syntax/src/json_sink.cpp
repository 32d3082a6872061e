#include "v3c/syntax/sinks/json_sink.hpp"

#include <cstddef>
#include <string>
#include <utility>

namespace v3c {

ElementRecord element_record(const Element& e) {
  return {.value = e.value,
          .bit = e.bit,
          .len = e.len,
          .value_name = e.value_name,
          .desc = e.desc,
          .width = e.width,
          .is_signed = e.is_signed,
          .inferred = e.inferred};
}

Json element_json(const ElementRecord& e) {
  Json j = Json::object();
  // Room for every key: no reallocation while the object is filled.
  j.get_ref<Json::object_t&>().reserve(7);
  if (e.desc == Desc::bytes) {
    j["offset"] = e.bit / 8;
    j["size"] = e.value;
  } else if (e.is_signed) {
    j["value"] = static_cast<int64_t>(e.value);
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
  ++events_;
  Open& open = stack_.back();
  Json* cur = &member(open.object->get_ref<Json::object_t&>(), open.hint, n.text);
  for (uint8_t i = 0; i < n.count; ++i) cur = &entry(*cur, n.sub[i]);
  return *cur;
}

Json& JsonSink::entry(Json& container, int64_t subscript) {
  const int64_t sub = subscript < 0 ? 0 : subscript;
  if (container.is_object()) {
    auto& object = container.get_ref<Json::object_t&>();
    if (const auto it = sparse_.find(&object); it != sparse_.end())
      return sparse_entry(object, it->second, sub);
  }
  if (!container.is_array()) container = Json::array();
  auto& array = container.get_ref<Json::array_t&>();
  const auto idx = static_cast<size_t>(sub);
  if (idx < array.size()) return array[idx];
  const uint64_t pad = idx - array.size();
  if (pad <= kPaddingBase + kPaddingPerEvent * events_ - padded_) {
    padded_ += pad;
    array.resize(idx + 1);
    return array[idx];
  }
  // Too far past the end: the entries so far become members keyed by their index.
  Json::array_t entries = std::move(array);
  container = Json::object();
  auto& object = container.get_ref<Json::object_t&>();
  auto& places = sparse_[&object];
  for (size_t k = 0; k < entries.size(); ++k)
    if (!entries[k].is_null())
      sparse_entry(object, places, static_cast<int64_t>(k)) = std::move(entries[k]);
  return sparse_entry(object, places, sub);
}

Json& JsonSink::sparse_entry(Json::object_t& object, std::unordered_map<int64_t, size_t>& places,
                             int64_t sub) {
  auto& members = static_cast<Json::object_t::Container&>(object);
  const auto [it, added] = places.try_emplace(sub, members.size());
  if (added || it->second >= members.size()) {
    it->second = members.size();
    members.emplace_back(std::to_string(sub), nullptr);
  }
  return members[it->second].second;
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

void JsonSink::element(const Element& e) {
  Json& s = slot(e.name);
  if (!sparse_.empty() && s.is_object())
    sparse_.erase(&s.get_ref<Json::object_t&>());  // a container no more
  if (element_records_) {
    s = static_cast<double>(records_.size());
    records_.push_back(element_record(e));
  } else {
    s = element_json(e);
  }
}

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
  events_ = padded_ = 0;
  taken_records_.swap(records_);
  records_.clear();
  sparse_.clear();
  return out;
}

}  // namespace v3c
