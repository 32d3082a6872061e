// Frames of a sub-bitstream from decoding order to output order, in bounded memory
// (bit_allocation_frames.cpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace v3c::analyzer {

// Calls emit(i) for each row i of [0, n) that key(i) gives a (cvs, order) key, in the order of
// the keys, decoding order breaking ties: a stable sort by key, in bounded memory. Frames come
// close to their output order (a decoder's reorder depth), so a window of `window_rows` rows
// sorts them, which a first pass checks; a stream that reorders further is sorted whole (its
// rows' indices in memory). True when they were in order or the window sorted them.
template <class Key, class Emit>
bool in_output_order(size_t n, const Key& key, const Emit& emit, size_t window_rows = 1024) {
  using Entry = std::tuple<uint32_t, int64_t, size_t>;
  auto windowed = [&](bool emitting) {
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> window;
    std::optional<Entry> last;
    auto pop = [&] {
      const Entry e = window.top();
      window.pop();
      if (last && e < *last) return false;
      last = e;
      if (emitting) emit(std::get<2>(e));
      return true;
    };
    for (size_t i = 0; i < n; ++i) {
      const std::optional<std::pair<uint32_t, int64_t>> k = key(i);
      if (!k) continue;
      window.emplace(k->first, k->second, i);
      if (window.size() > window_rows && !pop()) return false;
    }
    while (!window.empty())
      if (!pop()) return false;
    return true;
  };
  // Most streams (all intra, low delay) need no reordering at all.
  bool sorted = true;
  std::optional<std::pair<uint32_t, int64_t>> previous;
  for (size_t i = 0; i < n && sorted; ++i) {
    const std::optional<std::pair<uint32_t, int64_t>> k = key(i);
    if (!k) continue;
    sorted = !previous || !(*k < *previous);
    previous = k;
  }
  if (sorted) {
    for (size_t i = 0; i < n; ++i)
      if (key(i)) emit(i);
    return true;
  }
  if (windowed(false)) {
    (void)windowed(true);
    return true;
  }
  std::vector<Entry> rows;
  for (size_t i = 0; i < n; ++i)
    if (const auto k = key(i)) rows.emplace_back(k->first, k->second, i);
  std::sort(rows.begin(), rows.end());
  for (const Entry& e : rows) emit(std::get<2>(e));
  return false;
}

}  // namespace v3c::analyzer
