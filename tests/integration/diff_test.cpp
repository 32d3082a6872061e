// v3c diff, through the library and the command line, checked against facts found without it:
// the bytes of the files (the first differing bit), bits flipped at known places, and the unit
// sizes the MANIFEST lists.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "support/cli.hpp"
#include "support/streams.hpp"
#include "v3c/analyzer/stream_diff.hpp"

namespace v3c {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using analyzer::Difference;
using analyzer::DiffEvent;
using analyzer::DiffResult;

fs::path vdmc(const std::string& name) {
  return test::streams_dir() / "vdmc" / name / (name + ".vdmc");
}
fs::path vpcc(const std::string& name) { return test::streams_dir() / "vpcc" / (name + ".vpcc"); }

DiffResult diff(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                uint64_t max_differences = 20) {
  DiffResult r;
  analyzer::DiffOptions options;
  options.max_differences = max_differences;
  (void)analyzer::diff_streams(a, b, options, r);
  return r;
}

// The first bit at which two files differ, found from their bytes; nullopt when one is a
// prefix of the other.
std::optional<uint64_t> first_differing_bit(const std::vector<uint8_t>& a,
                                            const std::vector<uint8_t>& b) {
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (a[i] != b[i])
      return 8 * i + static_cast<uint64_t>(std::countl_zero(static_cast<uint8_t>(a[i] ^ b[i])));
  return std::nullopt;
}

bool covers(const DiffEvent& e, uint64_t bit) { return e.bit <= bit && bit < e.bit + e.len; }

// Bytes of the unit size fields: ssvh_unit_size_precision_bytes_minus1 + 1.
uint64_t size_field_bytes(const std::vector<uint8_t>& file) { return (file.at(0) >> 5) + 1u; }

// "VPS(44) AD(224) ..." of the MANIFEST's V-DMC table, by stream name.
std::map<std::string, std::map<std::string, uint64_t>> manifest_unit_sizes() {
  std::ifstream in(test::streams_dir() / "MANIFEST.md");
  std::map<std::string, std::map<std::string, uint64_t>> out;
  const std::regex row(R"(^\| (s\d+_\w+) \|.*\| ((?:[A-Z]+\(\d+\) ?)+) \|$)");
  const std::regex unit(R"(([A-Z]+)\((\d+)\))");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    const std::string units = m[2];
    for (auto it = std::sregex_iterator(units.begin(), units.end(), unit);
         it != std::sregex_iterator(); ++it)
      out[m[1]]["V3C_" + (*it)[1].str()] += std::stoull((*it)[2].str());
  }
  return out;
}

TEST(diff, EveryStreamEqualsItself) {
  V3C_REQUIRE_STREAMS();
  const auto streams = test::all_v3c_streams();
  ASSERT_GE(streams.size(), 15u);
  for (const auto& path : streams) {
    SCOPED_TRACE(path.string());
    const auto data = test::read_file(path);
    DiffResult r;
    ASSERT_TRUE(analyzer::diff_streams(data, data, {}, r).ok());
    EXPECT_TRUE(r.identical());
    EXPECT_FALSE(r.first_difference);
    EXPECT_EQ(r.differing_elements, 0u);
    EXPECT_GE(r.units_compared, 4u);
    EXPECT_EQ(r.units_compared, r.units_a);
    EXPECT_EQ(r.bits.a, 8 * data.size());
    EXPECT_TRUE(analyzer::differing_rows(r.by_structure).empty());
  }
}

