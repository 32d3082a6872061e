// RowStore keeps few pages in memory and the rest in a temporary file: whatever the order of
// reads, writes and growth, it must hold what a std::vector given the same operations holds.
#include "v3c/analyzer/row_store.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace v3c::analyzer {
namespace {

struct Row {
  uint64_t a = 0;
  uint32_t b = 0;
  bool c = false;
  bool operator==(const Row& o) const { return a == o.a && b == o.b && c == o.c; }
};

// Pages of 3 rows, 2 of them in memory: nearly every access in these tests pages.
RowStore<Row> tiny_store() { return RowStore<Row>(RowPaging{3 * sizeof(Row), 2}); }

TEST(RowStore, HoldsWhatAVectorHoldsUnderRandomAccess) {
  RowStore<Row> store = tiny_store();
  std::vector<Row> want;
  std::mt19937_64 random(7);
  for (int step = 0; step < 20000; ++step) {
    const uint64_t r = random();
    switch (r % 4) {
      case 0:
        store.push_back(Row{r, static_cast<uint32_t>(step), (r & 8) != 0});
        want.push_back(Row{r, static_cast<uint32_t>(step), (r & 8) != 0});
        break;
      case 1:
        if (!want.empty()) {
          const size_t i = (r >> 8) % want.size();
          store[i].a += 3;
          want[i].a += 3;
        }
        break;
      case 2:
        if (!want.empty()) {
          const size_t i = (r >> 8) % want.size();
          const RowStore<Row>& view = store;  // reads that do not mark the page dirty
          ASSERT_EQ(view[i], want[i]) << "row " << i << " at step " << step;
        }
        break;
      default: {
        // Growth by a few rows at once (T{}) and, rarely, a cut.
        const size_t n =
            (r >> 16) % 64 == 0 && want.size() > 10 ? want.size() - 5 : want.size() + (r >> 8) % 5;
        store.resize(n);
        want.resize(n);
      }
    }
  }
  EXPECT_TRUE(store.spilled());
  ASSERT_EQ(store.size(), want.size());
  size_t i = 0;
  for (const Row& row : store) EXPECT_EQ(row, want[i++]) << "row " << i - 1;
  EXPECT_EQ(i, want.size());
}

TEST(RowStore, AReferenceSurvivesOneAccessToAnotherPage) {
  RowStore<Row> store = tiny_store();
  store.resize(30);
  Row& first = store[0];
  const Row far = store[29];  // another page: the page of row 0 stays in memory
  first.b = 41;
  EXPECT_EQ(far, Row{});
  EXPECT_EQ(store[0].b, 41u);
  for (size_t i = 0; i < 30; ++i) store[i].a = i;  // every page put out and in again
  for (size_t i = 0; i < 30; ++i) EXPECT_EQ(store[i].a, i);
  EXPECT_EQ(store[0].b, 41u);
}

TEST(RowStore, RowsGrownAfterACutAreNew) {
  RowStore<Row> store = tiny_store();
  for (uint64_t i = 0; i < 10; ++i) store.push_back(Row{i + 1, 1, true});
  store.resize(4);
  store.resize(8);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(store[i].a, i + 1);
  for (size_t i = 4; i < 8; ++i) EXPECT_EQ(store[i], Row{}) << "row " << i;
}

TEST(RowStore, AStoreThatFitsItsPagesMakesNoFile) {
  RowStore<Row> store;  // the default: 16 pages of 64 KiB
  for (uint64_t i = 0; i < 1000; ++i) store.push_back(Row{i, 0, false});
  EXPECT_FALSE(store.spilled());
  EXPECT_EQ(store.back().a, 999u);
}

}  // namespace
}  // namespace v3c::analyzer
