// The v3c command line: exit codes, and the JSON, NDJSON and text it prints, on real streams and
// on damaged copies of them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "support/archive.hpp"
#include "support/assemble.hpp"
#include "support/cli.hpp"
#include "support/ply.hpp"
#include "support/streams.hpp"
#include "v3c/decoder/md5.hpp"
#include "v3c/decoder/video/png_writer.hpp"
#include "v3c/decoder/video/yuv_to_rgb.hpp"

namespace v3c {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

using test::RunResult;
using test::slurp;

class Cli : public test::CliTest {
 protected:
  static fs::path s13() {
    return test::streams_dir() / "vdmc" / "s13_ai_geometry_only" / "s13_ai_geometry_only.vdmc";
  }
};

TEST_F(Cli, UsageErrorsExitWith1) {
  EXPECT_EQ(run("").code, 1);
  EXPECT_EQ(run("frobnicate").code, 1);
  EXPECT_EQ(run("parse").code, 1);
  EXPECT_EQ(run("parse --format xml x").code, 1);
  EXPECT_EQ(run("parse --depth deep x").code, 1);
  EXPECT_EQ(run("rewrite x").code, 1);
  const RunResult help = run("parse --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--depth units|nal|full"), std::string::npos);
  EXPECT_EQ(run("--help").code, 0);
}

TEST_F(Cli, OptionsThatDoNotGoTogetherAreUsageErrors) {
  const std::string example = (fs::path(V3C_SOURCE_DIR) / "streams/example/example.v3c").string();
  EXPECT_EQ(run("parse --compact --format text " + example).code, 1);
  EXPECT_EQ(run("parse --compact --format ndjson " + example).code, 1);
  EXPECT_EQ(run("parse --compact --select '**' " + example).code, 1);
  EXPECT_EQ(run("stats --compact --format csv " + example).code, 1);
  EXPECT_EQ(run("parse --compact " + example + " -o " + (dir_ / "c.json").string()).code, 0);
}