TEST(diff, UnitTypeBitsAreTheManifestUnitSizes) {
  V3C_REQUIRE_STREAMS();
  const auto manifest = manifest_unit_sizes();
  ASSERT_EQ(manifest.size(), 13u);
  for (const auto& [name, sizes] : manifest) {
    SCOPED_TRACE(name);
    const auto data = test::read_file(vdmc(name));
    const DiffResult r = diff(data, data);
    const uint64_t field = size_field_bytes(data);
    ASSERT_EQ(r.by_unit_type.size(), sizes.size());
    for (const auto& [type, bytes] : sizes) {
      ASSERT_EQ(r.by_unit_type.count(type), 1u) << type;
      EXPECT_EQ(r.by_unit_type.at(type).a, 8 * (field + bytes)) << type;
    }
  }
  // V-PCC: the MANIFEST gives the VPS size (33 bytes) and 5-byte size fields; the units make
  // up the whole file after its 1-byte header.
  for (const char* name : {"bunny_vox9_AI_2f", "bunny_vox9_RA_4f"}) {
    SCOPED_TRACE(name);
    const auto data = test::read_file(vpcc(name));
    const DiffResult r = diff(data, data);
    ASSERT_EQ(size_field_bytes(data), 5u);
    EXPECT_EQ(r.by_unit_type.at("V3C_VPS").a, 8u * (5 + 33));
    uint64_t sum = 0;
    for (const auto& [type, bits] : r.by_unit_type) sum += bits.a;
    EXPECT_EQ(sum, 8 * (data.size() - 1));
    for (const char* type : {"V3C_AD", "V3C_OVD", "V3C_GVD", "V3C_AVD"})
      EXPECT_EQ(r.by_unit_type.count(type), 1u) << type;
  }
}

// When two files first differ at a bit both have, the first differing element is the one that
// holds that bit, in both files: everything before it was read from the same bits.
void expect_first_difference_at_first_differing_bit(const fs::path& pa, const fs::path& pb) {
  SCOPED_TRACE(pa.filename().string() + " vs " + pb.filename().string());
  const auto a = test::read_file(pa);
  const auto b = test::read_file(pb);
  const auto bit = first_differing_bit(a, b);
  ASSERT_TRUE(bit);
  const DiffResult r = diff(a, b);
  EXPECT_TRUE(r.complete());
  EXPECT_FALSE(r.identical());
  ASSERT_TRUE(r.first_difference);
  const Difference& d = *r.first_difference;
  ASSERT_EQ(d.kind, Difference::Kind::value) << d.path;
  EXPECT_TRUE(covers(*d.a, *bit)) << d.path << " A at " << d.a->bit << "+" << d.a->len
                                  << ", first differing bit " << *bit;
  EXPECT_TRUE(covers(*d.b, *bit)) << d.path << " B at " << d.b->bit << "+" << d.b->len
                                  << ", first differing bit " << *bit;
  EXPECT_GE(r.differing_units, 1u);
  EXPECT_EQ(r.bits.a, 8 * a.size());
  EXPECT_EQ(r.bits.b, 8 * b.size());
}

