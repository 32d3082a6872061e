// A real stream cut at every byte offset (every fifth under AddressSanitizer, and all next to a
// unit boundary): an error (never a crash), except where the cut falls between two units, where
// what is left is a valid, shorter stream.
#include <gtest/gtest.h>

#include <set>

#include "support/sanitizer.hpp"
#include "support/streams.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c {
namespace {

struct Outcome {
  bool ok = true;
  size_t units = 0;
};

Outcome parse(std::span<const uint8_t> data) {
  Outcome o;
  StreamParser parser(data, ParseOptions{Depth::full});
  if (!parser.read_header().ok()) return {false, 0};
  SampleStreamV3cUnit u;
  Status st;
  while (parser.next(u, st)) {
    ++o.units;
    if (!st.ok() || !u.payload_status.ok()) o.ok = false;
    if (!st.ok()) break;
  }
  return o;
}

void check_every_cut(const std::filesystem::path& file) {
  const auto data = test::read_file(file);
  ASSERT_FALSE(data.empty());
  // Unit boundaries, from a full parse.
  std::set<size_t> boundaries{1};
  {
    StreamParser parser(data, ParseOptions{Depth::full});
    ASSERT_TRUE(parser.read_header().ok());
    SampleStreamV3cUnit u;
    Status st;
    while (parser.next(u, st)) boundaries.insert(static_cast<size_t>(parser.position()));
  }
  for (size_t cut = 0; cut < data.size(); ++cut) {
    // Under the sanitizers (five to ten times slower) every fifth cut and those next to a unit
    // boundary: the CI stage has 30 minutes.
    const bool near_boundary = boundaries.count(cut) || boundaries.count(cut + 1) ||
                               (cut > 0 && boundaries.count(cut - 1));
    if (test::kSanitized && cut % 5 != 0 && !near_boundary) continue;
    const Outcome o = parse(std::span<const uint8_t>(data.data(), cut));
    if (boundaries.count(cut)) {
      EXPECT_TRUE(o.ok) << file.filename() << " cut at unit boundary " << cut;
    } else {
      EXPECT_FALSE(o.ok) << file.filename() << " cut at " << cut << " parsed without error";
    }
  }
}

TEST(Truncation, VpccStreamAtEveryByte) {
  V3C_REQUIRE_STREAMS();
  check_every_cut(test::streams_dir() / "vpcc" / "bunny_vox9_AI_2f.vpcc");
}

TEST(Truncation, VdmcStreamsAtEveryByte) {
  V3C_REQUIRE_STREAMS();
  check_every_cut(test::streams_dir() / "vdmc" / "s13_ai_geometry_only" /
                  "s13_ai_geometry_only.vdmc");
  check_every_cut(test::streams_dir() / "vdmc" / "s8_ai_packed_video" / "s8_ai_packed_video.vdmc");
}

}  // namespace
}  // namespace v3c
