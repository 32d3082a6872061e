// Honest verdicts and bounded reports: a stream that is not valid says so (on standard error,
// and with --strict in the exit code), whole-stream requirements are checked, and no input makes
// a report much larger than itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "support/cli.hpp"
#include "support/streams.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using test::RunResult;

fs::path vpcc_ai() { return test::streams_dir() / "vpcc" / "bunny_vox9_AI_2f.vpcc"; }
fs::path vdmc(const std::string& name) {
  return test::streams_dir() / "vdmc" / name / (name + ".vdmc");
}

size_t lines(const std::string& s) {
  return static_cast<size_t>(std::count(s.begin(), s.end(), '\n'));
}
size_t count_of(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

class Verdicts : public test::CliTest {};

TEST_F(Verdicts, AHeaderWithNoUnitIsNotAStream) {
  const fs::path one = write_copy("one.v3c", {0x40});
  const RunResult r = run("parse " + one.string());
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.err.find("[no-v3c-unit]"), std::string::npos) << r.err;
  const RunResult strict = run("parse --strict " + one.string());
  EXPECT_EQ(strict.code, 3);
  EXPECT_NE(strict.err.find("has no V3C unit"), std::string::npos) << strict.err;
}

TEST_F(Verdicts, AStreamCutAtAUnitBoundaryLacksWhatItsVpsAnnounces) {
  V3C_REQUIRE_STREAMS();
  // MANIFEST: s1's units are VPS(44) AD(224) BMD(4329) GVD(4094) AVD(45647) behind a 1-byte
  // header, with 2-byte unit sizes; the cut keeps every unit but the AVD.
  const uint64_t cut_at = 1 + (2 + 44) + (2 + 224) + (2 + 4329) + (2 + 4094);
  auto data = test::read_file(vdmc("s1_ai_gvd"));
  data.resize(cut_at);
  const fs::path cut = write_copy("cut.vdmc", data);
  const RunResult r = run("parse --strict " + cut.string());
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("no V3C_AVD unit of attribute 0"), std::string::npos) << r.err;
  const Json j = Json::parse(r.out);
  size_t missing = 0;
  for (const Json& d : j.at("diagnostics")) {
    if (d.at("code") != "component-missing") continue;
    ++missing;
    EXPECT_EQ(d.at("byte"), cut_at);
    EXPECT_EQ(d.at("path"), "");
  }
  EXPECT_EQ(missing, 1u);
  EXPECT_EQ(j.at("units").size(), 4u);
}

TEST_F(Verdicts, EveryRealStreamHasWhatItsVpsAnnounces) {
  V3C_REQUIRE_STREAMS();
  const auto streams = test::all_v3c_streams();
  ASSERT_GE(streams.size(), 22u);
  for (const fs::path& s : streams) {
    const RunResult r = run("parse --depth units -o /dev/null " + s.string());
    EXPECT_EQ(r.err.find("component-missing"), std::string::npos) << s << "\n" << r.err;
  }
}

TEST_F(Verdicts, ErrorsGoToStandardErrorAndStrictListsThem) {
  V3C_REQUIRE_STREAMS();
  // MANIFEST: the V-PCC streams' ASPS lacks its trailing bits, a real non-conformance.
  const RunResult r = run("parse -o /dev/null " + vpcc_ai().string());
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.err.find("[rbsp-trailing-bits-missing]"), std::string::npos) << r.err;
  const RunResult strict = run("parse --strict -o /dev/null " + vpcc_ai().string());
  EXPECT_EQ(strict.code, 3);
  EXPECT_NE(strict.err.find("atlas_sequence_parameter_set_rbsp"), std::string::npos) << strict.err;
  EXPECT_NE(strict.err.find("not valid"), std::string::npos) << strict.err;

  // s13's only diagnostic is a warning (its base-mesh NAL unit lacks emulation prevention):
  // printed with -v only.
  const RunResult quiet = run("parse -o /dev/null " + vdmc("s13_ai_geometry_only").string());
  EXPECT_EQ(quiet.code, 0);
  EXPECT_EQ(quiet.err, "");
  const RunResult verbose = run("parse -v -o /dev/null " + vdmc("s13_ai_geometry_only").string());
  EXPECT_EQ(verbose.code, 0);
  EXPECT_NE(verbose.err.find("warning:"), std::string::npos);
  EXPECT_NE(verbose.err.find("[emulation-prevention-missing]"), std::string::npos);
}