TEST(diff, FirstDifferenceHoldsTheFirstDifferingBit) {
  V3C_REQUIRE_STREAMS();
  expect_first_difference_at_first_differing_bit(vdmc("s9_ai_lod_patches"),
                                                 vdmc("s12_ai_lodquant_adaptive"));
  expect_first_difference_at_first_differing_bit(vpcc("bunny_vox9_AI_2f"),
                                                 vpcc("bunny_vox9_RA_4f"));
  // And for every other pair of neighbours in the list.
  const auto streams = test::all_v3c_streams();
  for (size_t i = 1; i < streams.size(); ++i)
    expect_first_difference_at_first_differing_bit(streams[i - 1], streams[i]);
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Whether bytes 0x00 0x00 0x03 (an emulation-prevention byte) start in bits [from, to) of `f`.
bool emulation_prevention_between(const std::vector<uint8_t>& f, uint64_t from, uint64_t to) {
  for (uint64_t i = from / 8; i + 2 < f.size() && i * 8 < to; ++i)
    if (f[i] == 0 && f[i + 1] == 0 && f[i + 2] == 3) return true;
  return false;
}

// One bit flipped at a time, all over a stream: the first difference holds that bit, in both
// files, except in the cases docs/diff.md lists, where it still never comes after the bit.
TEST(diff, EveryFlippedBitIsInTheFirstDifference) {
  V3C_REQUIRE_STREAMS();
  const auto a = test::read_file(vdmc("s13_ai_geometry_only"));
  uint64_t flips = 0, exceptions = 0, video_header_elements = 0;
  for (uint64_t bit = 3; bit < 8 * a.size(); bit += 61, ++flips) {
    auto b = a;
    b[bit / 8] = static_cast<uint8_t>(b[bit / 8] ^ (0x80u >> (bit % 8)));
    const DiffResult r = diff(a, b);
    ASSERT_TRUE(r.first_difference) << "bit " << bit;
    const Difference& d = *r.first_difference;
    ASSERT_TRUE(d.a) << "bit " << bit;
    if (d.kind == Difference::Kind::value && covers(*d.a, bit) && covers(*d.b, bit)) {
      // The video units' headers are compared element by element.
      if (d.path.find("slice_segment_header.") != std::string::npos ||
          d.path.find("seq_parameter_set_rbsp.") != std::string::npos)
        ++video_header_elements;
      continue;
    }
    ++exceptions;
    EXPECT_LE(d.a->bit, bit) << d.path;
    // The cases docs/diff.md lists: the VPS extension framing is chosen by looking ahead; an
    // element read across emulation-prevention bytes spans more bits of the file than its
    // length; a video NAL unit B cannot read stays payload bytes; else B cannot be parsed.
    const bool look_ahead = ends_with(d.path, "vps_extension_count");
    const bool across_epb =
        d.kind == Difference::Kind::value && emulation_prevention_between(a, d.a->bit, bit);
    const bool video_nal_as_bytes = d.kind == Difference::Kind::structure && d.b &&
                                    d.a->kind == DiffEvent::Kind::structure &&
                                    ends_with(d.b->path, ".nal_unit_payload") &&
                                    d.a->path.find(".nal_units[") != std::string::npos;
    EXPECT_TRUE(look_ahead || across_epb || video_nal_as_bytes || !r.complete())
        << "bit " << bit << ": " << d.path;
  }
  EXPECT_GT(flips, 800u);
  EXPECT_LT(exceptions, flips / 50);
  EXPECT_GT(video_header_elements, 0u);
}

TEST(diff, RealPairBitCosts) {
  V3C_REQUIRE_STREAMS();
  const auto a = test::read_file(vdmc("s9_ai_lod_patches"));
  const auto b = test::read_file(vdmc("s12_ai_lodquant_adaptive"));
  const DiffResult r = diff(a, b, 0);
  EXPECT_EQ(r.units_compared, 5u);
  EXPECT_EQ(r.differences.size(), r.differing_units);
  // MANIFEST: GVD 3104 and 8304 bytes, AVD 34083 and 34186, BMD 3258 in both.
  EXPECT_EQ(r.by_unit_type.at("V3C_GVD").a, 8u * (2 + 3104));
  EXPECT_EQ(r.by_unit_type.at("V3C_GVD").b, 8u * (2 + 8304));
  EXPECT_EQ(r.by_unit_type.at("V3C_AVD").delta(), 8 * (34186 - 34083));
  EXPECT_EQ(r.by_unit_type.at("V3C_BMD").delta(), 0);
  const auto rows = analyzer::differing_rows(r.by_unit_type);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().first, "V3C_GVD");
  for (size_t i = 1; i < rows.size(); ++i)
    EXPECT_GE(std::abs(rows[i - 1].second.delta()), std::abs(rows[i].second.delta()));
  EXPECT_EQ(r.bits.delta(), 8 * (static_cast<int64_t>(b.size()) - static_cast<int64_t>(a.size())));
}

