// Resource limits in the Reader and the stream parser: the count and memory caps fail with the
// limit, its value and the option that raises it, at the right path and bit; a crafted stream of
// a million NAL units stays within the memory the limits allow (peak RSS of a child process).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "support/sanitizer.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/bit_reader.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void put32(std::vector<uint8_t>& out, uint64_t x) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(x >> shift));
}

// A V3C sample stream (4-byte unit sizes) of one occupancy video unit holding `count` NAL units
// of two bytes (a TRAIL_R header, no payload): 6 bytes each, the least a NAL unit takes.
std::vector<uint8_t> many_nal_units(uint64_t count) {
  std::vector<uint8_t> s;
  s.reserve(9 + 6 * count);
  s.push_back(0x60);  // ssvh_unit_size_precision_bytes_minus1 = 3
  put32(s, 4 + 6 * count);
  put32(s, uint64_t{V3C_OVD} << 27);  // vuh_unit_type, then zero ids and reserved bits
  for (uint64_t i = 0; i < count; ++i) {
    put32(s, 2);
    s.push_back(0x02);  // nal_unit_type 1
    s.push_back(0x01);  // nuh_temporal_id_plus1 1
  }
  return s;
}

// A V3C sample stream of one atlas unit whose NAL sample stream (1-byte size fields) holds
// `count` access unit delimiters of their 2-byte header alone, then the bytes of `tail`.
std::vector<uint8_t> many_atlas_nal_units(uint64_t count, const std::vector<uint8_t>& tail) {
  std::vector<uint8_t> s;
  s.push_back(0x60);  // ssvh_unit_size_precision_bytes_minus1 = 3
  put32(s, 4 + 1 + 3 * count + tail.size());
  put32(s, uint64_t{V3C_AD} << 27);  // vuh_unit_type, then zero ids and reserved bits
  s.push_back(0x00);                 // ssnh_unit_size_precision_bytes_minus1 = 0
  for (uint64_t i = 0; i < count; ++i) {
    s.push_back(2);     // ssnu_nal_unit_size
    s.push_back(0x44);  // nal_unit_type 34 (NAL_AUD)
    s.push_back(0x01);  // nal_temporal_id_plus1 1
  }
  s.insert(s.end(), tail.begin(), tail.end());
  return s;
}

// Parses every unit; the first failure (framing or payload), or ok.
Status parse_all(std::span<const uint8_t> data, const Limits& limits) {
  StreamParser parser(data, ParseOptions{.depth = Depth::full, .limits = limits});
  TRY(parser.read_header());
  SampleStreamV3cUnit unit;
  Status st;
  while (parser.next(unit, st)) {
    TRY(st);
    TRY(unit.payload_status);
  }
  return {};
}

uint64_t proc_status_kib(const char* key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return std::stoull(line.substr(line.find(':') + 1));
  return 0;
}

// Peak resident memory added by `work`, in bytes, measured in a child process: its high-water
// mark is reset first (/proc/self/clear_refs), so only what `work` allocates counts.
template <class Work>
uint64_t peak_growth(Work work) {
  int fds[2];
  if (pipe(fds) != 0) return UINT64_MAX;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    std::ofstream("/proc/self/clear_refs") << "5";
    const uint64_t before = proc_status_kib("VmRSS:");
    work();
    const uint64_t growth = (proc_status_kib("VmHWM:") - before) * 1024;
    if (write(fds[1], &growth, sizeof growth) != sizeof growth) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  uint64_t growth = UINT64_MAX;
  if (read(fds[0], &growth, sizeof growth) != sizeof growth) growth = UINT64_MAX;
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return growth;
}

struct Fixture {
  std::vector<uint8_t> bytes = std::vector<uint8_t>(64, 0xff);
  BitReader bits{bytes};
  PositionMap map{800, {}};  // the buffer starts at file byte 100
  Reader reader{bits, map};
  MemoryBudget budget;
};

TEST(ReaderLimits, ResizeFailsOverTheCountLimitNamingItsOption) {
  Fixture f;
  f.budget.limits.max_count = 10;
  f.reader.set_budget(&f.budget);
  uint8_t skip = 0;
  ASSERT_TRUE(f.reader.u(3, "skip", skip).ok());
  auto scope = f.reader.scope("some_structure");
  std::vector<uint8_t> v;
  EXPECT_TRUE(f.reader.resize(v, 10, 1, "things").ok());
  const Status st = f.reader.resize(v, 11, 1, "things");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message,
            "things count 11 exceeds the limit of 10 entries (raise it with --max-count)");
  EXPECT_EQ(st.error().path, "some_structure");
  EXPECT_EQ(st.error().bit, 803u);
}

