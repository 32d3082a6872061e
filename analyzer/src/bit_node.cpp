// The roll-up tree of the bit allocation (bit_allocation.hpp).
#include "v3c/analyzer/bit_allocation.hpp"

namespace v3c::analyzer {

BitNode* BitNode::child(const char* static_name, Kind child_kind) {
  // Elements come in the same order structure after structure: try where the last one was.
  const size_t n = children.size();
  for (size_t k = 0; k < n; ++k) {
    size_t i = next_hint + k;
    if (i >= n) i -= n;
    BitNode* c = children[i].get();
    if (c->key == static_name && c->kind == child_kind) {
      next_hint = i + 1 < n ? i + 1 : 0;
      return c;
    }
  }
  BitNode* node = child(std::string(static_name), child_kind);
  node->key = static_name;
  return node;
}

BitNode* BitNode::child(const std::string& child_name, Kind child_kind) {
  for (auto& c : children)
    if (c->kind == child_kind && c->name == child_name) return c.get();
  auto node = std::make_unique<BitNode>();
  node->name = child_name;
  node->kind = child_kind;
  children.push_back(std::move(node));
  return children.back().get();
}

void BitNode::merge(const BitNode& other) {
  count += other.count;
  bits += other.bits;
  for (const auto& c : other.children) child(c->name, c->kind)->merge(*c);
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
