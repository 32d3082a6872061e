// in_output_order must give exactly the stable sort by (cvs, order) of the rows it is given,
// whether the window sorts them (frames near their output order) or they reorder further.
#include "v3c/analyzer/output_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

namespace v3c::analyzer {
namespace {

struct Frame {
  uint32_t cvs = 0;
  int64_t order = 0;
  bool taken = true;
};

// The rows in our order, and whether the window sorted them.
std::pair<std::vector<size_t>, bool> ours(const std::vector<Frame>& frames, size_t window) {
  std::vector<size_t> out;
  const bool windowed = in_output_order(
      frames.size(),
      [&](size_t i) -> std::optional<std::pair<uint32_t, int64_t>> {
        if (!frames[i].taken) return std::nullopt;
        return std::pair{frames[i].cvs, frames[i].order};
      },
      [&](size_t i) { out.push_back(i); }, window);
  return {out, windowed};
}

std::vector<size_t> stable_sorted(const std::vector<Frame>& frames) {
  std::vector<size_t> rows;
  for (size_t i = 0; i < frames.size(); ++i)
    if (frames[i].taken) rows.push_back(i);
  std::stable_sort(rows.begin(), rows.end(), [&](size_t a, size_t b) {
    return std::tie(frames[a].cvs, frames[a].order) < std::tie(frames[b].cvs, frames[b].order);
  });
  return rows;
}

// Sequences of `gop` frames coded hierarchically (order 0, gop, gop/2, ...), sequence after
// sequence; every `per_cvs` frames a new coded sequence restarts the order count.
std::vector<Frame> hierarchical(size_t n, int64_t gop, size_t per_cvs, std::mt19937& random) {
  std::vector<Frame> frames;
  for (size_t i = 0; i < n; ++i) {
    const auto in_cvs = static_cast<int64_t>(i % per_cvs);
    const int64_t base = (in_cvs / gop) * gop;
    const int64_t pos = in_cvs % gop;
    // A permutation of the group's order counts close to decoding order.
    const int64_t order = base + (pos == 0 ? 0 : (gop - pos) % gop);
    frames.push_back(Frame{static_cast<uint32_t>(i / per_cvs), order, random() % 7 != 0});
  }
  return frames;
}

TEST(OutputOrder, FramesNearTheirOrderComeOutSortedThroughTheWindow) {
  std::mt19937 random(3);
  const std::vector<Frame> frames = hierarchical(5000, 8, 300, random);
  EXPECT_EQ(ours(frames, 16), std::pair(stable_sorted(frames), true));
  EXPECT_EQ(ours(frames, 1024), std::pair(stable_sorted(frames), true));
  // A window smaller than the reordering: sorted whole, the same.
  EXPECT_EQ(ours(frames, 2), std::pair(stable_sorted(frames), false));
}

TEST(OutputOrder, FramesReorderedBeyondTheWindowAreSortedWhole) {
  // Order counts at random, repeats included (decoding order breaks the ties), and a coded
  // sequence number that goes back.
  std::mt19937 random(5);
  std::vector<Frame> frames;
  for (size_t i = 0; i < 3000; ++i)
    frames.push_back(Frame{static_cast<uint32_t>(random() % 3),
                           static_cast<int64_t>(random() % 500) - 250, random() % 5 != 0});
  EXPECT_EQ(ours(frames, 4), std::pair(stable_sorted(frames), false));
  EXPECT_EQ(ours(frames, 1024), std::pair(stable_sorted(frames), false));
}

TEST(OutputOrder, NoRowsTakenEmitsNothing) {
  std::vector<Frame> frames(10, Frame{0, 1, false});
  EXPECT_TRUE(ours(frames, 4).first.empty());
  EXPECT_TRUE(ours({}, 4).first.empty());
}

}  // namespace
}  // namespace v3c::analyzer