TEST(diff, OneFlippedBitNamesItsElement) {
  V3C_REQUIRE_STREAMS();
  const auto a = test::read_file(vpcc("bunny_vox9_AI_2f"));
  // MANIFEST: 1-byte header, 5-byte size, 4-byte VPS unit header, then profile_tier_level:
  // tier(1) codec group(7) toolset(8) reconstruction(8) reserved(16) max decodes(4)
  // reserved(12), then ptl_level_idc = 30 at byte 17.
  const uint64_t byte = 1 + 5 + 4 + 7;
  ASSERT_EQ(a.at(byte), 30);
  auto b = a;
  b[byte] ^= 0x02;  // 30 -> 28
  const DiffResult r = diff(a, b);
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.differing_units, 1u);
  EXPECT_EQ(r.differing_elements, 1u);
  ASSERT_TRUE(r.first_difference);
  const Difference& d = *r.first_difference;
  EXPECT_EQ(d.kind, Difference::Kind::value);
  EXPECT_EQ(d.unit, 0u);
  EXPECT_EQ(d.type, "V3C_VPS");
  EXPECT_EQ(d.path, "units[0].v3c_parameter_set.profile_tier_level.ptl_level_idc");
  EXPECT_EQ(d.a->value, 30u);
  EXPECT_EQ(d.b->value, 28u);
  for (const DiffEvent* e : {&*d.a, &*d.b}) {
    EXPECT_EQ(e->bit, 8 * byte);
    EXPECT_EQ(e->len, 8u);
    EXPECT_EQ(e->desc, "u(8)");
  }
  EXPECT_EQ(r.by_unit_type.at("V3C_VPS").delta(), 0);
}

TEST(diff, OneFlippedBitInAVideoPayload) {
  V3C_REQUIRE_STREAMS();
  const auto a = test::read_file(vpcc("bunny_vox9_AI_2f"));
  auto b = a;
  b.back() ^= 0x10;  // inside the last HEVC NAL unit of the AVD unit
  const DiffResult r = diff(a, b);
  ASSERT_TRUE(r.first_difference);
  const Difference& d = *r.first_difference;
  EXPECT_EQ(d.kind, Difference::Kind::value);
  EXPECT_EQ(d.type, "V3C_AVD");
  EXPECT_EQ(d.differing_elements, 1u);
  EXPECT_EQ(d.a->desc, "b(8)");
  const uint64_t bit = 8 * (a.size() - 1) + 3;
  EXPECT_TRUE(covers(*d.a, bit));
  ASSERT_TRUE(d.first_differing_byte);
  EXPECT_EQ(d.a->bit / 8 + *d.first_differing_byte, a.size() - 1);
}

TEST(diff, UnitsOfOneStreamOnly) {
  V3C_REQUIRE_STREAMS();
  const auto a = test::read_file(vdmc("s13_ai_geometry_only"));
  // MANIFEST: 2-byte sizes; VPS(35) AD(175) BMD(3258) GVD(3105): B stops after the BMD unit.
  const size_t cut = 1 + (2 + 35) + (2 + 175) + (2 + 3258);
  const std::vector<uint8_t> b(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(cut));
  DiffResult r = diff(a, b);
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.units_compared, 3u);
  EXPECT_EQ(r.differing_units, 1u);
  ASSERT_TRUE(r.first_difference);
  EXPECT_EQ(r.first_difference->kind, Difference::Kind::only_in_a);
  EXPECT_EQ(r.first_difference->unit, 3u);
  EXPECT_EQ(r.first_difference->type, "V3C_GVD");
  ASSERT_TRUE(r.first_difference->a);
  EXPECT_FALSE(r.first_difference->b);
  // One file a prefix of the other: the difference starts where the shorter one ends.
  EXPECT_EQ(r.first_difference->a->bit, 8 * cut);
  EXPECT_EQ(r.by_unit_type.at("V3C_GVD").b, 0u);
  r = diff(b, a);
  ASSERT_TRUE(r.first_difference);
  EXPECT_EQ(r.first_difference->kind, Difference::Kind::only_in_b);
}

