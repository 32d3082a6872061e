// Bytes: an opaque payload, either a view into the input (zero copy) or owned storage.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace v3c {

class Bytes {
 public:
  Bytes() = default;
  explicit Bytes(std::span<const uint8_t> view) : view_(view) {}
  explicit Bytes(std::vector<uint8_t> owned) : owned_(std::move(owned)), view_(owned_) {}
  Bytes(const Bytes& o) { *this = o; }
  Bytes(Bytes&& o) noexcept { *this = std::move(o); }
  Bytes& operator=(const Bytes& o) {
    if (this == &o) return *this;
    if (o.is_owned()) {
      owned_ = o.owned_;
      view_ = owned_;
    } else {
      owned_.clear();
      view_ = o.view_;
    }
    return *this;
  }
  Bytes& operator=(Bytes&& o) noexcept {
    if (this == &o) return *this;
    bool owned = o.is_owned();
    owned_ = std::move(o.owned_);
    view_ = owned ? std::span<const uint8_t>(owned_) : o.view_;
    o.view_ = {};
    return *this;
  }

  std::span<const uint8_t> view() const { return view_; }
  size_t size() const { return view_.size(); }
  bool empty() const { return view_.empty(); }
  const uint8_t* data() const { return view_.data(); }
  bool operator==(const Bytes& o) const {
    return std::equal(view_.begin(), view_.end(), o.view_.begin(), o.view_.end());
  }

 private:
  bool is_owned() const { return !owned_.empty() && view_.data() == owned_.data(); }
  std::vector<uint8_t> owned_;
  std::span<const uint8_t> view_;
};

}  // namespace v3c
