// Every V3C stream in the external set: parses with no error diagnostic, and the Writer gives
// back the file byte for byte.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "support/streams.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/parser/stream_writer.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c {
namespace {

class EveryStream : public ::testing::TestWithParam<std::string> {};

std::vector<std::string> stream_names() {
  std::vector<std::string> names;
  for (const auto& p : test::all_v3c_streams()) names.push_back(p.string());
  if (names.empty()) names.push_back("none");  // one case, which skips
  return names;
}

std::string case_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = std::filesystem::path(info.param).stem().string();
  for (char& c : s)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

TEST_P(EveryStream, ParsesWithoutErrorAndRewritesByteForByte) {
  V3C_REQUIRE_STREAMS();
  const auto data = test::read_file(GetParam());
  ASSERT_FALSE(data.empty());
  DiagnosticCollector diags;
  StreamParser parser(data, ParseOptions{Depth::full}, &diags);
  ASSERT_TRUE(parser.read_header().ok());

  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  StreamWriter writer(out);
  ASSERT_TRUE(writer.write_header(parser.header()).ok());
  SampleStreamV3cUnit unit;
  Status st;
  size_t units = 0;
  std::vector<uint64_t> types;
  while (parser.next(unit, st)) {
    types.push_back(unit.unit.header.vuh_unit_type);
    ASSERT_TRUE(st.ok()) << st.describe();
    ASSERT_TRUE(unit.payload_status.ok()) << unit.payload_status.describe();
    const Status w = writer.write_unit(unit);
    ASSERT_TRUE(w.ok()) << "unit " << units << ": " << w.describe();
    ++units;
  }
  EXPECT_GE(units, 4u);
  // Two non-conformances of the encoders are expected, and nothing else anywhere:
  // - uvgVPCCenc 1.1.0 byte-aligns its ASPS without rbsp_trailing_bits when the last element
  //   ends on a byte boundary (its atlas_context.cpp writes uvg_bitstream_align there): exactly
  //   once in each V-PCC stream;
  // - the V-DMC test model writes its base-mesh and displacement NAL units without emulation
  //   prevention (no 0x03 insertion in its writers): every BMSPS of these streams holds five
  //   zero bytes in a row, so each stream has at least that warning, and only on BMD and ADD
  //   units.
  const bool vpcc = GetParam().find("/vpcc/") != std::string::npos;
  size_t trailing_bits = 0;
  size_t no_epb = 0;
  for (const auto& d : diags.kept()) {
    if (vpcc && d.code == "rbsp-trailing-bits-missing" &&
        d.path == "units[1].nal_units[0].atlas_sequence_parameter_set_rbsp") {
      ++trailing_bits;
      continue;
    }
    if (!vpcc && d.code == "emulation-prevention-missing" && d.severity == Severity::warning) {
      const size_t k = std::stoul(d.path.substr(6));  // "units[k]..."
      ASSERT_LT(k, types.size());
      EXPECT_TRUE(types[k] == V3C_BMD || types[k] == V3C_ADD) << d.path;
      ++no_epb;
      continue;
    }
    ADD_FAILURE() << to_string(d.severity) << " " << d.code << " at " << d.path << ": "
                  << d.message;
  }
  EXPECT_EQ(trailing_bits, vpcc ? 1u : 0u);
  if (!vpcc) {
    EXPECT_GE(no_epb, 1u);
  }

  std::vector<uint8_t> written(static_cast<size_t>(writer.bytes_written()));
  std::rewind(out);
  ASSERT_EQ(std::fread(written.data(), 1, written.size(), out), written.size());
  std::fclose(out);
  ASSERT_EQ(written.size(), data.size());
  EXPECT_TRUE(written == data) << "rewrite differs from the input";
}

INSTANTIATE_TEST_SUITE_P(Streams, EveryStream, ::testing::ValuesIn(stream_names()), case_name);

}  // namespace
}  // namespace v3c
