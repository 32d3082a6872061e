// An open-addressed hash index that never evicts, for what the bit allocation looks up by
// address on its slow paths: its keys are bounded by the roll-up tree, which the syntax bounds
// (a few hundred a stream), so it stays small, and a key once found is never looked for again
// in the tree (roll_up_names.hpp, bit_allocation_state.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace v3c::analyzer::detail {

// Mixes two words into a hash whose high half is well spread.
constexpr uint64_t mix_hash(uint64_t a, uint64_t b) {
  return a * 0x9E3779B97F4A7C15u ^ b * 0xC2B2AE3D27D4EB4Fu;
}

// Key: copyable, with `uint64_t hash() const` and ==. Value: copyable.
template <class Key, class Value>
class FlatIndex {
 public:
  // The value of `key`, made by make() if new. The reference holds until the next call.
  template <class Make>
  Value& operator()(const Key& key, Make&& make) {
    size_t i = first_slot(key);
    for (; slots_[i].used; i = (i + 1) & mask_)
      if (slots_[i].key == key) return slots_[i].value;
    slots_[i] = Slot{key, make(), true};
    if (2 * ++used_ <= slots_.size()) return slots_[i].value;
    grow();
    return slots_[slot_of(key)].value;
  }

 private:
  struct Slot {
    Key key{};
    Value value{};
    bool used = false;
  };
  size_t first_slot(const Key& key) const { return static_cast<size_t>(key.hash() >> 32) & mask_; }
  size_t slot_of(const Key& key) const {  // of a key in the index
    size_t i = first_slot(key);
    while (!(slots_[i].key == key)) i = (i + 1) & mask_;
    return i;
  }
  [[gnu::noinline]] void grow() {
    std::vector<Slot> old(2 * slots_.size());
    old.swap(slots_);
    mask_ = slots_.size() - 1;
    for (const Slot& slot : old) {
      if (!slot.used) continue;
      size_t i = first_slot(slot.key);
      while (slots_[i].used) i = (i + 1) & mask_;
      slots_[i] = slot;
    }
  }
  std::vector<Slot> slots_ = std::vector<Slot>(256);
  size_t mask_ = 255;  // slots_.size() - 1: a power of 2 less 1
  size_t used_ = 0;
};

}  // namespace v3c::analyzer::detail