// The units of a stream file, each with its size field, from the MANIFEST's sizes.
std::vector<std::vector<uint8_t>> unit_bytes(const std::vector<uint8_t>& file,
                                             const std::vector<size_t>& sizes) {
  const size_t size_bytes = (file.at(0) >> 5) + 1u;
  std::vector<std::vector<uint8_t>> out;
  size_t at = 1;
  for (const size_t size : sizes) {
    out.emplace_back(file.begin() + static_cast<std::ptrdiff_t>(at),
                     file.begin() + static_cast<std::ptrdiff_t>(at + size_bytes + size));
    at += size_bytes + size;
  }
  EXPECT_EQ(at, file.size());
  return out;
}

std::vector<uint8_t> joined_units(const std::vector<uint8_t>& file,
                                  const std::vector<std::vector<uint8_t>>& units) {
  std::vector<uint8_t> out{file.at(0)};
  for (const auto& u : units) out.insert(out.end(), u.begin(), u.end());
  return out;
}

// Units pair by type, atlas, attribute and map, then order: a unit one stream lacks is the one
// difference (the units after it are compared with their counterparts, not shifted ones), and
// two units that trade places are one moved unit.
TEST(diff, UnitsPairByTypeThenOrder) {
  V3C_REQUIRE_STREAMS();
  // MANIFEST: s13's VPS(35) AD(175) BMD(3258) GVD(3105); B lacks the base-mesh unit.
  const auto a = test::read_file(vdmc("s13_ai_geometry_only"));
  auto units = unit_bytes(a, {35, 175, 3258, 3105});
  units.erase(units.begin() + 2);
  DiffResult r = diff(a, joined_units(a, units));
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.units_compared, 3u);
  EXPECT_EQ(r.differing_units, 1u);
  EXPECT_EQ(r.differing_elements, 1u);
  ASSERT_EQ(r.differences.size(), 1u);
  EXPECT_EQ(r.differences[0].kind, Difference::Kind::only_in_a);
  EXPECT_EQ(r.differences[0].type, "V3C_BMD");
  EXPECT_EQ(r.by_unit_type.at("V3C_GVD").a, r.by_unit_type.at("V3C_GVD").b);

  // MANIFEST: s1's VPS(44) AD(224) BMD(4329) GVD(4094) AVD(45647); B has AVD before GVD.
  const auto s1 = test::read_file(vdmc("s1_ai_gvd"));
  units = unit_bytes(s1, {44, 224, 4329, 4094, 45647});
  std::swap(units[3], units[4]);
  r = diff(s1, joined_units(s1, units));
  EXPECT_FALSE(r.identical());
  EXPECT_EQ(r.units_compared, 5u);
  ASSERT_EQ(r.differences.size(), 1u);
  EXPECT_EQ(r.differences[0].kind, Difference::Kind::moved);
  EXPECT_EQ(r.differences[0].unit, 4u);
  EXPECT_EQ(r.differences[0].unit_b, 3u);
  EXPECT_EQ(r.differences[0].type, "V3C_AVD");
}

// The offset of the header of NAL unit `k` of the NAL sample stream at byte `start`, walked
// from the bytes: a 1-byte ssnh header, then size fields and NAL units.
size_t nal_unit_header_offset(const std::vector<uint8_t>& file, size_t start, size_t k) {
  const size_t size_bytes = (file.at(start) >> 5) + 1u;
  size_t at = start + 1;
  for (size_t n = 0;; ++n) {
    uint64_t size = 0;
    for (size_t i = 0; i < size_bytes; ++i) size = (size << 8) | file.at(at + i);
    if (n == k) return at + size_bytes;
    at += size_bytes + size;
  }
}