TEST_F(Verdicts, ZerosAndNoiseGiveBoundedReports) {
  const size_t size = size_t{1} << 20;
  std::vector<uint8_t> noise(size);
  std::mt19937 rng(7);
  for (auto& b : noise) b = static_cast<uint8_t>(rng());
  const fs::path zeros = write_copy("zeros.v3c", std::vector<uint8_t>(size, 0));
  const fs::path random = write_copy("noise.v3c", noise);
  for (const fs::path& in : {zeros, random}) {
    for (const std::string command :
         {"parse", "parse --format ndjson", "parse --format text", "stats --format json"}) {
      const RunResult r = run(command + " " + in.string());
      EXPECT_EQ(r.code, 3) << command << " " << in;
      EXPECT_LT(r.out.size(), 64u << 10) << command << " " << in;
      EXPECT_LE(lines(r.err), 12u) << command << " " << in << "\n" << r.err;
    }
  }
  // Each byte of zeros frames a unit of 0 bytes: after 8 in a row the framing is taken as lost.
  const Json j = Json::parse(run("parse " + zeros.string()).out);
  EXPECT_EQ(j.at("units").size(), 8u);
  EXPECT_NE(j.at("error").at("message").get<std::string>().find("in a row"), std::string::npos);
}

TEST_F(Verdicts, AFileOfAnotherFormatGetsOneErrorNamingIt) {
  V3C_REQUIRE_STREAMS();
  // An ISOBMFF file begins with the size and type of its ftyp box.
  const fs::path mp4 =
      write_copy("clip.mp4", {0, 0, 0, 0x18, 'f', 't', 'y', 'p', 'i', 's', 'o', 'm',
                              0, 0, 2, 0,    'i', 's', 'o', 'm', 'm', 'p', '4', '1'});
  const std::vector<std::pair<fs::path, std::string>> cases = {
      {test::streams_dir() / "hevc" / "girlshy.h265", "Annex-B byte stream"},
      {test::streams_dir() / "draco" / "car.drc", "Draco file"},
      {mp4, "ISOBMFF"},
  };
  for (const auto& [file, what] : cases) {
    for (const std::string& command :
         std::vector<std::string>{"parse", "stats", "rewrite -o " + (dir_ / "x").string()}) {
      const RunResult r = run(command + " " + file.string());
      EXPECT_EQ(r.code, 3) << command << " " << file;
      EXPECT_EQ(count_of(r.err, "error:"), 1u) << command << " " << file << "\n" << r.err;
      EXPECT_NE(r.err.find(what), std::string::npos) << command << " " << file << "\n" << r.err;
    }
  }
}

TEST_F(Verdicts, CheckGivesOneVerdictAFile) {
  V3C_REQUIRE_STREAMS();
  const std::string s1 = vdmc("s1_ai_gvd").string();
  const RunResult valid = run("check " + s1);
  EXPECT_EQ(valid.code, 0) << valid.err;
  EXPECT_EQ(valid.out, s1 + ": valid (5 units, 1 warning)\n");  // MANIFEST: s1 has 5 units

  const fs::path one = write_copy("one.v3c", {0x40});
  const fs::path absent = dir_ / "absent.v3c";
  const RunResult mixed = run("check " + s1 + " " + vpcc_ai().string() + " " + one.string());
  EXPECT_EQ(mixed.code, 3);
  EXPECT_NE(mixed.out.find(vpcc_ai().string() + ": not valid: 1 error"), std::string::npos)
      << mixed.out;
  EXPECT_NE(mixed.out.find("[rbsp-trailing-bits-missing]"), std::string::npos);
  EXPECT_NE(mixed.out.find("[no-v3c-unit]"), std::string::npos);
  EXPECT_EQ(run("check " + s1 + " " + absent.string()).code, 2);

  const RunResult json = run("check --format json " + s1 + " " + vpcc_ai().string());
  EXPECT_EQ(json.code, 3);
  const Json j = Json::parse(json.out);
  ASSERT_EQ(j.at("files").size(), 2u);
  EXPECT_EQ(j.at("files")[0].at("valid"), true);
  EXPECT_EQ(j.at("files")[0].at("units"), 5);
  EXPECT_EQ(j.at("files")[1].at("valid"), false);
  EXPECT_EQ(j.at("files")[1].at("first_errors")[0].at("code"), "rbsp-trailing-bits-missing");
  EXPECT_EQ(run("help check").out, run("check --help").out);
}