TEST_F(Cli, UnitNamesTakeAnyCaseAndHelpTakesACommand) {
  const std::string example = (fs::path(V3C_SOURCE_DIR) / "streams/example/example.v3c").string();
  const RunResult upper = run("extract " + example + " --unit AVD -o " + (dir_ / "a").string());
  EXPECT_EQ(upper.code, 0) << upper.err;
  const RunResult lower = run("extract " + example + " --unit avd -o " + (dir_ / "b").string());
  EXPECT_EQ(lower.code, 0) << lower.err;
  EXPECT_EQ(slurp(dir_ / "a"), slurp(dir_ / "b"));
  EXPECT_EQ(run("help stats").out, run("stats --help").out);
  const RunResult version = run("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_NE(version.out.find("libavcodec "), std::string::npos) << version.out;
  EXPECT_NE(version.out.find("OpenImageIO "), std::string::npos) << version.out;
  // libdraco's, as the Debian package installed says (its upstream version).
  EXPECT_TRUE(std::regex_search(version.out, std::regex("\nlibdraco [0-9]+\\.[0-9]+\\.[0-9]+\n")))
      << version.out;
  std::string package;
  if (std::FILE* p = ::popen(
          "dpkg-query -W -f='${Version}' libdraco-dev 2>/dev/null | sed 's/[+-].*//'", "r")) {
    char buffer[64];
    while (std::fgets(buffer, sizeof buffer, p)) package += buffer;
    ::pclose(p);
  }
  if (!package.empty()) {
    EXPECT_NE(version.out.find("libdraco " + package + "\n"), std::string::npos)
        << version.out << " against the package's " << package;
  }
}

TEST_F(Cli, ADashReadsStandardInputFromAPipeOrAFile) {
  const std::string example = (fs::path(V3C_SOURCE_DIR) / "streams/example/example.v3c").string();
  const std::string piped =
      "cat " + example + " | " + V3C_CLI_PATH + " check - > " + (dir_ / "piped").string();
  const int status = std::system(piped.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 0) << piped;
  EXPECT_NE(slurp(dir_ / "piped").find("standard input: valid"), std::string::npos);
  const RunResult redirected = run("check - < " + example);
  EXPECT_EQ(redirected.code, 0) << redirected.err;
  const fs::path out = dir_ / "rw.v3c";
  const RunResult rw = run("rewrite - -o " + out.string() + " < " + example);
  ASSERT_EQ(rw.code, 0) << rw.err;
  EXPECT_EQ(slurp(out), slurp(example));
  const RunResult json = run("parse - < " + example);
  ASSERT_EQ(json.code, 0) << json.err;
  EXPECT_EQ(Json::parse(json.out).at("file").at("name"), "standard input");
}

// In each command's --help, every option's description starts in one column, and no line is
// wider than 100 characters.
TEST_F(Cli, HelpOptionsAreAligned) {
  const std::regex option(R"(^  -\S*(?: \S+)*?  +\S)");
  for (const char* command : {"parse", "rewrite", "extract", "decode", "stats", "diff", "check"}) {
    const RunResult r = run(std::string(command) + " --help");
    ASSERT_EQ(r.code, 0) << command;
    std::istringstream in(r.out);
    std::set<size_t> columns;
    for (std::string line; std::getline(in, line);) {
      EXPECT_LE(line.size(), 100u) << command << ": " << line;
      std::smatch m;
      if (std::regex_search(line, m, option)) columns.insert(static_cast<size_t>(m.length(0)) - 1);
    }
    EXPECT_EQ(columns.size(), 1u) << command;
  }
}

// s11 cut two thirds into its attribute video unit (its last): extract writes the whole NAL
// units before the cut, decode decodes the access units before the last one that the cut may
// have left incomplete, and both say what was lost.
TEST_F(Cli, ACutVideoUnitKeepsWhatSurvivesOfIt) {
  V3C_REQUIRE_STREAMS();
  const fs::path s11 = test::streams_dir() / "vdmc" / "s11_ra_inter_gvd" / "s11_ra_inter_gvd.vdmc";
  const auto data = test::read_file(s11);
  // The units' framing, walked here: a 1-byte header, then sizes of its precision.
  const unsigned size_bytes = (data[0] >> 5) + 1u;
  std::vector<size_t> starts;  // of each unit's header
  for (size_t at = 1; at + size_bytes <= data.size();) {
    uint64_t size = 0;
    for (unsigned i = 0; i < size_bytes; ++i) size = size << 8 | data[at + i];
    starts.push_back(at + size_bytes);
    at += size_bytes + size;
  }
  ASSERT_EQ(starts.size(), 5u);  // MANIFEST: VPS AD BMD GVD AVD
  const size_t avd = starts[4];
  const size_t cut_at = avd + (data.size() - avd) * 2 / 3;
  // The whole NAL units (4-byte lengths) of the AVD payload before the cut.
  size_t whole = 0, whole_end = avd + 4;
  for (size_t at = avd + 4; at + 4 <= cut_at;) {
    const size_t length = size_t{data[at]} << 24 | size_t{data[at + 1]} << 16 |
                          size_t{data[at + 2]} << 8 | data[at + 3];
    if (at + 4 + length > cut_at) break;
    ++whole;
    at += 4 + length;
    whole_end = at;
  }
  ASSERT_GT(whole, 2u);
  const fs::path cut =
      write_copy("cut.vdmc", {data.begin(), data.begin() + static_cast<ptrdiff_t>(cut_at)});

  const fs::path full_hevc = dir_ / "full.hevc", cut_hevc = dir_ / "cut.hevc";
  ASSERT_EQ(run("extract " + s11.string() + " --unit avd -o " + full_hevc.string()).code, 0);
  const RunResult ex = run("extract " + cut.string() + " --unit avd -o " + cut_hevc.string());
  EXPECT_EQ(ex.code, 3);
  EXPECT_NE(ex.err.find("its " + std::to_string(whole) + " whole NAL units are written"),
            std::string::npos)
      << ex.err;
  const std::string full_bytes = slurp(full_hevc), cut_bytes = slurp(cut_hevc);
  // Each NAL unit behind a 4-byte start code, as in the whole stream's extraction.
  EXPECT_EQ(cut_bytes.size(), whole_end - (avd + 4));
  EXPECT_EQ(full_bytes.compare(0, cut_bytes.size(), cut_bytes), 0);

  const RunResult full =
      run("decode " + s11.string() + " --video --no-png -o " + (dir_ / "full").string() +
          " --hashes " + (dir_ / "full.json").string());
  ASSERT_EQ(full.code, 0) << full.err;
  const RunResult part =
      run("decode " + cut.string() + " --video --no-png -o " + (dir_ / "part").string() +
          " --hashes " + (dir_ / "part.json").string());
  EXPECT_EQ(part.code, 3);
  EXPECT_NE(part.err.find("cut by the end of the file"), std::string::npos) << part.err;
  const auto planes = [](const Json& j, uint64_t unit) {
    std::vector<Json> out;
    for (const Json& p : j.at("pictures"))
      if (p.at("unit") == unit) out.push_back(p.at("planes"));
    return out;
  };
  const Json a = Json::parse(slurp(dir_ / "full.json")), b = Json::parse(slurp(dir_ / "part.json"));
  EXPECT_EQ(planes(b, 3), planes(a, 3));  // the geometry video, whole
  const auto all = planes(a, 4), some = planes(b, 4);
  EXPECT_GT(some.size(), 0u);
  EXPECT_LT(some.size(), all.size());
  // In output order, the pictures decoded are some of the whole stream's, in the same order.
  size_t k = 0;
  for (const Json& p : all)
    if (k < some.size() && p == some[k]) ++k;
  EXPECT_EQ(k, some.size());
}

// MANIFEST: bunny_vox9_RA_4f has 4 frames and 2 maps, not coded as streams of their own
// (vps_multiple_map_streams_present_flag 0): its attribute video's 8 pictures alternate the
// maps, and each PNG is named by its map and frame.
TEST_F(Cli, PngsOfInterleavedMapsAreNamedByMapAndFrame) {
  V3C_REQUIRE_STREAMS();
  const fs::path ra = test::streams_dir() / "vpcc" / "bunny_vox9_RA_4f.vpcc";
  const RunResult r = run("decode " + ra.string() + " --video -o " + (dir_ / "d").string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::set<std::string> pngs;
  for (const auto& e : fs::directory_iterator(dir_ / "d"))
    if (e.path().extension() == ".png") pngs.insert(e.path().filename().string());
  std::set<std::string> expected;
  for (int map = 0; map < 2; ++map)
    for (int frame = 0; frame < 4; ++frame)
      expected.insert("unit004_avd_atlas0_attr0_map" + std::to_string(map) + "_000" +
                      std::to_string(frame) + ".png");
  EXPECT_EQ(pngs, expected);
  // Standard error is no terminal here: a line of summary. MANIFEST: 4 + 8 + 8 pictures.
  EXPECT_NE(r.err.find("v3c: decoded 20 pictures of 3 video units (8 PNG files) in "),
            std::string::npos)
      << r.err;
  EXPECT_EQ(
      run("decode " + ra.string() + " --video --png-level 10 -o " + (dir_ / "e").string()).code, 1);
}

TEST_F(Cli, MissingFileExitsWith2) {
  const RunResult r = run("parse " + (dir_ / "absent.vdmc").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cannot open"), std::string::npos);
}

TEST_F(Cli, JsonOfARealStream) {
  V3C_REQUIRE_STREAMS();
  const RunResult r = run("parse " + s13().string());
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j.at("schema_version"), 1);
  EXPECT_EQ(j.at("file").at("size"), 6582);
  EXPECT_EQ(
      j.at("sample_stream_v3c_header").at("ssvh_unit_size_precision_bytes_minus1").at("value"), 1);
  const Json& units = j.at("units");
  ASSERT_EQ(units.size(), 4u);
  EXPECT_EQ(units[0].at("offset"), 3);
  EXPECT_EQ(units[0].at("size"), 35);
  EXPECT_EQ(units[0].at("v3c_unit_header").at("vuh_unit_type").at("name"), "V3C_VPS");
  const Json& ptl = units[0].at("v3c_parameter_set").at("profile_tier_level");
  EXPECT_EQ(ptl.at("ptl_profile_toolset_idc").at("value"), 129);
  EXPECT_EQ(ptl.at("ptl_profile_toolset_idc").at("desc"), "u(8)");
  EXPECT_EQ(ptl.at("ptl_profile_toolset_idc").at("bit"), 3 * 8 + 32 + 8);
  EXPECT_EQ(units[1].at("v3c_unit_header").at("vuh_unit_type").at("name"), "V3C_AD");
  const Json& nal = units[1].at("nal_units");
  ASSERT_GE(nal.size(), 3u);
  EXPECT_EQ(nal[0].at("nal_unit_header").at("nal_unit_type").at("name"), "NAL_ASPS");
  EXPECT_EQ(units[2].at("nal_units")[0].at("nal_unit_header").at("nal_unit_type").at("name"),
            "NAL_BMSPS");
  EXPECT_EQ(units[3].at("codec"), "HEVC");
  EXPECT_EQ(units[3].at("nal_units")[0].at("nal_unit_header").at("nal_unit_type").at("name"),
            "VPS_NUT");
  EXPECT_EQ(j.at("summary").at("complete"), true);
  // Only the warnings that the test model's base-mesh NAL units lack emulation prevention.
  for (const auto& d : j.at("diagnostics")) {
    EXPECT_EQ(d.at("code"), "emulation-prevention-missing");
    EXPECT_EQ(d.at("severity"), "warning");
    EXPECT_EQ(d.at("path").get<std::string>().rfind("units[2].", 0), 0u) << d.at("path");
  }
  // --compact is the same document.
  const RunResult c = run("parse --compact " + s13().string());
  EXPECT_EQ(Json::parse(c.out), j);
}

TEST_F(Cli, DepthUnitsKeepsPayloadsAsBytes) {
  V3C_REQUIRE_STREAMS();
  const RunResult r = run("parse --depth units " + s13().string());
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  for (const auto& u : j.at("units")) {
    EXPECT_FALSE(u.contains("nal_units"));
    EXPECT_EQ(u.at("v3c_unit_payload").at("size"), u.at("size").get<uint64_t>() - 4);
  }
}

TEST_F(Cli, TruncatedStreamKeepsPartialJsonAndExitsWith3) {
  V3C_REQUIRE_STREAMS();
  auto data = test::read_file(s13());
  data.resize(1000);  // inside the base-mesh unit
  const fs::path cut = write_copy("cut.vdmc", data);
  const RunResult r = run("parse " + cut.string());
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("runs past the end"), std::string::npos) << r.err;
  const Json j = Json::parse(r.out);  // still one valid document
  EXPECT_EQ(j.at("units").size(), 3u);
  EXPECT_EQ(j.at("error").at("byte"), 217);  // behind the size field of the cut unit
  EXPECT_NE(j.at("error").at("path").get<std::string>().find("units[2]"), std::string::npos);
  EXPECT_EQ(j.at("summary").at("complete"), false);

  const RunResult nd = run("parse --format ndjson " + cut.string());
  EXPECT_EQ(nd.code, 3);
  EXPECT_NE(nd.out.find("\"error\""), std::string::npos);
  const RunResult rw = run("rewrite " + cut.string() + " -o " + (dir_ / "rw.vdmc").string());
  EXPECT_EQ(rw.code, 3);
}

TEST_F(Cli, StrictTurnsErrorDiagnosticsIntoExit3) {
  V3C_REQUIRE_STREAMS();
  const RunResult r = run("parse " + s13().string());
  const Json j = Json::parse(r.out);
  const uint64_t header = j.at("units")[1].at("nal_units")[0].at("offset");
  auto data = test::read_file(s13());
  data[header] |= 0x80;  // nal_forbidden_zero_bit of the ASPS
  const fs::path bad = write_copy("forbidden.vdmc", data);
  const RunResult lax = run("parse " + bad.string());
  EXPECT_EQ(lax.code, 0);
  const Json all = Json::parse(lax.out).at("diagnostics");
  Json d = Json::array();
  for (const auto& x : all)
    if (x.at("code") != "emulation-prevention-missing") d.push_back(x);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].at("code"), "fixed-bit-mismatch");
  EXPECT_EQ(d[0].at("byte"), header);
  EXPECT_EQ(d[0].at("path"), "units[1].nal_units[0].nal_unit_header");
  EXPECT_EQ(run("parse --strict " + bad.string()).code, 3);
  EXPECT_EQ(run("parse --strict " + s13().string()).code, 0);
}

