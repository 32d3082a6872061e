// Reader, Writer and Measurer on small hand-written descriptors: errors name the element and the
// position; reserved and fixed values raise diagnostics; inferred values are checked on writing.
#include <gtest/gtest.h>

#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {
namespace {

struct Small {
  uint8_t a = 0;
  uint32_t b = 0;
  int32_t c = 0;
  uint8_t reserved = 0;
  uint8_t inferred = 0;
  std::vector<uint16_t> list;
};

template <class V, class S>
Status small(V& v, S& s) {
  auto scope = v.scope("small", "test clause");
  TRY(v.u(3, "a", s.a));
  TRY(v.ue("b", s.b));
  TRY(v.se("c", s.c));
  TRY(v.reserved(4, "small_reserved_zero_4bits", s.reserved));
  TRY(v.infer("inferred", s.inferred, s.a + 1));
  TRY(v.resize(s.list, s.a, 8, "a"));
  for (size_t i = 0; i < s.list.size(); ++i) TRY(v.u(16, Name("list", i), s.list[i]));
  TRY(v.byte_alignment());
  return {};
}

std::vector<uint8_t> write_small(const Small& s) {
  BitWriter bw;
  Writer w(&bw);
  EXPECT_TRUE(small(w, s).ok());
  return bw.take();
}

TEST(Visitor, ReadWriteMeasureAgree) {
  Small s;
  s.a = 7;
  s.b = 4000000000u;
  s.c = -123456;
  s.inferred = 8;
  s.list = {0, 1, 65535, 2, 3, 4, 5};
  const auto bytes = write_small(s);
  Measurer m;
  ASSERT_TRUE(small(m, s).ok());
  EXPECT_EQ(m.bits(), bytes.size() * 8);

  BitReader br(bytes);
  PositionMap map;
  Reader r(br, map);
  Small back;
  ASSERT_TRUE(small(r, back).ok());
  EXPECT_EQ(back.a, 7);
  EXPECT_EQ(back.b, 4000000000u);
  EXPECT_EQ(back.c, -123456);
  EXPECT_EQ(back.inferred, 8);
  EXPECT_EQ(back.list, s.list);
  EXPECT_EQ(br.bits_left(), 0u);
  EXPECT_EQ(write_small(back), bytes);
}

TEST(Visitor, TruncationNamesElementPathAndPosition) {
  Small s;
  s.a = 2;
  s.inferred = 3;
  s.list = {0x1234, 0x5678};
  auto bytes = write_small(s);
  bytes.resize(bytes.size() - 1);  // list[1] loses its last bits
  BitReader br(bytes);
  PositionMap map;
  map.base_bit = 800;  // the structure starts at file byte 100
  Reader r(br, map);
  Small back;
  const Status st = small(r, back);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().path, "small");
  EXPECT_NE(st.error().message.find("list[1]"), std::string::npos) << st.error().message;
  EXPECT_NE(st.error().message.find("u(16)"), std::string::npos);
  EXPECT_EQ(st.error().bit, 800u + 3 + 1 + 1 + 4 + 16);
}

TEST(Visitor, AnExpGolombCodeOfMoreThan32LeadingZerosIsNamedSo) {
  // a = 0, then b: 40 zero bits and a 1, with bits enough after it for any suffix.
  std::vector<uint8_t> bytes(16, 0);
  bytes[5] = 0x10;  // bit 43: 3 bits of a, then 40 zeros
  BitReader br(bytes);
  PositionMap map;
  Reader r(br, map);
  Small back;
  const Status st = small(r, back);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("b ue(v) starts with more than 32 zero bits"),
            std::string::npos)
      << st.error().message;
  EXPECT_EQ(st.error().bit, 3u);
  // Cut inside the code: the end of the data.
  BitReader cut(std::span<const uint8_t>(bytes.data(), 3));
  Reader rc(cut, map);
  const Status st2 = small(rc, back);
  ASSERT_FALSE(st2.ok());
  EXPECT_NE(st2.error().message.find("unexpected end of data reading b ue(v)"), std::string::npos)
      << st2.error().message;
}

TEST(Visitor, AbsurdCountIsRejectedBeforeAllocation) {
  struct Counted {
    uint32_t n = 0;
    std::vector<uint64_t> v;
  };
  auto desc = [](auto& v, auto& s) -> Status {
    TRY(v.ue("n", s.n));
    return v.resize(s.v, s.n, 8, "n");
  };
  BitWriter bw;
  bw.write_ue(4000000000u);
  BitReader br(bw.buffer());
  PositionMap map;
  Reader r(br, map);
  Counted c;
  const Status st = desc(r, c);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("4000000000"), std::string::npos);
  EXPECT_TRUE(c.v.empty());
}