TEST(diff, PathsPartAndTheNextUnitIsCompared) {
  V3C_REQUIRE_STREAMS();
  const auto a = test::read_file(vdmc("s13_ai_geometry_only"));
  // MANIFEST: 2-byte unit sizes, VPS(35) then the AD unit, its NAL sample stream after its
  // 4-byte header. Its last NAL unit (the fifth), an IDR_N_LP atlas tile layer (23), becomes
  // type 63 (unspecified), which is kept as bytes: A has a structure where B has an element.
  const size_t header = nal_unit_header_offset(a, 1 + (2 + 35) + 2 + 4, 4);
  ASSERT_EQ((a.at(header) >> 1) & 0x3f, 23);
  auto b = a;
  b[header] |= 0x7e;
  const DiffResult r = diff(a, b);
  EXPECT_TRUE(r.complete());
  ASSERT_TRUE(r.first_difference);
  const Difference& d = *r.first_difference;
  EXPECT_EQ(d.kind, Difference::Kind::value);
  EXPECT_EQ(d.unit, 1u);
  EXPECT_EQ(d.path, "units[1].nal_units[4].nal_unit_header.nal_unit_type");
  EXPECT_EQ(d.a->value, 23u);
  EXPECT_EQ(d.a->value_name, "NAL_IDR_N_LP");
  EXPECT_EQ(d.b->value, 63u);
  EXPECT_EQ(d.a->bit, 8 * header + 1);
  ASSERT_TRUE(d.divergence);
  EXPECT_EQ(d.divergence->a.kind, DiffEvent::Kind::structure);
  EXPECT_EQ(d.divergence->b.kind, DiffEvent::Kind::element);
  EXPECT_EQ(d.divergence->b.path, "units[1].nal_units[4].nal_unit_payload");
  EXPECT_EQ(d.divergence->b.bit, 8 * (header + 2));
  EXPECT_EQ(d.differing_elements, 2u);  // the type, and where the paths part
  // The units after it are compared, and equal.
  EXPECT_EQ(r.units_compared, 4u);
  EXPECT_EQ(r.differing_units, 1u);
  EXPECT_EQ(r.differing_elements, 2u);
  EXPECT_EQ(r.by_unit_type.at("V3C_AD").delta(), 0);
}

// Where the paths part inside a NAL unit, the comparison picks up again at the next NAL unit of
// both: tile layers 2 and 4 of s13's atlas unit made opaque (type 63) are two partings, and
// tile layer 3 between them is compared (equal).
TEST(diff, ComparisonResumesAtTheNextNalUnit) {
  V3C_REQUIRE_STREAMS();
  const auto a = test::read_file(vdmc("s13_ai_geometry_only"));
  auto b = a;
  for (const size_t k : {2u, 4u}) {
    const size_t header = nal_unit_header_offset(a, 1 + (2 + 35) + 2 + 4, k);
    ASSERT_EQ((a.at(header) >> 1) & 0x3f, 23);
    b[header] |= 0x7e;
  }
  const DiffResult r = diff(a, b);
  EXPECT_TRUE(r.complete());
  ASSERT_EQ(r.differences.size(), 1u);
  const Difference& d = r.differences[0];
  EXPECT_EQ(d.path, "units[1].nal_units[2].nal_unit_header.nal_unit_type");
  ASSERT_TRUE(d.divergence);
  EXPECT_EQ(d.divergence->b.path, "units[1].nal_units[2].nal_unit_payload");
  EXPECT_EQ(d.differing_elements, 4u);  // each type, and each parting
  // Tile layer 3 made opaque alone: a third parting, its neighbours' comparison unchanged.
  auto c = b;
  const size_t three = nal_unit_header_offset(a, 1 + (2 + 35) + 2 + 4, 3);
  c[three] |= 0x7e;
  EXPECT_EQ(diff(a, c).differences.at(0).differing_elements, 6u);
}

// ------------------------------------------------------------------------------ command line

using test::RunResult;
using test::slurp;

// `v3c diff ARGS`.
class diff_cli : public test::CliTest {
 protected:
  RunResult run(const std::string& args) const { return CliTest::run("diff " + args); }
};