TEST(ReaderLimits, TheDefaultCountLimitHoldsWithoutABudget) {
  Fixture f;
  std::vector<uint8_t> v;
  EXPECT_EQ(f.reader.limits().max_count, Limits{}.max_count);
  const Status st = f.reader.resize(v, Limits{}.max_count + 1, 0, "inferred things");
  ASSERT_FALSE(st.ok());
  EXPECT_PRED2(contains, st.error().message, "exceeds the limit of 1048576 entries");
}

TEST(ReaderLimits, MemoryIsChargedAcrossResizesUpToTheLimit) {
  Fixture f;
  f.budget.limits.max_memory = 100;
  f.reader.set_budget(&f.budget);
  std::vector<uint64_t> a, b;
  ASSERT_TRUE(f.reader.resize(a, 10, 1, "a").ok());  // 80 bytes
  EXPECT_EQ(f.budget.used, 80u);
  const Status st = f.reader.resize(b, 3, 1, "b");  // 24 more
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message,
            "b: 24 bytes more would take the memory held for this stream to 104 bytes, over the "
            "limit of 100 bytes (raise it with --max-memory)");
  EXPECT_TRUE(b.empty());
}

TEST(ReaderLimits, AppendChargesEachBufferAndStopsAtTheCountLimit) {
  Fixture f;
  f.budget.limits.max_count = 5;
  f.reader.set_budget(&f.budget);
  std::vector<uint32_t> v;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(f.reader.append(v, "entries").ok());
  EXPECT_EQ(f.budget.used, 4u * (1 + 2 + 4 + 8));  // the buffers of capacity 1, 2, 4 and 8
  const Status st = f.reader.append(v, "entries");
  ASSERT_FALSE(st.ok());
  EXPECT_PRED2(contains, st.error().message, "entries count 6 exceeds the limit of 5 entries");
  EXPECT_EQ(v.size(), 5u);
}

TEST(ReaderLimits, ReserveChargesOnceWithinTheLimitsAndIsSkippedPastThem) {
  Fixture f;
  f.budget.limits.max_count = 8;
  f.budget.limits.max_memory = 50;
  f.reader.set_budget(&f.budget);
  std::vector<uint32_t> v;
  f.reader.reserve(v, 6);
  EXPECT_EQ(v.capacity(), 6u);
  EXPECT_EQ(f.budget.used, 24u);
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(f.reader.append(v, "entries").ok());
  EXPECT_EQ(f.budget.used, 24u);  // no growth, no further charge
  std::vector<uint32_t> over_count, over_memory;
  f.reader.reserve(over_count, 9);
  f.reader.reserve(over_memory, 8);  // 32 bytes more would make 56
  EXPECT_EQ(over_count.capacity(), 0u);
  EXPECT_EQ(over_memory.capacity(), 0u);
  EXPECT_EQ(f.budget.used, 24u);
  // Past a limit, append() grows the list and fails where the limit is reached: the third
  // entry, whose buffer of 4 would take the charge to 52 bytes.
  Status st;
  while (st.ok() && over_memory.size() < 8) st = f.reader.append(over_memory, "entries");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(over_memory.size(), 2u);
  EXPECT_PRED2(contains, st.error().message, "over the limit of 50 bytes");
}

TEST(StreamLimits, TheNalUnitsOfAUnitAreAllocatedOnce) {
  // The list is as long as the size fields say, the last NAL unit included when it runs past
  // the end of the unit (it is appended, then fails).
  for (const bool cut : {false, true}) {
    SCOPED_TRACE(cut ? "the last NAL unit cut" : "whole");
    const auto data = many_atlas_nal_units(
        1000, cut ? std::vector<uint8_t>{9, 0x44, 0x01} : std::vector<uint8_t>{});
    StreamParser parser(data, ParseOptions{.depth = Depth::nal});
    ASSERT_TRUE(parser.read_header().ok());
    SampleStreamV3cUnit unit;
    Status st;
    ASSERT_TRUE(parser.next(unit, st));
    ASSERT_TRUE(st.ok()) << st.describe();
    EXPECT_EQ(unit.payload_status.ok(), !cut);
    const auto& nal_units = unit.unit.nal_stream.nal_units;
    EXPECT_EQ(nal_units.size(), cut ? 1001u : 1000u);
    EXPECT_EQ(nal_units.capacity(), nal_units.size());
  }
}

