#include "support/round_trip.hpp"

#include <deque>

#include "v3c/parser/stream_writer.hpp"

namespace v3c::test {

std::vector<uint8_t>& keep(std::vector<uint8_t> bytes) {
  static std::deque<std::vector<uint8_t>> buffers;
  return buffers.emplace_back(std::move(bytes));
}

NalUnit parsed_nal(uint8_t type, NalUnitRbsp rbsp) {
  NalUnit n;
  n.header.nal_unit_type = type;
  n.header.nal_temporal_id_plus1 = 1;
  n.rbsp_parsed = true;
  n.structure = std::move(rbsp);
  return n;
}

namespace {

// Records the diagnostics and passes every event on.
class Checked final : public Sink {
 public:
  explicit Checked(Sink* next) : next_(next) {}
  void begin(const Name& n) override {
    if (next_) next_->begin(n);
  }
  void end() override {
    if (next_) next_->end();
  }
  void element(const Element& e) override {
    if (next_) next_->element(e);
  }
  void diagnostic(const Diagnostic& d) override {
    diags.push_back(d);
    if (next_) next_->diagnostic(d);
  }
  void attribute(std::string_view k, uint64_t v) override {
    if (next_) next_->attribute(k, v);
  }
  void attribute(std::string_view k, std::string_view v) override {
    if (next_) next_->attribute(k, v);
  }
  std::vector<Diagnostic> diags;

 private:
  Sink* next_;
};

}  // namespace

SampleStreamV3cUnit round_trip_unit(V3cUnit u, const UnitRoundTrip& how) {
  SampleStreamV3cHeader h;
  h.ssvh_unit_size_precision_bytes_minus1 = 3;
  SampleStreamV3cUnit s;
  s.unit = std::move(u);
  {
    ParameterSetStore size_sets;
    const Status fs = finalize_sizes(s, &size_sets);
    EXPECT_TRUE(fs.ok()) << fs.describe();
  }
  ParameterSetStore write_sets;
  UnitContext write_ctx;
  write_ctx.parameter_sets = &write_sets;
  BitWriter bw;
  Writer w(&bw, 0, how.write_sink);
  const Status ws = sample_stream_v3c_unit(w, s, h, write_ctx);
  EXPECT_TRUE(ws.ok()) << ws.describe();
  const auto& bytes = keep(bw.take());

  BitReader br(bytes);
  PositionMap map;
  Checked sink(how.read_sink);
  Reader r(br, map, &sink);
  ParameterSetStore read_sets;
  UnitContext read_ctx;
  read_ctx.parameter_sets = &read_sets;
  SampleStreamV3cUnit back;
  EXPECT_TRUE(sample_stream_v3c_unit(r, back, h, read_ctx).ok());
  EXPECT_TRUE(back.payload_status.ok()) << back.payload_status.describe();
  EXPECT_EQ(br.bits_left(), 0u);
  for (const Diagnostic& d : sink.diags)
    if (!how.expected || !how.expected(d))
      ADD_FAILURE() << d.code << " " << d.path << ": " << d.message;

  ParameterSetStore again_sets;
  UnitContext again_ctx;
  again_ctx.parameter_sets = &again_sets;
  BitWriter bw2;
  Writer w2(&bw2);
  const Status ws2 = sample_stream_v3c_unit(w2, back, h, again_ctx);
  EXPECT_TRUE(ws2.ok()) << ws2.describe();
  EXPECT_EQ(bw2.buffer(), bytes);
  return back;
}

}  // namespace v3c::test
