// Round trips of hand-built structures: Writer, then Reader, then Writer again must give the
// same bits, and the Measurer must count what the Writer writes.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c::test {

// The buffers read back: a structure read keeps views into them (its Bytes), so they live as
// long as the test program.
std::vector<uint8_t>& keep(std::vector<uint8_t> bytes);

// `s` through the Writer; the Measurer counts the same bits.
template <class S, class D>
std::vector<uint8_t> write(const S& s, D desc) {
  BitWriter bw;
  Writer w(&bw);
  const Status st = desc(w, s);
  EXPECT_TRUE(st.ok()) << st.describe();
  Measurer m;
  EXPECT_TRUE(desc(m, s).ok());
  EXPECT_EQ(m.bits(), bw.position());
  return bw.take();
}

// Writes `s`, reads it back into `back` with no diagnostic of severity error and at most
// `padding_bits` left unread (a structure that ends mid-byte), writes that again: same bytes.
template <class S, class D>
S round_trip(const S& s, D desc, S back = S{}, uint64_t padding_bits = 0) {
  const auto& bytes = keep(write(s, desc));
  BitReader br(bytes);
  PositionMap map;
  DiagnosticCollector diags;
  Reader r(br, map, &diags);
  const Status st = desc(r, back);
  EXPECT_TRUE(st.ok()) << st.describe();
  EXPECT_LE(br.bits_left(), padding_bits);
  EXPECT_EQ(diags.count(Severity::error), 0u);
  EXPECT_EQ(write(back, desc), bytes);
  return back;
}

// Reads bytes that shall fail; the failure.
template <class S, class D>
Status read_failure(const std::vector<uint8_t>& bytes, D desc) {
  BitReader br(bytes);
  PositionMap map;
  Reader r(br, map);
  S back;
  return desc(r, back);
}

struct UnitRoundTrip {
  Sink* write_sink = nullptr;  // the first Writer's events
  Sink* read_sink = nullptr;   // the Reader's events
  // A diagnostic of the Reader that is expected (the others fail the test).
  std::function<bool(const Diagnostic&)> expected;
};

// A V3C unit with its sizes measured (finalize_sizes) through the Writer, the Reader and the
// Writer again, in a sample stream of 4-byte unit sizes: the same bytes, the payload parsed
// whole. The unit read back.
SampleStreamV3cUnit round_trip_unit(V3cUnit u, const UnitRoundTrip& how = {});

// A NAL unit of `type` holding `rbsp`, parsed.
NalUnit parsed_nal(uint8_t type, NalUnitRbsp rbsp);

}  // namespace v3c::test