TEST_F(diff_cli, UsageAndInputErrors) {
  EXPECT_EQ(run("").code, 1);
  EXPECT_EQ(run("a").code, 1);
  EXPECT_EQ(run("a b c").code, 1);
  EXPECT_EQ(run("--format xml a b").code, 1);
  EXPECT_EQ(run("--max-differences many a b").code, 1);
  EXPECT_EQ(run("--frobnicate a b").code, 1);
  const RunResult help = run("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--max-differences N"), std::string::npos);
  EXPECT_NE(help.out.find("4 the streams differ"), std::string::npos);
  const RunResult missing = run((dir_ / "absent.vdmc").string() + " " + (dir_ / "x").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("cannot open"), std::string::npos);
}

TEST_F(diff_cli, EveryStreamWithItselfIsOneLine) {
  V3C_REQUIRE_STREAMS();
  for (const auto& path : test::all_v3c_streams()) {
    SCOPED_TRACE(path.string());
    const RunResult r = run(path.string() + " " + path.string());
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("identical: ", 0), 0u) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;
  }
  const auto s13 = vdmc("s13_ai_geometry_only").string();
  const RunResult j = run("--format json " + s13 + " " + s13);
  ASSERT_EQ(j.code, 0);
  const Json doc = Json::parse(j.out);
  EXPECT_EQ(doc.at("identical"), true);
  EXPECT_TRUE(doc.at("first_difference").is_null());
  EXPECT_TRUE(doc.at("differences").empty());
  EXPECT_EQ(doc.at("bits").at("delta"), 0);
  EXPECT_TRUE(doc.at("by_structure").empty());
}

TEST_F(diff_cli, RealPairAsJson) {
  V3C_REQUIRE_STREAMS();
  const auto pa = vdmc("s9_ai_lod_patches"), pb = vdmc("s12_ai_lodquant_adaptive");
  const fs::path out = dir_ / "diff.json";
  const RunResult r =
      run("--format json -o " + out.string() + " " + pa.string() + " " + pb.string());
  ASSERT_EQ(r.code, 4) << r.err;
  EXPECT_TRUE(r.out.empty());
  const Json j = Json::parse(slurp(out));
  EXPECT_EQ(j.at("schema_version"), 2);
  EXPECT_EQ(j.at("a").at("file").at("name"), pa.string());
  EXPECT_EQ(j.at("a").at("file").at("size"), fs::file_size(pa));
  EXPECT_EQ(j.at("b").at("file").at("size"), fs::file_size(pb));
  EXPECT_EQ(j.at("identical"), false);
  EXPECT_EQ(j.at("complete"), true);
  EXPECT_EQ(j.at("units_compared"), 5);
  EXPECT_TRUE(j.at("differing_elements").is_number_unsigned());
  const auto a = test::read_file(pa), b = test::read_file(pb);
  const uint64_t bit = *first_differing_bit(a, b);
  const Json& first = j.at("first_difference");
  ASSERT_TRUE(first.is_object());
  EXPECT_EQ(first.at("kind"), "value");
  for (const char* side : {"a", "b"}) {
    const Json& e = first.at(side);
    EXPECT_EQ(e.at("path"), first.at("path"));
    EXPECT_LE(e.at("bit").get<uint64_t>(), bit);
    EXPECT_GT(e.at("bit").get<uint64_t>() + e.at("len").get<uint64_t>(), bit);
    EXPECT_EQ(e.at("byte").get<uint64_t>() * 8 + e.at("bit_in_byte").get<uint64_t>(),
              e.at("bit").get<uint64_t>());
  }
  EXPECT_EQ(j.at("differences").at(0), first);
  EXPECT_EQ(j.at("bits").at("a"), 8 * a.size());
  EXPECT_EQ(j.at("bits").at("b"), 8 * b.size());
  EXPECT_EQ(j.at("bits").at("delta"),
            8 * (static_cast<int64_t>(b.size()) - static_cast<int64_t>(a.size())));
  const Json& types = j.at("by_unit_type");
  ASSERT_FALSE(types.empty());
  EXPECT_EQ(types.at(0).at("unit_type"), "V3C_GVD");
  EXPECT_EQ(types.at(0).at("a"), 8 * (2 + 3104));
  EXPECT_EQ(types.at(0).at("b"), 8 * (2 + 8304));
  for (const Json& row : types) EXPECT_NE(row.at("unit_type"), "V3C_BMD");
  const Json& structures = j.at("by_structure");
  ASSERT_FALSE(structures.empty());
  for (size_t i = 0; i < structures.size(); ++i) {
    const Json& row = structures[i];
    EXPECT_EQ(row.at("delta").get<int64_t>(),
              row.at("b").get<int64_t>() - row.at("a").get<int64_t>());
    EXPECT_NE(row.at("delta"), 0);
    if (i > 0) {
      EXPECT_GE(std::abs(structures[i - 1].at("delta").get<int64_t>()),
                std::abs(row.at("delta").get<int64_t>()));
    }
  }
}