TEST(ReaderLimits, ANestedReaderSharesItsParentsBudget) {
  Fixture f;
  f.budget.limits.max_count = 2;
  f.reader.set_budget(&f.budget);
  std::vector<uint8_t> inner_bytes(8, 0);
  BitReader inner_bits(inner_bytes);
  PositionMap inner_map;
  Reader inner(inner_bits, inner_map);
  inner.continue_from(f.reader);
  std::vector<uint16_t> v;
  EXPECT_FALSE(inner.resize(v, 3, 1, "v").ok());
  ASSERT_TRUE(inner.resize(v, 2, 1, "v").ok());
  EXPECT_EQ(f.budget.used, 4u);
}

TEST(StreamLimits, AMillionNalUnitsExceedTheDefaultCountWhereTheLastOneStarts) {
  const uint64_t n = Limits{}.max_count + 1;
  const auto data = many_nal_units(n);
  StreamParser parser(data, ParseOptions{});
  ASSERT_TRUE(parser.read_header().ok());
  SampleStreamV3cUnit unit;
  Status st;
  ASSERT_TRUE(parser.next(unit, st));
  ASSERT_TRUE(st.ok()) << st.describe();
  ASSERT_FALSE(unit.payload_status.ok());
  const Error& e = unit.payload_status.error();
  EXPECT_EQ(e.message,
            "video NAL units count 1048577 exceeds the limit of 1048576 entries (raise it with "
            "--max-count)");
  EXPECT_PRED2(contains, e.path, "nal_units[1048576]");
  EXPECT_EQ(e.bit, 8 * (9 + 6 * (n - 1)));  // where NAL unit 1048576 starts
}

TEST(StreamLimits, ALoweredCountOrMemoryLimitStopsTheSameStreamEarlier) {
  const auto data = many_nal_units(1000);
  EXPECT_TRUE(parse_all(data, Limits{}).ok());
  const Status count = parse_all(data, Limits{.max_count = 999});
  ASSERT_FALSE(count.ok());
  EXPECT_PRED2(contains, count.error().message, "count 1000 exceeds the limit of 999 entries");
  const Status memory = parse_all(data, Limits{.max_memory = 4096});
  ASSERT_FALSE(memory.ok());
  EXPECT_PRED2(contains, memory.error().message,
               "over the limit of 4096 bytes (4K) (raise it "
               "with --max-memory)");
}

TEST(StreamLimits, TheBudgetIsPerUnit) {
  // Two units that each need most of the budget parse: the first is released before the next.
  auto data = many_nal_units(1000);
  const auto second = many_nal_units(1000);
  data.insert(data.end(), second.begin() + 1, second.end());
  const uint64_t one_unit = 1024 * sizeof(VideoNalUnit) * 2;  // the buffers up to capacity 1024
  EXPECT_TRUE(parse_all(data, Limits{.max_memory = one_unit}).ok());
  EXPECT_FALSE(parse_all(data, Limits{.max_memory = one_unit / 2}).ok());
}

TEST(StreamLimits, PeakMemoryOfAHostileStreamStaysWithinTheLimits) {
  const uint64_t n = 4 * Limits{}.max_count;  // 25 MB of NAL units claiming 4M entries
  const auto data = many_nal_units(n);
  // Default limits: the count limit stops it; what is held is at most the buffers charged.
  const uint64_t charged = 2 * Limits{}.max_count * sizeof(VideoNalUnit);
  const uint64_t by_count = peak_growth([&] { EXPECT_FALSE(parse_all(data, Limits{}).ok()); });
  std::printf("peak growth, default limits: %llu bytes (charged bound %llu)\n",
              static_cast<unsigned long long>(by_count), static_cast<unsigned long long>(charged));
  // AddressSanitizer holds freed blocks in quarantine: the buffers the vector grew out of (at
  // most half the charged bound) stay counted in the peak.
  EXPECT_LT(by_count, (test::kSanitized ? charged + charged / 2 : charged) + (8u << 20));
  // A 16 MiB memory limit stops it sooner.
  const Limits small{.max_memory = 16u << 20};
  const uint64_t by_memory = peak_growth([&] { EXPECT_FALSE(parse_all(data, small).ok()); });
  std::printf("peak growth, --max-memory 16M: %llu bytes\n",
              static_cast<unsigned long long>(by_memory));
  EXPECT_LT(by_memory, small.max_memory + (8u << 20));
}

TEST(Limits, DescribeBytesGivesTheShortestSize) {
  EXPECT_EQ(describe_bytes(2147483648u), "2147483648 bytes (2G)");
  EXPECT_EQ(describe_bytes(268435456u), "268435456 bytes (256M)");
  EXPECT_EQ(describe_bytes(1536), "1536 bytes");
  EXPECT_EQ(describe_bytes(0), "0 bytes");
}

}  // namespace
}  // namespace v3c