TEST_F(Verdicts, StatsSaysWhetherTheParseWasCompleteAndWhatItSaw) {
  V3C_REQUIRE_STREAMS();
  const Json whole = Json::parse(run("stats --format json " + vpcc_ai().string()).out);
  EXPECT_EQ(whole.at("parse").at("complete"), true);
  EXPECT_EQ(whole.at("parse").at("errors"), 1);  // the ASPS without trailing bits (MANIFEST)
  auto data = test::read_file(vdmc("s1_ai_gvd"));
  data.resize(20000);  // inside the AVD unit
  const fs::path cut = write_copy("cut.vdmc", data);
  const RunResult r = run("stats --format json " + cut.string());
  EXPECT_EQ(r.code, 3);
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j.at("parse").at("complete"), false);
  EXPECT_EQ(j.at("parse").at("warnings"), 1);  // s1's base mesh without emulation prevention
}

TEST_F(Verdicts, ADiagnosticRepeatedIsListedAHundredTimesAndCounted) {
  V3C_REQUIRE_STREAMS();
  // The V-PCC stream with its VPS and AD units 150 times, then its video units: 150 ASPSs
  // without trailing bits. MANIFEST: 5-byte unit sizes, the VPS and AD units first.
  const auto one = test::read_file(vpcc_ai());
  const auto unit_end = [&](size_t at) {
    uint64_t size = 0;
    for (size_t i = 0; i < 5; ++i) size = size << 8 | one.at(at + i);
    return at + 5 + size;
  };
  const size_t atlas_end = unit_end(unit_end(1));
  std::vector<uint8_t> many(one.begin(), one.begin() + 1);
  const auto atlas = one.begin() + static_cast<ptrdiff_t>(atlas_end);
  for (int k = 0; k < 150; ++k) many.insert(many.end(), one.begin() + 1, atlas);
  many.insert(many.end(), one.begin() + static_cast<ptrdiff_t>(atlas_end), one.end());
  const fs::path in = write_copy("many.vpcc", many);

  const RunResult r = run("parse " + in.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  size_t listed = 0;
  for (const Json& d : j.at("diagnostics")) listed += d.at("code") == "rbsp-trailing-bits-missing";
  EXPECT_EQ(listed, 100u);
  EXPECT_EQ(j.at("summary").at("errors"), 150);
  EXPECT_EQ(j.at("summary").at("diagnostics_not_listed"), 50);
  EXPECT_EQ(count_of(r.err, "[rbsp-trailing-bits-missing]"), 20u);
  EXPECT_NE(r.err.find("and 130 more error diagnostics"), std::string::npos) << r.err;

  const RunResult nd = run("parse --format ndjson " + in.string());
  EXPECT_EQ(count_of(nd.out, "\"rbsp-trailing-bits-missing\""), 100u);
  const RunResult text = run("parse --format text " + in.string());
  EXPECT_EQ(count_of(text.out, "rbsp-trailing-bits-missing"), 101u);  // and the last line's
  EXPECT_NE(text.out.find("50 diagnostics not listed"), std::string::npos);
}

}  // namespace
}  // namespace v3c
