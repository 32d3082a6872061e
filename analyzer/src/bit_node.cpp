// The roll-up tree of the bit allocation (bit_allocation.hpp).
#include "v3c/analyzer/bit_allocation.hpp"

namespace v3c::analyzer {

BitNode* BitNode::child(const char* canonical_name, Kind child_kind) {
  // Elements come in the same order structure after structure: try where the last one was.
  const size_t n = children.size();
  for (size_t k = 0; k < n; ++k) {
    size_t i = next_hint + k;
    if (i >= n) i -= n;
    BitNode* c = children[i].get();
    if (c->key == canonical_name && c->kind == child_kind) {
      next_hint = i + 1 < n ? i + 1 : 0;
      return c;
    }
  }
  return add_child(canonical_name, canonical_name, child_kind);
}

BitNode* BitNode::child(const std::string& child_name, Kind child_kind) {
  for (auto& c : children)
    if (c->kind == child_kind && c->name == child_name) return c.get();
  return add_child(child_name, nullptr, child_kind);
}

BitNode* BitNode::add_child(std::string_view child_name, const char* child_key, Kind child_kind) {
  auto node = std::make_unique<BitNode>();
  node->name = child_name;
  node->key = child_key;
  node->kind = child_kind;
  children.push_back(std::move(node));
  return children.back().get();
}

const char* to_string(BitNode::Kind k) {
  switch (k) {
    case BitNode::Kind::file:
      return "file";
    case BitNode::Kind::unit_type:
      return "unit_type";
    case BitNode::Kind::nal_unit_type:
      return "nal_unit_type";
    case BitNode::Kind::structure:
      return "structure";
    case BitNode::Kind::element:
      return "element";
  }
  return "?";
}

}  // namespace v3c::analyzer