TEST(Visitor, ReservedAndFixedValuesAreDiagnostics) {
  Small s;
  s.reserved = 5;
  s.inferred = 1;
  const auto bytes = write_small(s);
  BitReader br(bytes);
  PositionMap map;
  DiagnosticCollector diags;
  Reader r(br, map, &diags);
  Small back;
  ASSERT_TRUE(small(r, back).ok());
  ASSERT_EQ(diags.kept().size(), 1u);
  EXPECT_EQ(diags.kept()[0].severity, Severity::warning);
  EXPECT_EQ(diags.kept()[0].code, "reserved-value");
  EXPECT_EQ(diags.kept()[0].clause, "test clause");
  EXPECT_EQ(back.reserved, 5);  // kept, so that rewriting is exact
  EXPECT_EQ(write_small(back), bytes);

  std::vector<uint8_t> bad = bytes;
  bad.back() = static_cast<uint8_t>(bad.back() ^ 0x01);  // break an alignment zero bit
  BitReader br2(bad);
  DiagnosticCollector diags2;
  Reader r2(br2, map, &diags2);
  ASSERT_TRUE(small(r2, back).ok());
  ASSERT_EQ(diags2.count(Severity::error), 1u);
  EXPECT_EQ(diags2.kept().back().code, "fixed-bit-mismatch");
}

TEST(Visitor, WriterChecksInferredValuesAndFieldWidths) {
  Small s;
  s.inferred = 9;  // a + 1 would be 1
  BitWriter bw;
  Writer w(&bw);
  EXPECT_FALSE(small(w, s).ok());
  s.inferred = 1;
  s.a = 8;  // does not fit u(3)
  s.inferred = 9;
  Writer w2(&bw);
  const Status st = small(w2, s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("does not fit in u(3)"), std::string::npos);
}

TEST(Visitor, EnterLeaveChecksSizes) {
  auto desc = [](auto& v, auto& s) -> Status {
    TRY(v.u(8, "size", s.first));
    Range r;
    TRY(v.enter(s.first, "the payload", r));
    TRY(v.u(8, "x", s.second));
    return v.leave(r);
  };
  std::pair<uint8_t, uint8_t> p{2, 7};
  BitWriter bw;
  Writer w(&bw);
  EXPECT_FALSE(desc(w, p).ok());  // says 2 bytes, writes 1
  p.first = 1;
  Writer w2(&bw);
  EXPECT_TRUE(desc(w2, p).ok());

  const std::vector<uint8_t> data{3, 7, 0};  // says 3 bytes, only 2 left
  BitReader br(data);
  PositionMap map;
  Reader r(br, map);
  std::pair<uint8_t, uint8_t> back;
  const Status st = desc(r, back);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("runs past the end"), std::string::npos);

  const std::vector<uint8_t> longer{2, 7, 9};  // one byte left unread: a diagnostic
  BitReader br2(longer);
  DiagnosticCollector diags;
  Reader r2(br2, map, &diags);
  ASSERT_TRUE(desc(r2, back).ok());
  EXPECT_EQ(diags.count(Severity::error), 1u);
  EXPECT_EQ(diags.kept()[0].code, "trailing-data");
  EXPECT_EQ(br2.bits_left(), 0u);
}

TEST(Visitor, BytesAreAViewWhenAlignedAndACopyOtherwise) {
  auto desc = [](auto& v, auto& s) -> Status {
    TRY(v.u(4, "pad", s.first));
    return v.bytes("data", s.second, 2);
  };
  std::pair<uint8_t, Bytes> p{0xA, Bytes(std::vector<uint8_t>{0x12, 0x34})};
  BitWriter bw;
  Writer w(&bw);
  ASSERT_TRUE(desc(w, p).ok());
  EXPECT_EQ(bw.buffer(), (std::vector<uint8_t>{0xA1, 0x23, 0x40}));
  BitReader br(bw.buffer());
  PositionMap map;
  Reader r(br, map);
  std::pair<uint8_t, Bytes> back;
  ASSERT_TRUE(desc(r, back).ok());
  EXPECT_EQ(back.second, p.second);
}

TEST(Visitor, MoreRbspDataDrivesAnOptionalTail) {
  struct Tail {
    uint8_t head = 0;
    bool has_tail = false;
    uint8_t tail = 0;
  };
  auto desc = [](auto& v, auto& s) -> Status {
    TRY(v.u(8, "head", s.head));
    if (v.more_rbsp_data(s.has_tail)) TRY(v.u(3, "tail", s.tail));
    return v.rbsp_trailing_bits();
  };
  for (bool with_tail : {false, true}) {
    Tail t{0x42, with_tail, 5};
    BitWriter bw;
    Writer w(&bw);
    ASSERT_TRUE(desc(w, t).ok());
    EXPECT_EQ(bw.buffer().size(), 2u);
    BitReader br(bw.buffer());
    PositionMap map;
    Reader r(br, map);
    Tail back;
    ASSERT_TRUE(desc(r, back).ok());
    EXPECT_EQ(back.has_tail, with_tail);
    EXPECT_EQ(back.tail, with_tail ? 5 : 0);
    EXPECT_EQ(br.bits_left(), 0u);
  }
}

}  // namespace
}  // namespace v3c
