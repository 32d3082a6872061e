// The bundled example (streams/example/): the generator reproduces the committed stream, which
// parses with no diagnostic, rewrites byte for byte, and whose video unit converts back to the
// Annex-B texture it was made from.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "support/streams.hpp"
#include "v3c/parser/annexb.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;
const fs::path kExample = fs::path(V3C_SOURCE_DIR) / "streams" / "example" / "example.v3c";
const fs::path kTexture = fs::path(V3C_SOURCE_DIR) / "streams" / "example" / "texture.h265";

TEST(Example, GeneratorReproducesTheCommittedStream) {
  const fs::path out = fs::temp_directory_path() / ("v3c_example_" + std::to_string(::getpid()));
  const std::string cmd = std::string(V3C_BINARY_DIR) + "/streams/v3c_make_example " +
                          kTexture.string() + " " + out.string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  EXPECT_EQ(test::read_file(out), test::read_file(kExample))
      << "streams/example/example.v3c is stale: run scripts/make-example.sh";
  fs::remove(out);
}

TEST(Example, ParsesCleanlyAndHoldsTheTexture) {
  const auto data = test::read_file(kExample);
  ASSERT_FALSE(data.empty());
  DiagnosticCollector diags;
  StreamParser parser(data, ParseOptions{Depth::full}, &diags);
  ASSERT_TRUE(parser.read_header().ok());
  std::vector<uint8_t> types;
  SampleStreamV3cUnit u;
  Status st;
  std::vector<uint8_t> annex_b;
  while (parser.next(u, st)) {
    ASSERT_TRUE(st.ok() && u.payload_status.ok());
    types.push_back(u.unit.header.vuh_unit_type);
    if (u.unit.header.vuh_unit_type == V3C_AVD) annex_b = to_annex_b(u.unit.video);
  }
  EXPECT_EQ(types, (std::vector<uint8_t>{V3C_VPS, V3C_AD, V3C_BMD, V3C_AVD}));
  EXPECT_EQ(diags.total(), 0u);
  // x265 writes 4-byte start codes before parameter sets and 3-byte ones elsewhere; ours are
  // all 4 bytes. Compare with every 3-byte start code of the original widened.
  auto original = test::read_file(kTexture);
  std::vector<uint8_t> widened;
  for (size_t i = 0; i < original.size(); ++i) {
    const bool three = i + 2 < original.size() && original[i] == 0 && original[i + 1] == 0 &&
                       original[i + 2] == 1 && (i == 0 || original[i - 1] != 0);
    if (three) widened.push_back(0);
    widened.push_back(original[i]);
  }
  EXPECT_EQ(annex_b, widened);
}

}  // namespace
}  // namespace v3c
