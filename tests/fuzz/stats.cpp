// stats: a whole V3C sample stream through the bit allocation of `v3c stats`, then (for one
// input in eight) its JSON, text, CSV and HTML forms. Whatever the input, the bits must add up
// as on the real streams (tests/integration/stats_test.cpp): no more than the file has, every
// node of the roll-up the sum of its children, the frames and the bits outside them the total.
#include <cstdio>
#include <cstdlib>

#include "fuzz_main.hpp"
#include "fuzz_support.hpp"
#include "structure_mutation.hpp"
#include "v3c/analyzer/html_report.hpp"
#include "v3c/analyzer/stats_output.hpp"

namespace {

using v3c::analyzer::BitAllocation;
using v3c::analyzer::BitNode;

[[noreturn]] void does_not_add_up(const char* what, uint64_t got, uint64_t expected) {
  std::fprintf(stderr, "the bit allocation does not add up: %s is %llu, not %llu\n", what,
               static_cast<unsigned long long>(got), static_cast<unsigned long long>(expected));
  std::abort();
}

void check_node(const BitNode& node) {
  if (node.children.empty()) return;
  uint64_t sum = 0;
  for (const auto& c : node.children) {
    check_node(*c);
    sum += c->bits;
  }
  if (sum != node.bits) does_not_add_up(("the children of " + node.name).c_str(), sum, node.bits);
}

void check(const BitAllocation& a, uint64_t file_bytes) {
  const uint64_t total = a.total_bits();
  if (total > 8 * file_bytes) does_not_add_up("total_bits", total, 8 * file_bytes);
  if (a.tree().bits != total) does_not_add_up("the tree's bits", a.tree().bits, total);
  check_node(a.tree());
  uint64_t frames = a.non_frame_bits();
  for (const auto& f : a.frames()) frames += f.total();
  if (frames != total) does_not_add_up("the frames' bits with non_frame_bits", frames, total);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  BitAllocation allocation;
  (void)v3c::analyzer::analyze_stream(input, allocation);
  check(allocation, size);
  // The documents run code that does much the same whatever the input (names, numbers,
  // tables): they are made for one input in eight, as the JSON sink of v3c_stream is attached.
  if (!v3c::fuzz::one_in_eight(input)) return 0;
  static std::FILE* const null_file = std::fopen("/dev/null", "w");
  if (null_file) (void)v3c::analyzer::write_stats_json(allocation, "fuzz.v3c", null_file, false);
  (void)v3c::analyzer::stats_text(allocation, "fuzz.v3c");
  (void)v3c::analyzer::stats_csv(allocation);
  (void)v3c::analyzer::html_report(v3c::analyzer::stats_json(allocation, "fuzz.v3c"));
  return 0;
}

V3C_FUZZ_STRUCTURE_MUTATOR(v3c::fuzz::mutate_v3c_stream)