TEST_F(diff_cli, MaxDifferencesAndText) {
  V3C_REQUIRE_STREAMS();
  const auto pa = vpcc("bunny_vox9_AI_2f").string(), pb = vpcc("bunny_vox9_RA_4f").string();
  const Json all = Json::parse(run("--format json --max-differences 0 " + pa + " " + pb).out);
  const Json one = Json::parse(run("--format json --max-differences 1 " + pa + " " + pb).out);
  EXPECT_EQ(all.at("differences").size(), all.at("differing_units").get<size_t>());
  EXPECT_GT(all.at("differences").size(), 1u);
  EXPECT_EQ(one.at("differences").size(), 1u);
  EXPECT_EQ(one.at("differing_units"), all.at("differing_units"));
  const RunResult text = run(pa + " " + pb);
  EXPECT_EQ(text.code, 4);
  EXPECT_NE(text.out.find("first difference, in unit "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("bits by unit type"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("bits by structure"), std::string::npos) << text.out;
}

TEST_F(diff_cli, FlippedVpsBitInText) {
  V3C_REQUIRE_STREAMS();
  const auto pa = vpcc("bunny_vox9_AI_2f");
  auto b = test::read_file(pa);
  b[17] ^= 0x02;
  const RunResult r = run(pa.string() + " " + write_copy("flipped.vpcc", b).string());
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.out.find("units[0].v3c_parameter_set.profile_tier_level.ptl_level_idc"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("A: 30 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("B: 28 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("at 17.0, 8 bits"), std::string::npos) << r.out;
}

TEST_F(diff_cli, UnparsableStreamExitsWith3AndStillReports) {
  V3C_REQUIRE_STREAMS();
  const auto pa = vdmc("s13_ai_geometry_only");
  const auto a = test::read_file(pa);
  // Cut inside the BMD unit (unit 2): its size field runs past the end.
  const size_t cut = 1 + (2 + 35) + (2 + 175) + 100;
  const auto b = write_copy("cut.vdmc", {a.begin(), a.begin() + static_cast<std::ptrdiff_t>(cut)});
  const RunResult text = run(pa.string() + " " + b.string());
  EXPECT_EQ(text.code, 3);
  EXPECT_NE(text.err.find("stream B (" + b.string() + ") cannot be parsed"), std::string::npos)
      << text.err;
  EXPECT_NE(text.out.find("cannot be parsed"), std::string::npos) << text.out;
  const Json j = Json::parse(run("--format json " + pa.string() + " " + b.string()).out);
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("identical"), false);
  ASSERT_EQ(j.at("errors").size(), 1u);
  EXPECT_EQ(j.at("errors")[0].at("stream"), "b");
  EXPECT_EQ(j.at("units_compared"), 3);
  // Units 0 and 1 compared equal before the failure in unit 2.
  EXPECT_EQ(j.at("first_difference").at("unit"), 2);
  // MANIFEST: s13 has 4 units; the cut one is no unit of B.
  EXPECT_EQ(j.at("a").at("units"), 4);
  EXPECT_EQ(j.at("b").at("units"), 2);
  EXPECT_NE(text.out.find("(" + std::to_string(cut) + " bytes, 2 units)"), std::string::npos)
      << text.out;
}

}  // namespace
}  // namespace v3c