TEST_F(Cli, NdjsonAndTextFormats) {
  V3C_REQUIRE_STREAMS();
  const RunResult nd = run("parse --format ndjson " + s13().string());
  ASSERT_EQ(nd.code, 0);
  size_t lines = 0;
  for (size_t start = 0; start < nd.out.size(); ++lines) {
    const size_t end = nd.out.find('\n', start);
    ASSERT_NE(end, std::string::npos);
    ASSERT_TRUE(Json::accept(nd.out.substr(start, end - start)))
        << nd.out.substr(start, end - start);
    start = end + 1;
  }
  EXPECT_GT(lines, 100u);
  EXPECT_NE(
      nd.out.find(R"("path":"units[0].v3c_unit_header.vuh_unit_type","value":0,"name":"V3C_VPS")"),
      std::string::npos);
  const RunResult text = run("parse --format text " + s13().string());
  ASSERT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("vuh_unit_type = 0 (V3C_VPS)  u(5)"), std::string::npos);
}

TEST_F(Cli, RewriteIsByteExactAndOutputFlagWorks) {
  V3C_REQUIRE_STREAMS();
  const fs::path out = dir_ / "rw.vdmc";
  const RunResult r = run("rewrite " + s13().string() + " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(out), slurp(s13()));
  const fs::path json = dir_ / "out.json";
  ASSERT_EQ(run("parse " + s13().string() + " -o " + json.string()).code, 0);
  EXPECT_TRUE(Json::accept(slurp(json)));
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// decode --conformance-log: the atlas, tile, base-mesh, arithmetic-coded displacement,
// high-level syntax, whole-stream MD5, picture and mesh-frame logs are the reference decoder's byte
// for byte, on an inter-coded stream (motion-coded submeshes), the Draco one, one with SKIP
// submeshes and one with inter arithmetic-coded displacements; without anything to decode, decode
// says what it needs.
TEST_F(Cli, DecodeConformanceLogWritesTheReferenceDecodersLogsByteForByte) {
  V3C_REQUIRE_STREAMS();
  const fs::path out = dir_ / "logs";
  for (const char* name :
       {"s3_ld_inter_gvd", "s7_ai_draco_basemesh", "s19_ld_skip", "s5_ld_inter_acd"}) {
    const fs::path stream = test::streams_dir() / "vdmc" / name / (std::string(name) + ".vdmc");
    const test::RunResult r =
        run("decode " + stream.string() + " --conformance-log " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string md5_log = std::string(name) + "_conformance_dec_bitstream_md5.txt";
    EXPECT_EQ(test::slurp(out / md5_log), test::slurp(stream.parent_path() / md5_log)) << name;
    for (const char* kind : {"atlas_log", "tile_log", "basemesh_log", "ac_displacement_log",
                             "hls_md5", "picture_log", "mframe_log", "rec_mframe_log"}) {
      const fs::path ours = out / (std::string(name) + "_GOF_0_conformance_dec_" + kind + ".txt");
      ASSERT_TRUE(fs::exists(ours)) << ours;
      EXPECT_EQ(test::slurp(ours), test::slurp(test::conformance_log(stream, kind)))
          << name << " " << kind;
    }
  }
  const fs::path s3 = test::streams_dir() / "vdmc" / "s3_ld_inter_gvd" / "s3_ld_inter_gvd.vdmc";
  const test::RunResult none = run("decode " + s3.string());
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.err.find("decode needs -o DIR (the meshes), --video, --base-mesh or"),
            std::string::npos)
      << none.err;
  const test::RunResult no_dir = run("decode " + s3.string() + " --base-mesh");
  EXPECT_EQ(no_dir.code, 1);
  EXPECT_NE(no_dir.err.find("--base-mesh needs -o DIR"), std::string::npos) << no_dir.err;
}

// A binary PLY as decode --base-mesh --format ply writes it, hashed in the reference decoder's
// mesh layout (docs/hashes.md) from its vertex, face and texcoord elements, each texture
// coordinate multiplied by `uv_scale`. The per-corner values must be the indexed ones.
std::string ply_conformance_md5(const fs::path& path, double uv_scale = 1) {
  const std::string data = test::slurp(path);
  const size_t body = data.find("end_header\n");
  if (body == std::string::npos) return "no header";
  const std::string header = data.substr(0, body);
  auto count = [&](const std::string& element) {
    const size_t at = header.find("element " + element + " ");
    return at == std::string::npos ? size_t{0} : std::stoul(header.substr(at + element.size() + 9));
  };
  const size_t vertices = count("vertex"), faces = count("face"), uvs = count("texcoord");
  const bool uv = header.find("property list uchar int texcoord_indices") != std::string::npos;
  size_t at = body + 11;
  auto take = [&](void* out, size_t bytes) {
    if (at + bytes > data.size()) return false;
    std::memcpy(out, data.data() + at, bytes);
    at += bytes;
    return true;
  };
  std::vector<double> positions(3 * vertices);
  if (!take(positions.data(), positions.size() * 8)) return "short";
  std::vector<int32_t> triangles, uv_triangles;
  std::vector<double> corners;
  for (size_t f = 0; f < faces; ++f) {
    uint8_t n = 0;
    int32_t t[3];
    if (!take(&n, 1) || n != 3 || !take(t, sizeof t)) return "bad face";
    triangles.insert(triangles.end(), t, t + 3);
    if (!uv) continue;
    double c[6];
    if (!take(&n, 1) || n != 6 || !take(c, sizeof c)) return "bad corners";
    corners.insert(corners.end(), c, c + 6);
    if (!take(&n, 1) || n != 3 || !take(t, sizeof t)) return "bad texcoord indices";
    uv_triangles.insert(uv_triangles.end(), t, t + 3);
  }
  std::vector<double> texcoords(2 * uvs);
  if (!take(texcoords.data(), texcoords.size() * 8) || at != data.size()) return "bad texcoords";
  for (size_t i = 0; i < uv_triangles.size(); ++i) {
    const auto k = static_cast<size_t>(uv_triangles[i]);
    if (k >= uvs || corners[2 * i] != texcoords[2 * k] ||
        corners[2 * i + 1] != texcoords[2 * k + 1])
      return "corner values are not the indexed ones";
  }
  for (double& x : texcoords) x *= uv_scale;
  decoder::Md5 md5;
  auto add = [&](const auto& v) {
    md5.add({reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(v[0])});
  };
  add(positions);
  add(triangles);
  add(texcoords);
  add(uv_triangles);
  return md5.hex();
}

// decode --base-mesh: s4 is lossless (its decoded meshes are its base meshes), so the OBJ of
// each frame has the positions and faces of the reference decoder's OBJ files, line for line,
// and as many texture coordinates. Its PLY files have the exact doubles: with the texture
// coordinates times 4095 (the model's output keeps them in the 12-bit domain, dequantizeUV 0)
// they hash to the MD5s of the model's mesh-frame log. With --format ply, the submeshes of s6
// (three a frame) hash to the MD5s of the reference decoder's base-mesh log.
TEST_F(Cli, DecodeBaseMeshWritesEachSubmeshAsObjOrPly) {
  V3C_REQUIRE_STREAMS();
  const fs::path s4 = test::streams_dir() / "vdmc" / "s4_ai_lossless" / "s4_ai_lossless.vdmc";
  const fs::path reference = dir_ / "reference";
  ASSERT_TRUE(
      test::extract_archive(s4.parent_path() / "s4_ai_lossless_decoded_obj.tar.xz", reference));
  const fs::path out = dir_ / "meshes";
  const test::RunResult r = run("decode " + s4.string() + " --base-mesh -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* frame : {"0000", "0001"}) {
    SCOPED_TRACE(frame);
    const auto ours =
        lines_of(test::slurp(out / fmt::format("s4_ai_lossless_basemesh_{}_submesh0.obj", frame)));
    auto theirs =
        lines_of(test::slurp(reference / fmt::format("s4_ai_lossless_{}_dec.obj", frame)));
    ASSERT_FALSE(theirs.empty());
    EXPECT_EQ(theirs.front(), fmt::format("mtllib s4_ai_lossless_{}_dec.mtl", frame));
    theirs.erase(theirs.begin());
    ASSERT_EQ(ours.size(), theirs.size());
    size_t texcoords = 0, differing = 0;
    for (size_t i = 0; i < ours.size(); ++i) {
      if (ours[i].starts_with("vt ") && theirs[i].starts_with("vt ")) {
        ++texcoords;
      } else if (ours[i] != theirs[i] && ++differing <= 5) {
        ADD_FAILURE() << "line " << i << ": " << ours[i] << " | " << theirs[i];
      }
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_EQ(texcoords, 7353u);  // MANIFEST: s4 frame 0
  }
  const fs::path s4_ply = dir_ / "s4_ply";
  const test::RunResult exact =
      run("decode " + s4.string() + " --base-mesh --format ply -o " + s4_ply.string());
  ASSERT_EQ(exact.code, 0) << exact.err;
  std::vector<std::string> mframe_md5s;
  for (const std::string& line : lines_of(test::slurp(test::conformance_log(s4, "mframe_log")))) {
    std::smatch m;
    if (std::regex_search(line, m, std::regex("MD5checksum = ([0-9a-f]{32})")))
      mframe_md5s.push_back(m[1]);
  }
  ASSERT_EQ(mframe_md5s.size(), 2u);
  EXPECT_EQ(ply_conformance_md5(s4_ply / "s4_ai_lossless_basemesh_0000_submesh0.ply", 4095),
            mframe_md5s[0]);
  EXPECT_EQ(ply_conformance_md5(s4_ply / "s4_ai_lossless_basemesh_0001_submesh0.ply", 4095),
            mframe_md5s[1]);

  const fs::path s6 =
      test::streams_dir() / "vdmc" / "s6_ai_3submesh_2tiles" / "s6_ai_3submesh_2tiles.vdmc";
  const fs::path ply = dir_ / "ply";
  const test::RunResult p =
      run("decode " + s6.string() + " --base-mesh --format ply -o " + ply.string());
  ASSERT_EQ(p.code, 0) << p.err;
  std::map<std::string, std::multiset<std::string>> logged, ours;  // frame -> MD5s
  std::string frame;
  for (const std::string& line : lines_of(test::slurp(test::conformance_log(s6, "basemesh_log")))) {
    std::smatch m;
    if (std::regex_search(line, m, std::regex("IdxOutOrderCntVal = (\\d+)")))
      frame = fmt::format("{:04}", std::stoi(m[1]));
    else if (std::regex_search(line, m, std::regex("MD5checkSumSubmesh = ([0-9a-f]{32})")))
      logged[frame].insert(m[1]);
  }
  for (const auto& e : fs::directory_iterator(ply)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(std::regex_match(
        name, m, std::regex("s6_ai_3submesh_2tiles_basemesh_(\\d{4})_submesh\\d\\.ply")))
        << name;
    ours[m[1]].insert(ply_conformance_md5(e.path()));
  }
  EXPECT_EQ(ours, logged);
  EXPECT_EQ(logged.size(), 3u);
  EXPECT_EQ(logged.begin()->second.size(), 3u);
}

// A frame that does not reconstruct (s1 with frame 2's base mesh overwritten) is an error naming
// it; the other frames are still reconstructed, written and logged as the reference decoder logs
// them, and decode exits 3.
// --png-level and --no-png apply to the textures of -o DIR: level 0 stores the samples
// uncompressed (a file at least as large as them) with the same pixels as the default level;
// --no-png writes neither PNG nor MTL files and OBJ files that name no material.
TEST_F(Cli, DecodePngOptionsApplyToFrameTextures) {
  V3C_REQUIRE_STREAMS();
  const fs::path s1 = test::streams_dir() / "vdmc" / "s1_ai_gvd" / "s1_ai_gvd.vdmc";
  const std::string png = "s1_ai_gvd_0000_dec.png", obj = "s1_ai_gvd_0000_dec.obj";
  for (const auto& [dir, options] : std::map<std::string, std::string>{
           {"default", ""}, {"level0", " --png-level 0"}, {"no-png", " --no-png"}}) {
    const test::RunResult r =
        run("decode " + s1.string() + " --frames 1 -o " + (dir_ / dir).string() + options);
    ASSERT_EQ(r.code, 0) << options << ": " << r.err;
  }
  video::RgbImage stored, compressed;
  ASSERT_TRUE(video::read_rgb((dir_ / "level0" / png).string(), stored).ok());
  ASSERT_TRUE(video::read_rgb((dir_ / "default" / png).string(), compressed).ok());
  EXPECT_TRUE(stored.pixels == compressed.pixels);
  EXPECT_GE(fs::file_size(dir_ / "level0" / png), stored.pixels.size());
  EXPECT_LT(fs::file_size(dir_ / "default" / png), stored.pixels.size() / 2);
  EXPECT_FALSE(fs::exists(dir_ / "no-png" / png));
  EXPECT_FALSE(fs::exists(dir_ / "no-png" / "s1_ai_gvd_0000_dec.mtl"));
  const std::string textured = test::slurp(dir_ / "default" / obj),
                    plain = test::slurp(dir_ / "no-png" / obj);
  ASSERT_EQ(textured.rfind("mtllib s1_ai_gvd_0000_dec.mtl\n", 0), 0u);
  EXPECT_TRUE(plain == textured.substr(textured.find('\n') + 1)) << "the OBJ files differ";
}

// -o with --no-png does not decode the attribute video (nothing needs it): s1 with its
// attribute video's SPS damaged decodes clean that way, and with textures it is an error.
TEST_F(Cli, DecodeWithoutPngLeavesTheAttributeVideoUndecoded) {
  V3C_REQUIRE_STREAMS();
  const fs::path s1 = test::streams_dir() / "vdmc" / "s1_ai_gvd" / "s1_ai_gvd.vdmc";
  // MANIFEST: unit 4 is the AVD unit; its NAL unit 1 the SPS.
  const test::RunResult where = run("parse " + s1.string() +
                                    " --select 'units[4].nal_units[1].offset' --select "
                                    "'units[4].nal_units[1].size' --values-only");
  ASSERT_EQ(where.code, 0) << where.err;
  std::istringstream in(where.out);
  uint64_t offset = 0, size = 0;
  in >> offset >> size;
  ASSERT_GT(size, 8u);
  std::string bytes = slurp(s1);
  for (uint64_t i = offset + 4; i < offset + size; ++i)
    bytes[i] = char(0xFF);  // past its first 4 bytes
  const fs::path damaged = dir_ / "damaged.vdmc";
  std::ofstream(damaged, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  const test::RunResult textures =
      run("decode " + damaged.string() + " -o " + (dir_ / "textures").string());
  EXPECT_EQ(textures.code, 3) << textures.err;
  EXPECT_NE(textures.err.find("AVD unit (atlas 0, attribute 0, map 0)"), std::string::npos)
      << textures.err;
  const test::RunResult meshes =
      run("decode " + damaged.string() + " -o " + (dir_ / "meshes").string() + " --no-png");
  EXPECT_EQ(meshes.code, 0) << meshes.err;
  EXPECT_EQ(meshes.err.find("AVD unit"), std::string::npos) << meshes.err;
  for (int f = 0; f < 4; ++f)
    EXPECT_TRUE(fs::exists(dir_ / "meshes" / fmt::format("damaged_{:04}_dec.obj", f))) << f;
}

// One thread does everything; more write the files on workers (and, with logs only, decode the
// attribute video on a thread of its own): the same files and logs, the reference decoder's.
TEST_F(Cli, DecodeWritesTheSameFilesOnAnyNumberOfThreads) {
  V3C_REQUIRE_STREAMS();
  const fs::path s11 = test::streams_dir() / "vdmc" / "s11_ra_inter_gvd" / "s11_ra_inter_gvd.vdmc";
  std::map<std::string, std::map<std::string, std::string>> files;  // run -> name -> bytes
  for (const std::string threads : {"1", "3"}) {
    for (const std::string meshes : {"", "-o "}) {
      const fs::path out = dir_ / ("threads" + threads + (meshes.empty() ? "logs" : "files"));
      const test::RunResult r =
          run("decode " + s11.string() + " " + meshes + (meshes.empty() ? "" : out.string()) +
              " --conformance-log " + out.string() + " --threads " + threads);
      ASSERT_EQ(r.code, 0) << r.err;
      for (const auto& e : fs::directory_iterator(out))
        files[out.filename().string()][e.path().filename().string()] = slurp(e.path());
    }
  }
  EXPECT_EQ(files["threads1files"].size(), 27u + 10u);  // OBJ, MTL and PNG a frame; 10 logs
  EXPECT_TRUE(files["threads1files"] == files["threads3files"]);
  EXPECT_EQ(files["threads1logs"].size(), 10u);
  for (const auto& [name, bytes] : files["threads1logs"]) {
    EXPECT_EQ(files["threads3logs"][name], bytes) << name;
    EXPECT_EQ(files["threads3files"][name], bytes) << name;
  }
  for (const char* kind : {"picture_log", "rec_mframe_log"})
    EXPECT_EQ(files["threads3logs"].at(
                  fmt::format("s11_ra_inter_gvd_GOF_0_conformance_dec_{}.txt", kind)),
              slurp(test::conformance_log(s11, kind)))
        << kind;
}

TEST_F(Cli, DecodeReportsADamagedFrameAndDecodesTheOthers) {
  V3C_REQUIRE_STREAMS();
  const fs::path s1 = test::streams_dir() / "vdmc" / "s1_ai_gvd" / "s1_ai_gvd.vdmc";
  const test::Assembled frames = test::assemble(s1);
  ASSERT_EQ(frames.frames.size(), 4u);
  ASSERT_TRUE(frames.frames[2].base_mesh);
  const uint64_t at = frames.frames[2].base_mesh->layers.at(0).nal().file_offset;
  std::string bytes = test::slurp(s1);
  for (uint64_t i = at + 40; i < at + 1000 && i < bytes.size(); ++i) bytes[i] = char(0xFF);
  const fs::path damaged = dir_ / "damaged.vdmc";
  std::ofstream(damaged, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  const test::RunResult r = run("decode " + damaged.string() + " -o " + (dir_ / "meshes").string() +
                                " --conformance-log " + (dir_ / "logs").string());
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("frame 2, submesh 0: base-mesh frame 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 frame did not reconstruct"), std::string::npos) << r.err;
  for (int f : {0, 1, 3})
    EXPECT_TRUE(fs::exists(dir_ / "meshes" / fmt::format("damaged_{:04}_dec.obj", f))) << f;
  EXPECT_FALSE(fs::exists(dir_ / "meshes" / "damaged_0002_dec.obj"));
  // The frames that reconstructed, as the reference decoder logs them.
  const auto ours =
      lines_of(test::slurp(dir_ / "logs" / "damaged_GOF_0_conformance_dec_mframe_log.txt"));
  const auto theirs = lines_of(test::slurp(test::conformance_log(s1, "mframe_log")));
  ASSERT_EQ(ours.size(), 4u);
  ASSERT_EQ(theirs.size(), 5u);
  EXPECT_EQ(ours[0], theirs[0]);
  EXPECT_EQ(ours[1], theirs[1]);
  EXPECT_EQ(ours[2], theirs[2]);
  EXPECT_EQ(ours[3], theirs[4]);
  // v3c conform names the first difference of each log against the reference decoder's.
  const fs::path reference = s1.parent_path();
  const test::RunResult conform =
      run("conform " + damaged.string() + " --reference-logs " + reference.string());
  EXPECT_EQ(conform.code, 4) << conform.err;
  EXPECT_NE(conform.out.find("FAIL     mframe_log: first difference in frame 2, AtlasFrameIndex: "
                             "reference 2, ours 3"),
            std::string::npos)
      << conform.out;
  EXPECT_NE(conform.out.find("pass     atlas_log"), std::string::npos) << conform.out;
  EXPECT_NE(conform.out.find("6 of 10 logs conform"), std::string::npos) << conform.out;
  const test::RunResult whole =
      run("conform " + s1.string() + " --reference-logs " + reference.string() + " --format json");
  EXPECT_EQ(whole.code, 0) << whole.out << whole.err;
  const auto j = nlohmann::json::parse(whole.out);
  EXPECT_EQ(j["verdict"], "pass");
  EXPECT_EQ(j["logs"].size(), 10u);  // every log the reference decoder wrote for s1
}

// A corrupt submesh (a fuzzing regression) is an error naming the frame, the submesh and the byte
// of its NAL unit; decoding exits 3, and the base-mesh log is still written with that slot empty,
// as the model logs an undecoded slot. A submesh beyond --max-memory is refused the same way.
TEST_F(Cli, DecodeBaseMeshNamesABadSubmeshAndGoesOn) {
  V3C_REQUIRE_STREAMS();
  const fs::path out = dir_ / "logs";
  const fs::path corrupt = fs::path(V3C_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / "frames" /
                           "edgebreaker-p-triangle-ends-last-component";
  const test::RunResult bad =
      run("decode " + corrupt.string() + " --conformance-log " + out.string());
  EXPECT_EQ(bad.code, 3);
  EXPECT_TRUE(std::regex_search(
      bad.err, std::regex("base-mesh frame 0 \\(order count 0\\), submesh 0 \\(NAL unit at byte "
                          "[0-9]+\\): MPEG Edgebreaker:")))
      << bad.err;
  EXPECT_TRUE(
      fs::exists(out / (corrupt.filename().string() + "_GOF_0_conformance_dec_basemesh_log.txt")));

  const fs::path s4 = test::streams_dir() / "vdmc" / "s4_ai_lossless" / "s4_ai_lossless.vdmc";
  const test::RunResult big =
      run("decode " + s4.string() + " --base-mesh --max-memory 1M -o " + (dir_ / "big").string());
  EXPECT_EQ(big.code, 3) << big.err;
  EXPECT_NE(big.err.find("more than the 1048576 bytes (1M) --max-memory allows"), std::string::npos)
      << big.err;
  EXPECT_FALSE(fs::exists(dir_ / "big"));  // nothing decoded, nothing written
}

// decode --video unpacks a packed video into its components by its packing information: s8's
// regions, as its encoder labels them (docs/deviations.md), a 1024x1024 "geometry" component
// (its texture: converted, frame 0 is the reference decoder's PNG pixel for pixel) and a 256x128
// "occupancy" one (its displacements), three pictures each.
TEST_F(Cli, DecodeVideoUnpacksPackedVideo) {
  V3C_REQUIRE_STREAMS();
  const fs::path folder = test::streams_dir() / "vdmc" / "s8_ai_packed_video";
  const fs::path out = dir_ / "s8";
  const test::RunResult r = run("decode " + (folder / "s8_ai_packed_video.vdmc").string() +
                                " --video -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("decoded 3 pictures of 1 video units, 6 unpacked component pictures"),
            std::string::npos)
      << r.err;
  const fs::path texture = out / "unit003_pvd_atlas0_gvd_map0_1024x1024_yuv420p10le.yuv";
  const fs::path displacements = out / "unit003_pvd_atlas0_ovd_map0_256x128_yuv420p10le.yuv";
  ASSERT_TRUE(fs::exists(texture));
  EXPECT_EQ(fs::file_size(texture), 3u * 1024 * 1024 * 3);  // 3 pictures of 1.5 words a sample
  EXPECT_EQ(fs::file_size(displacements), 3u * 256 * 128 * 3);
  EXPECT_EQ(fs::file_size(out / "unit003_pvd_atlas0_1024x1168_yuv420p10le.yuv"),
            3u * 1024 * 1168 * 3);
  // Frame 0 of the texture component, as a picture, through the texture conversion.
  const std::string bytes = test::slurp(texture);
  video::Picture p;
  const uint32_t sizes[3] = {1024, 512, 512};
  size_t at = 0;
  for (const uint32_t size : sizes) {
    video::Plane& plane = p.planes.emplace_back();
    plane.width = plane.height = size;
    plane.bit_depth = 10;
    plane.stride = size_t{size} * 2;
    plane.storage.assign(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                         bytes.begin() + static_cast<std::ptrdiff_t>(at + plane.stride * size));
    plane.data = plane.storage.data();
    at += plane.stride * size;
  }
  video::RgbImage ours, theirs;
  ASSERT_TRUE(video::yuv_to_rgb_bt709(p, ours).ok());
  ASSERT_TRUE(video::read_rgb((folder / "s8_ai_packed_video_0000_dec.png").string(), theirs).ok());
  EXPECT_EQ(ours.width, theirs.width);
  EXPECT_TRUE(ours.pixels == theirs.pixels);
}

// decode -o DIR: each frame's OBJ and MTL files are the reference decoder's byte for byte (s1,
// s11's random access, s5's arithmetic-coded inter displacements, s8's packed video), and the
// texture of frame 0 is its PNG pixel for pixel (s8's cut out of the packed video); --format ply
// writes PLY files instead.
TEST_F(Cli, DecodeWritesTheReferenceDecodersMeshesAndTextures) {
  V3C_REQUIRE_STREAMS();
  for (const char* name :
       {"s1_ai_gvd", "s11_ra_inter_gvd", "s5_ld_inter_acd", "s8_ai_packed_video"}) {
    SCOPED_TRACE(name);
    const fs::path folder = test::streams_dir() / "vdmc" / name;
    const fs::path reference = dir_ / (std::string(name) + "_reference");
    ASSERT_TRUE(
        test::extract_archive(folder / (std::string(name) + "_decoded_obj.tar.xz"), reference));
    const fs::path out = dir_ / name;
    const test::RunResult r =
        run("decode " + (folder / (std::string(name) + ".vdmc")).string() + " -o " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(reference)) {
      ++files;
      EXPECT_EQ(test::slurp(out / e.path().filename()), test::slurp(e.path()))
          << e.path().filename();
    }
    EXPECT_GE(files, 6u);
    video::RgbImage ours, theirs;
    const std::string png = std::string(name) + "_0000_dec.png";
    ASSERT_TRUE(video::read_rgb((out / png).string(), ours).ok());
    ASSERT_TRUE(video::read_rgb((folder / png).string(), theirs).ok());
    EXPECT_EQ(ours.width, theirs.width);
    EXPECT_EQ(ours.height, theirs.height);
    EXPECT_TRUE(ours.pixels == theirs.pixels) << "the texture of frame 0 differs";
  }
  // --format ply: a PLY file and the PNG a frame, the PLY the reconstruction's doubles (checked
  // against the model's exact PLY files in reconstruction_test) with normals.
  const fs::path s1 = test::streams_dir() / "vdmc" / "s1_ai_gvd" / "s1_ai_gvd.vdmc";
  const test::RunResult ply =
      run("decode " + s1.string() + " --format ply -o " + (dir_ / "s1_ply").string());
  ASSERT_EQ(ply.code, 0) << ply.err;
  for (int frame = 0; frame < 4; ++frame) {
    const std::string stem = fmt::format("s1_ai_gvd_{:04}_dec", frame);
    EXPECT_TRUE(fs::exists(dir_ / "s1_ply" / (stem + ".png"))) << stem;
    EXPECT_FALSE(fs::exists(dir_ / "s1_ply" / (stem + ".obj"))) << stem;
    test::PlyMesh m;
    std::string error;
    ASSERT_TRUE(test::read_ply(dir_ / "s1_ply" / (stem + ".ply"), m, error)) << error;
    EXPECT_EQ(m.positions.size(), 13760u);  // MANIFEST: s1's frames
    EXPECT_EQ(m.normals.size(), m.positions.size());
    EXPECT_EQ(m.face_texcoords.size(), m.faces.size());
  }
  // v3c hash: our PLY of frame 0 hashes to the reference decoder's logged MD5; the reference's
  // OBJ (6 digits) and our PLY (exact) share the rounded hash; our PNG's planes are its PNG's.
  const fs::path obj0 = dir_ / "s1_ai_gvd_reference" / "s1_ai_gvd_0000_dec.obj";
  const test::RunResult hashes =
      run("hash --format json " + (dir_ / "s1_ply" / "s1_ai_gvd_0000_dec.ply").string() + " " +
          obj0.string() + " " + (dir_ / "s1_ply" / "s1_ai_gvd_0000_dec.png").string() + " " +
          (test::streams_dir() / "vdmc" / "s1_ai_gvd" / "s1_ai_gvd_0000_dec.png").string());
  ASSERT_EQ(hashes.code, 0) << hashes.err;
  const auto h = nlohmann::json::parse(hashes.out);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0]["md5"], "b6883a7c16cc4798348a46098f4a0563");  // MANIFEST: s1 frame 0
  EXPECT_EQ(h[0]["file"]["size"], fs::file_size(dir_ / "s1_ply" / "s1_ai_gvd_0000_dec.ply"));
  EXPECT_EQ(h[1]["file"]["name"], obj0.string());
  EXPECT_EQ(h[0]["rounded6"], h[1]["rounded6"]);
  EXPECT_EQ(h[0]["vertices"], h[1]["vertices"]);
  EXPECT_EQ(h[2]["planes"], h[3]["planes"]);
  EXPECT_EQ(run("hash " + s1.string()).code, 2);  // not a mesh or an image
  {                                               // a PLY file cut short: where it stops
    const std::string bytes = test::slurp(dir_ / "s1_ply" / "s1_ai_gvd_0000_dec.ply");
    std::ofstream(dir_ / "cut.ply", std::ios::binary).write(bytes.data(), 3000);
    const test::RunResult cut = run("hash " + (dir_ / "cut.ply").string());
    EXPECT_EQ(cut.code, 2);
    EXPECT_TRUE(std::regex_search(
        cut.err,
        std::regex("the file ends inside vertex [0-9]+ of 13760 \\(byte [0-9]+ of 3000\\)")))
        << cut.err;
  }
  // --frames A-B, --precision N, --dequantize-uv: frames 1 and 2 only, values with 9 digits that
  // round to the reference's 6, texture coordinates the reference's divided by 4095 (s1's 12-bit
  // texture coordinates).
  const fs::path out = dir_ / "s1_range";
  const test::RunResult range = run("decode " + s1.string() + " -o " + out.string() +
                                    " --frames 1-2 --precision 9 --dequantize-uv");
  ASSERT_EQ(range.code, 0) << range.err;
  EXPECT_FALSE(fs::exists(out / "s1_ai_gvd_0000_dec.obj"));
  EXPECT_FALSE(fs::exists(out / "s1_ai_gvd_0003_dec.obj"));
  const fs::path reference = dir_ / "s1_ai_gvd_reference";
  for (const char* stem : {"s1_ai_gvd_0001_dec", "s1_ai_gvd_0002_dec"}) {
    std::istringstream ours(test::slurp(out / (std::string(stem) + ".obj")));
    std::istringstream theirs(test::slurp(reference / (std::string(stem) + ".obj")));
    size_t values = 0;
    for (std::string a, b; std::getline(ours, a) && std::getline(theirs, b);) {
      if (!a.starts_with("v ") && !a.starts_with("vt ")) continue;
      std::istringstream x(a.substr(a.find(' '))), y(b.substr(b.find(' ')));
      const double scale = a.starts_with("vt ") ? 4095.0 : 1.0;
      for (double p = 0, q = 0; x >> p && y >> q; ++values)
        ASSERT_NEAR(p * scale, q, std::max(1e-5, std::abs(q) * 1e-5)) << stem << ": " << a;
    }
    EXPECT_GT(values, 40000u) << stem;  // 13760 positions and 14244 texture coordinates
  }
  EXPECT_EQ(run("decode " + s1.string() + " -o " + out.string() + " --frames 2-1").code, 1);

  // --name: frames 0 and 1 under another name, the same meshes as the reference decoder's files
  // but for the material library line, the MTL naming its PNG.
  const fs::path named = dir_ / "named";
  const test::RunResult name = run("decode " + s1.string() + " -o " + named.string() +
                                   " --frames 0-1 --name 'f{frame:2}_{stem}_a{atlas}'");
  ASSERT_EQ(name.code, 0) << name.err;
  for (int frame = 0; frame < 2; ++frame) {
    const std::string stem = fmt::format("f{:02}_s1_ai_gvd_a0", frame);
    std::string ours = test::slurp(named / (stem + ".obj"));
    std::string theirs = test::slurp(reference / fmt::format("s1_ai_gvd_{:04}_dec.obj", frame));
    ASSERT_TRUE(ours.starts_with("mtllib " + stem + ".mtl\n"));
    ASSERT_TRUE(theirs.starts_with("mtllib"));
    EXPECT_TRUE(ours.substr(ours.find('\n')) == theirs.substr(theirs.find('\n'))) << stem;
    EXPECT_NE(test::slurp(named / (stem + ".mtl")).find("map_Kd " + stem + ".png"),
              std::string::npos);
    EXPECT_TRUE(fs::exists(named / (stem + ".png")));
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(named), fs::directory_iterator()), 6);
  for (const std::string bad : {"'{stem}'", "'../{frame}'", "'{frame:x}'"}) {
    const test::RunResult r =
        run("decode " + s1.string() + " -o " + (dir_ / "bad").string() + " --name " + bad);
    EXPECT_EQ(r.code, 1) << bad;
    EXPECT_NE(r.err.find("--name"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

}  // namespace
}  // namespace v3c
