// v3c conform on suites: the shipped V-DMC suite against the reference decoder's logs, manifests
// made by --make-suite, an external decoder given as a command template (a stand-in that writes
// the reference decoder's own OBJ files), and the verdicts a decoder can earn (fail, timeout,
// error, expected error, skipped, expected failure), in the text, JSON and JUnit reports.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "support/archive.hpp"
#include "support/cli.hpp"
#include "support/html_page.hpp"
#include "support/streams.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_check.hpp"

namespace v3c {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

class Conform : public test::CliTest {
 protected:
  static fs::path vdmc(const std::string& name) {
    return test::streams_dir() / "vdmc" / name / (name + ".vdmc");
  }
  std::string streams() const { return " --streams-dir " + test::streams_dir().string(); }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path write_json(const std::string& name, const Json& j) const {
    return write(name, j.dump(1));
  }
  // A copy of `from` whose VPS signals `level_idc` instead of `was`, written by v3c's writer.
  static void relevel(const fs::path& from, const fs::path& to, unsigned was, unsigned level_idc) {
    InputFile input;
    ASSERT_TRUE(input.open(from.string()).ok());
    std::FILE* out = std::fopen(to.c_str(), "wb");
    ASSERT_NE(out, nullptr);
    const Status st = write_back(input, out, {}, [&](SampleStreamV3cUnit& unit) {
      if (unit.unit.header.vuh_unit_type == V3C_VPS) {
        EXPECT_EQ(unit.unit.vps.ptl.ptl_level_idc, was);
        unit.unit.vps.ptl.ptl_level_idc = static_cast<uint8_t>(level_idc);
      }
      return Status{};
    });
    std::fclose(out);
    ASSERT_TRUE(st.ok()) << st.describe();
  }
  static const Json& stream_of(const Json& report, const std::string& name) {
    for (const Json& s : report["streams"])
      if (s["name"] == name) return s;
    throw std::runtime_error("no stream " + name + " in the report");
  }
  // A manifest of the streams with their reference logs' values copied in.
  Json make_suite(const std::string& streams_args, const std::string& extra = "") const {
    const fs::path out = dir_ / "made.json";
    const test::RunResult r =
        run("conform --make-suite " + streams_args + streams() + " -o " + out.string() + extra);
    EXPECT_EQ(r.code, 0) << r.err;
    return Json::parse(test::slurp(out));
  }
};

// Every check of the shipped suite is a value of a reference decoder's log; v3c's decoder gives
// them all but s4's texture pictures, which the linked libavcodec cannot decode.
TEST_F(Conform, ShippedVdmcSuitePassesWithS4NotSupported) {
  V3C_REQUIRE_STREAMS();
  const fs::path suite = fs::path(V3C_SOURCE_DIR) / "streams" / "suites" / "vdmc-tm14.json";
  const fs::path junit = dir_ / "junit.xml";
  const test::RunResult r = run("conform " + suite.string() + streams() +
                                " --format json -j 2 --junit " + junit.string());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const Json report = Json::parse(r.out);
  ASSERT_EQ(report["streams"].size(), 20u);
  EXPECT_EQ(report["summary"]["pass"], 19);
  EXPECT_EQ(report["summary"]["not-supported"], 1);
  for (const Json& s : report["streams"]) {
    const std::string name = s["name"];
    // As many checks as the reference logs have values: each log line's Key = value pairs.
    size_t values = 0;
    for (const auto& e : fs::directory_iterator(vdmc(name).parent_path())) {
      const std::string file = e.path().filename().string();
      if (file.find("_conformance_dec_") == std::string::npos) continue;
      std::ifstream in(e.path());
      for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '*') continue;
        static const std::regex pair("([A-Za-z][A-Za-z0-9 ]*)=");
        const auto n = std::distance(std::sregex_iterator(line.begin(), line.end(), pair),
                                     std::sregex_iterator());
        // Frame and id keys name where a value is, they are not values; a line of text is one.
        static const std::regex where(
            "(IdxOutOrderCntVal|AtlasFrameIndex|SubmeshID|SubdisplacementID|TileID|MapIdx|"
            "AttrIdx|AttrPartIdx) *=");
        const auto ids = std::distance(std::sregex_iterator(line.begin(), line.end(), where),
                                       std::sregex_iterator());
        static const std::set<std::string> sections = {"Geometry", "Attribute", "PackedVideo"};
        if (n > 0)
          values += static_cast<size_t>(n - ids);
        else if (line.find_first_not_of(' ') != std::string::npos && !sections.count(line))
          values += 1;  // a line of text (dscr_bitstr)
      }
    }
    size_t log_checks = 0;
    for (const Json& c : s["checks"])
      log_checks += c["kind"].get<std::string>().ends_with("_log") || c["kind"] == "hls_md5" ||
                    c["kind"] == "bitstream_md5" || c["kind"] == "dscr_bitstr";
    EXPECT_EQ(log_checks, values) << name;
    if (name == "s4_ai_lossless") {
      EXPECT_EQ(s["verdict"], "not-supported");
      for (const Json& c : s["checks"])
        EXPECT_TRUE(c["verdict"] == "pass" ||
                    (c["verdict"] == "not-supported" &&
                     (c["kind"] == "picture_log" || c["kind"] == "exit_code")))
            << c.dump();
    } else {
      EXPECT_EQ(s["verdict"], "pass") << name << ": " << s["reason"];
      EXPECT_EQ(s["counts"]["fail"], 0);
    }
  }
  const std::string xml = test::slurp(junit);
  EXPECT_NE(xml.find("tests=\"20\" failures=\"0\" errors=\"0\" skipped=\"1\""), std::string::npos)
      << xml;
}

// The shipped V-PCC suite against TMC2's logs: every value of its atlas, tile, HLS, picture and
// whole-stream logs passes; its point-cloud logs (no V-PCC reconstruction in v3c yet) are not
// supported, so each stream is not-supported and the suite passes. Both streams' ASPS lacks its
// trailing bits (MANIFEST), which the suite names as a known error: reported, not failed; a copy
// of the suite that does not name it fails both on their parse.
TEST_F(Conform, ShippedVpccSuiteAgainstTmc2Logs) {
  V3C_REQUIRE_STREAMS();
  const fs::path suite = fs::path(V3C_SOURCE_DIR) / "streams" / "suites" / "vpcc-tmc2.json";
  const test::RunResult r = run("conform " + suite.string() + streams() + " --format json");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const Json report = Json::parse(r.out);
  ASSERT_EQ(report["streams"].size(), 2u);
  for (const Json& s : report["streams"]) {
    EXPECT_EQ(s["verdict"], "not-supported") << s["name"];
    std::map<std::string, size_t> passed;
    for (const Json& c : s["checks"]) {
      const std::string kind = c["kind"];
      const bool point_cloud = kind == "pcframe_log" || kind == "rec_pcframe_log";
      EXPECT_EQ(c["verdict"], point_cloud ? "not-supported" : "pass") << c.dump();
      passed[kind] += c["verdict"] == "pass";
    }
    for (const char* kind : {"atlas_log", "tile_log", "hls_md5", "picture_log", "bitstream_md5"})
      EXPECT_GT(passed[kind], 0u) << kind;
    size_t levels = 0;
    for (const Json& c : s["checks"]) levels += c["kind"] == "level" && c["verdict"] == "pass";
    EXPECT_EQ(levels, 11u);  // Tables A-5 and A-6 on TMC2's atlas log, all within level 1.0
    bool parse_reported = false;
    for (const Json& c : s["checks"])
      if (c["key"] == "parse")
        parse_reported =
            c["actual"].get<std::string>().ends_with("[rbsp-trailing-bits-missing] (known)");
    EXPECT_TRUE(parse_reported) << s["name"];
  }
  // A level idc without a table row (33) is named.
  const fs::path odd = dir_ / "bunny_vox9_AI_2f.vpcc";
  relevel(test::streams_dir() / "vpcc" / "bunny_vox9_AI_2f.vpcc", odd, 30, 33);
  const Json odd_suite = {
      {"suite", "odd"},
      {"streams",
       Json::array({{{"name", "odd"},
                     {"path", odd.string()},
                     {"known_errors", {"rbsp-trailing-bits-missing"}},
                     {"reference_logs",
                      (test::streams_dir() / "vpcc" / "bunny_vox9_AI_2f_tmc2").string()}}})}};
  const test::RunResult level = run("conform " + write_json("odd.json", odd_suite).string());
  EXPECT_EQ(level.code, 4);
  EXPECT_NE(level.out.find("level vps ptl_level_idc: expected 30, 45, 60, 75, 90 or 105 (Table "
                           "A-5), got 33"),
            std::string::npos)
      << level.out;
  Json strict = Json::parse(test::slurp(suite));
  for (Json& s : strict["streams"]) s.erase("known_errors");
  const test::RunResult failed =
      run("conform " + write_json("strict.json", strict).string() + streams());
  EXPECT_EQ(failed.code, 4);
  EXPECT_NE(failed.out.find("fail             bunny_vox9_AI_2f"), std::string::npos) << failed.out;
  EXPECT_NE(failed.out.find("stream file parse: expected valid, got 1 error: the RBSP ends without "
                            "rbsp_trailing_bits"),
            std::string::npos)
      << failed.out;
}

// A hash changed in a copy of a manifest, and in a copy of a reference log: that stream fails,
// named by frame, component and key, in every report; the other stream still passes.
TEST_F(Conform, ChangedExpectedValueFailsThatFrame) {
  V3C_REQUIRE_STREAMS();
  Json suite = make_suite(vdmc("s1_ai_gvd").string() + " " + vdmc("s3_ld_inter_gvd").string());
  ASSERT_EQ(suite["streams"].size(), 2u);
  std::string original;
  for (Json& c : suite["streams"][0]["checks"])
    if (c["kind"] == "rec_mframe_log" && c["frame"] == 2 && c["key"] == "MD5checksum") {
      original = c["value"];
      c["value"] = "0123456789abcdef0123456789abcdef";
    }
  ASSERT_EQ(original.size(), 32u);
  const fs::path changed = write_json("changed.json", suite);
  const fs::path junit = dir_ / "j.xml", markdown = dir_ / "r.md";
  const test::RunResult text = run("conform " + changed.string() + streams() + " --junit " +
                                   junit.string() + " --markdown " + markdown.string());
  EXPECT_EQ(text.code, 4) << text.err;
  const std::string reason =
      "frame 2, rec_mframe_log rec_mframe MD5checksum: expected "
      "0123456789abcdef0123456789abcdef, got " +
      original;
  EXPECT_NE(text.out.find("fail             s1_ai_gvd"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(reason), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("pass             s3_ld_inter_gvd"), std::string::npos) << text.out;
  EXPECT_NE(test::slurp(junit).find("<failure message=\"" + reason), std::string::npos);
  EXPECT_NE(test::slurp(markdown).find("| 2 | rec_mframe_log | rec_mframe | MD5checksum |"),
            std::string::npos);

  const test::RunResult json = run("conform " + changed.string() + streams() + " --format json");
  EXPECT_EQ(json.code, 4);
  const Json report = Json::parse(json.out);
  const Json& s1 = stream_of(report, "s1_ai_gvd");
  EXPECT_EQ(s1["verdict"], "fail");
  EXPECT_EQ(s1["counts"]["fail"], 1);
  for (const Json& c : s1["checks"])
    if (c["verdict"] == "fail") {
      EXPECT_EQ(c["frame"], 2);
      EXPECT_EQ(c["component"], "rec_mframe");
      EXPECT_EQ(c["actual"], original);
    }

  // The same through a copy of the reference logs, one submesh hash of frame 1 changed.
  const fs::path logs = dir_ / "logs";
  fs::create_directories(logs);
  for (const auto& e : fs::directory_iterator(vdmc("s1_ai_gvd").parent_path()))
    if (e.path().filename().string().find("_conformance_dec_") != std::string::npos)
      fs::copy_file(e.path(), logs / e.path().filename());
  const fs::path basemesh = logs / "s1_ai_gvd_GOF_0_conformance_dec_basemesh_log.txt";
  std::string text_log = test::slurp(basemesh);
  const size_t frame1 = text_log.find("IdxOutOrderCntVal = 1");
  const size_t md5 = text_log.find("MD5checkSumSubmesh = ", frame1) + 21;
  text_log.replace(md5, 4, "ffff");
  std::ofstream(basemesh) << text_log;
  const Json by_reference = {{"suite", "copy"},
                             {"streams", Json::array({{{"name", "s1"},
                                                       {"path", vdmc("s1_ai_gvd").string()},
                                                       {"reference_logs", logs.string()}}})}};
  const test::RunResult r = run("conform " + write_json("copy.json", by_reference).string());
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.out.find("frame 1, basemesh_log basemesh.submesh0 MD5checkSumSubmesh: expected ffff"),
            std::string::npos)
      << r.out;
}

// The HTML report in headless Chromium: drawn, no request; the changed hash's cell is the one
// failing cell, and a click on it lists the check.
TEST_F(Conform, HtmlReportGridInChromium) {
  V3C_REQUIRE_STREAMS();
  const auto chromium = test::find_chromium();
  if (!chromium)
    GTEST_SKIP() << "chromium is not installed (not on the PATH, V3C_CHROMIUM not set): the "
                    "report is not checked in a browser. scripts/install-deps.sh installs it.";
  Json suite = make_suite(vdmc("s1_ai_gvd").string());
  for (Json& c : suite["streams"][0]["checks"])
    if (c["kind"] == "basemesh_log" && c["frame"] == 1 && c["key"] == "MD5checkSumSubmesh")
      c["value"] = "changed";
  const fs::path page = dir_ / "report.html";
  const test::RunResult r = run("conform " + write_json("changed.json", suite).string() +
                                streams() + " --html " + page.string());
  ASSERT_EQ(r.code, 4) << r.err;
  const std::string html = test::slurp(page);
  EXPECT_EQ(html.find("//"), std::string::npos) << "a URL or line comment in the page";
  for (const auto& v : test::url_attributes(html)) EXPECT_TRUE(test::local_reference(v)) << v;
  // A copy that clicks the failing cell once the report is drawn.
  std::string clicking = html;
  clicking.insert(clicking.rfind("</body>"),
                  "<script>document.querySelector('td.cell.v-fail').click();</script>\n");
  const fs::path clicked = dir_ / "clicked.html";
  test::write_text(clicked, clicking);
  for (const fs::path& p : {page, clicked}) {
    const test::BrowserRun b = test::load_in_chromium(*chromium, p, dir_ / p.stem());
    ASSERT_EQ(b.exit_code, 0) << b.log;
    EXPECT_NE(b.dom.find("<html lang=\"en\" data-report=\"drawn\">"), std::string::npos)
        << test::element(b.dom, "<p id=\"report-error\"", "</p>");
    std::string error;
    for (const std::string& url : test::page_requests(b.net_log, error))
      ADD_FAILURE() << "the page requested " << url;
    EXPECT_TRUE(error.empty()) << error;
    std::vector<std::pair<std::string, std::string>> failing;
    size_t cells = 0;
    for (const auto& td : test::tags(b.dom, "td")) {
      if (!test::has_class(td, "cell") || test::has_class(td, "empty")) continue;
      ++cells;
      if (td.at("data-verdict") == "fail")
        failing.emplace_back(td.at("data-row"), td.at("data-frame"));
    }
    EXPECT_GE(cells, 40u);
    EXPECT_EQ(failing, (std::vector<std::pair<std::string, std::string>>{
                           {"basemesh_log basemesh.submesh0", "1"}}));
    const std::string details = test::element(b.dom, "<table id=\"details-table\"", "</table>");
    if (p == clicked) {
      EXPECT_NE(details.find("<td>MD5checkSumSubmesh</td><td>changed</td>"), std::string::npos)
          << details;
    } else {
      EXPECT_TRUE(details.empty());
    }
  }
}

// An external decoder: a script that "decodes" by copying the reference decoder's OBJ files and
// texture, judged on the rounded hashes, the reference meshes within the tolerance, and the
// texture's plane MD5s; a vertex moved in one frame fails that frame.
TEST_F(Conform, ExternalDecoderJudgedByItsMeshFiles) {
  V3C_REQUIRE_STREAMS();
  const fs::path reference = dir_ / "reference";
  ASSERT_TRUE(test::extract_archive(
      vdmc("s1_ai_gvd").parent_path() / "s1_ai_gvd_decoded_obj.tar.xz", reference));
  // With the reference decoder's texture of frame 0 (its PNG next to the stream).
  fs::copy_file(vdmc("s1_ai_gvd").parent_path() / "s1_ai_gvd_0000_dec.png",
                reference / "s1_ai_gvd_0000_dec.png");
  const Json suite = make_suite(vdmc("s1_ai_gvd").string(),
                                " --by-reference --reference-meshes " + reference.string() +
                                    " --tolerance 0.01 --reference-textures " + reference.string());
  const fs::path manifest = write_json("meshes.json", suite);
  const fs::path script =
      write("decoder.sh",
            "#!/bin/sh\n"
            "# usage: decoder.sh REFERENCE STEM OUTDIR [move]\n"
            "cp \"$1/$2\"_*_dec.obj \"$1/$2\"_*_dec.png \"$3\"/ || exit 1\n"
            "[ -z \"$4\" ] || sed -i '0,/^v /s/^v /v 1/' \"$3/$2_0001_dec.obj\"\n");
  const std::string decoder =
      " --decoder 'sh " + script.string() + " " + reference.string() + " {stem} {outdir}";
  const test::RunResult good = run("conform " + manifest.string() + streams() + decoder + "'");
  EXPECT_EQ(good.code, 0) << good.out << good.err;
  // The file's sha256, parse and rewrite, 4 rounded hashes, 4 x 5 tolerance checks, the
  // texture's size and 3 planes; the log values untested (the script writes no log).
  EXPECT_NE(good.out.find("pass             s1_ai_gvd (31 checks passed, 173 untested"),
            std::string::npos)
      << good.out;

  const test::RunResult moved =
      run("conform " + manifest.string() + streams() + decoder + " move' --format json");
  EXPECT_EQ(moved.code, 4) << moved.err;
  const Json report = Json::parse(moved.out);
  const Json& s = stream_of(report, "s1_ai_gvd");
  EXPECT_EQ(s["verdict"], "fail");
  EXPECT_TRUE(s["reason"].get<std::string>().starts_with("frame 1, mesh mesh rounded6: expected"))
      << s["reason"];
  bool position_error = false;
  for (const Json& c : s["checks"]) {
    if (c["verdict"] != "fail") continue;
    EXPECT_EQ(c["frame"], 1) << c.dump();
    if (c["key"] == "max_position_error") {
      position_error = true;
      EXPECT_GT(std::stod(c["actual"].get<std::string>()), 0.01);
    }
  }
  EXPECT_TRUE(position_error) << moved.out;

  // v3c's decoder on the same manifest: exact PLY meshes, within 0.01 of the 6-digit OBJ files.
  const test::RunResult ours = run("conform " + manifest.string() + streams());
  EXPECT_EQ(ours.code, 0) << ours.out << ours.err;
}

// An external decoder that writes raw video (.yuv): each picture is judged on the reference
// decoders' picture logs, plane by plane, whole videos (as `v3c decode --video` writes them:
// V-DMC geometry and texture, V-PCC occupancy, two geometry maps and texture in TMC2's layout)
// and single-picture files named by frame; one changed sample fails its frame and plane.
TEST_F(Conform, ExternalDecoderJudgedByItsRawVideo) {
  V3C_REQUIRE_STREAMS();
  const fs::path vpcc = test::streams_dir() / "vpcc";
  const Json suite = {
      {"suite", "yuv"},
      {"streams", Json::array({{{"name", "s1"},
                                {"path", vdmc("s1_ai_gvd").string()},
                                {"reference_logs", vdmc("s1_ai_gvd").parent_path().string()}},
                               {{"name", "bunny"},
                                {"path", (vpcc / "bunny_vox9_RA_4f.vpcc").string()},
                                {"known_errors", {"rbsp-trailing-bits-missing"}},
                                {"reference_logs", (vpcc / "bunny_vox9_RA_4f_tmc2").string()}}})}};
  const fs::path manifest = write_json("yuv.json", suite);
  // split: the texture video as one file a frame; change: one chroma byte of frame 2.
  const fs::path script = write(
      "decoder.sh",
      "#!/bin/sh\n"
      "# usage: decoder.sh V3C STREAM OUTDIR [split|change]\n"
      "\"$1\" decode \"$2\" --video -o \"$3\" --no-png 2>/dev/null || exit 1\n"
      "cd \"$3\" && texture=$(ls *_avd_*_1024x1024_yuv420p10le.yuv 2>/dev/null) || exit 0\n"
      "picture=3145728\n"
      "if [ \"$4\" = split ]; then\n"
      "  for k in 0 1 2 3; do dd if=$texture of=tex_000${k}_1024x1024_yuv420p10le.yuv bs=$picture "
      "skip=$k count=1 2>/dev/null; done\n"
      "  rm $texture\n"
      "elif [ \"$4\" = change ]; then\n"
      "  printf '\\377' | dd of=$texture bs=1 seek=$((2 * picture + 2097152 + 10)) conv=notrunc "
      "2>/dev/null\n"
      "fi\n");
  const std::string decoder =
      " --decoder 'sh " + script.string() + " " + V3C_CLI_PATH + " {stream} {outdir}";
  for (const std::string mode : {"", " split"}) {
    SCOPED_TRACE(mode);
    const test::RunResult r =
        run("conform " + manifest.string() + decoder + mode + "' --format json");
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    const Json report = Json::parse(r.out);
    // s1: 2 videos of 4 pictures, 3 planes each and the size; bunny: occupancy (4 pictures),
    // geometry (2 maps, 8 pictures) and texture (8), TMC2's layout.
    const std::map<std::string, size_t> pictures = {{"s1", 28}, {"bunny", 66}};
    for (const auto& [name, count] : pictures) {
      size_t passed = 0;
      for (const Json& c : stream_of(report, name).at("checks"))
        if (c.at("kind") == "picture_log" && c.at("verdict") == "pass") ++passed;
      EXPECT_EQ(passed, count) << name;
    }
  }
  // v3c hash of a raw video file: per picture, the planes of the picture log's lines.
  const fs::path video = dir_ / "video";
  ASSERT_EQ(
      run("decode " + vdmc("s1_ai_gvd").string() + " --video --no-png -o " + video.string()).code,
      0);
  const test::RunResult hashed = run(
      "hash --format json " + (video / "unit003_gvd_atlas0_map0_256x128_yuv420p10le.yuv").string());
  ASSERT_EQ(hashed.code, 0) << hashed.err;
  const Json pictures = Json::parse(hashed.out).at(0).at("pictures");
  ASSERT_EQ(pictures.size(), 4u);
  const std::string log = test::slurp(vdmc("s1_ai_gvd").parent_path() /
                                      "s1_ai_gvd_GOF_0_conformance_dec_picture_log.txt");
  for (size_t k = 0; k < 4; ++k)
    EXPECT_NE(
        log.find(fmt::format(" IdxOutOrderCntVal = {},  MD5checksumChan0 = {},  "
                             "MD5checksumChan1 = {},  MD5checksumChan2 = {} ",
                             k, pictures[k][0].get<std::string>(),
                             pictures[k][1].get<std::string>(), pictures[k][2].get<std::string>())),
        std::string::npos)
        << k;
  std::ofstream(dir_ / "short_16x8_yuv420p.yuv") << "not a whole picture";
  const test::RunResult short_file = run("hash " + (dir_ / "short_16x8_yuv420p.yuv").string());
  EXPECT_EQ(short_file.code, 2);
  EXPECT_NE(short_file.err.find("19 bytes are not a whole number of 192-byte 16x8 yuv420p "
                                "pictures"),
            std::string::npos)
      << short_file.err;

  const test::RunResult changed =
      run("conform " + manifest.string() + decoder + " change' --format json");
  EXPECT_EQ(changed.code, 4) << changed.err;
  const Json changed_report = Json::parse(changed.out);
  const Json& s1 = stream_of(changed_report, "s1");
  EXPECT_EQ(s1["verdict"], "fail");
  EXPECT_TRUE(s1["reason"].get<std::string>().starts_with(
      "frame 2, picture_log picture.attribute.map0.attr0.part0 MD5checksumChan1: expected "))
      << s1["reason"];
}

// The verdicts that are not about values: a decoder that hangs, one that crashes, a negative
// stream, skipped streams, expected failures, a stream file missing or not the one the suite
// names.
TEST_F(Conform, TimeoutCrashNegativeSkipAndExpectedFailure) {
  V3C_REQUIRE_STREAMS();
  const std::string s1 = vdmc("s1_ai_gvd").string();
  std::vector<uint8_t> cut = test::read_file(s1);
  cut.resize(cut.size() / 2);
  const fs::path damaged = write_copy("cut.vdmc", cut);
  const Json suite = {
      {"suite", "verdicts"},
      {"streams",
       {{{"name", "hangs"},
         {"path", s1},
         {"decoder", "sleep 30"},
         {"reference_logs", vdmc("s1_ai_gvd").parent_path().string()}},
        {{"name", "crashes"},
         {"path", s1},
         {"decoder", "kill -SEGV $$"},
         {"reference_logs", vdmc("s1_ai_gvd").parent_path().string()}},
        {{"name", "negative"},
         {"path", damaged.string()},
         {"expect", {{"result", "error"}, {"exit_code", 3}}}},
        {{"name", "valid-but-expected-to-fail"},
         {"path", s1},
         {"expect", {{"result", "error"}}},
         {"expected_failure", "a test of expected failures"}},
        {{"name", "skipped"}, {"path", "nowhere.vdmc"}, {"skip", "not in this suite yet"}},
        {{"name", "missing"}, {"path", "nowhere.vdmc"}},
        {{"name", "other-file"},
         {"path", s1},
         {"sha256", std::string(64, '0')},
         {"reference_logs", vdmc("s1_ai_gvd").parent_path().string()}}}}};
  const test::RunResult r =
      run("conform " + write_json("verdicts.json", suite).string() + " --timeout 2 --format json");
  EXPECT_EQ(r.code, 4) << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_EQ(stream_of(report, "hangs")["verdict"], "timeout");
  EXPECT_EQ(stream_of(report, "crashes")["verdict"], "error");
  EXPECT_NE(stream_of(report, "crashes")["reason"].get<std::string>().find("signal 11"),
            std::string::npos);
  EXPECT_EQ(stream_of(report, "negative")["verdict"], "pass");
  EXPECT_EQ(stream_of(report, "valid-but-expected-to-fail")["verdict"], "expected-failure");
  EXPECT_EQ(stream_of(report, "skipped")["verdict"], "skipped");
  EXPECT_EQ(stream_of(report, "missing")["verdict"], "error");
  const Json& other = stream_of(report, "other-file");
  EXPECT_EQ(other["verdict"], "fail");
  EXPECT_TRUE(other["reason"].get<std::string>().starts_with("stream file sha256: expected 000"))
      << other["reason"];

  // Without the two decoders that misbehave and the wrong file, the suite passes (exit 0).
  Json rest = suite;
  rest["streams"].erase(6);
  rest["streams"].erase(5);
  rest["streams"].erase(1);
  rest["streams"].erase(0);
  const test::RunResult ok = run("conform " + write_json("rest.json", rest).string());
  EXPECT_EQ(ok.code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("3 streams: 1 pass, 1 skipped, 1 expected-failure"), std::string::npos)
      << ok.out;
}

// The negative suite (scripts/make-negative-suite.sh): every stream the malformed corpus declares
// invalid is refused by v3c's decoder, with its exit code for invalid streams; a "decoder" that
// accepts everything fails every one.
TEST_F(Conform, NegativeSuiteRefusedByOurDecoderOnly) {
  V3C_REQUIRE_STREAMS();
  const fs::path out = dir_ / "negative";
  const std::string make = std::string(V3C_MAKE_NEGATIVE_SUITE) + " " + V3C_MALFORMED_CASES + " " +
                           test::streams_dir().string() + " " + out.string() + " >/dev/null";
  ASSERT_EQ(std::system(make.c_str()), 0);
  const fs::path suite = out / "negative.json";
  size_t expected = 0;
  {
    std::ifstream in(V3C_MALFORMED_CASES);
    const Json corpus = Json::parse(in, nullptr, true, true);
    for (const Json& c : corpus["cases"])
      expected +=
          c["expect"]["exit"] == 3 && !c["stream"].get<std::string>().starts_with("example/");
  }
  ASSERT_GE(expected, 20u);
  const test::RunResult ours = run("conform " + suite.string() + " --format json");
  EXPECT_EQ(ours.code, 0) << ours.err;
  const Json report = Json::parse(ours.out);
  ASSERT_EQ(report["streams"].size(), expected);
  for (const Json& s : report["streams"]) {
    EXPECT_EQ(s["verdict"], "pass") << s["name"] << ": " << s["reason"];
    EXPECT_EQ(s["exit_code"], 3) << s["name"];
  }
  const test::RunResult lenient = run("conform " + suite.string() + " --decoder true");
  EXPECT_EQ(lenient.code, 4);
  EXPECT_NE(lenient.out.find(fmt::format("{} streams: {} fail", expected, expected)),
            std::string::npos)
      << lenient.out;
}

// s6 (3 submeshes in 2 tiles, signalled at level 2.2) is within every limit, as the reference
// decoder's checker found (its decoder.log: "Level Limits Tests ( passed / total): 3 / 3").
// Re-signalled at level 2.0 with v3c's writer, it exceeds the submeshes, tiles and atlas size of
// Table A-8, each named with its value and limit.
TEST_F(Conform, LevelLimitsOfTheSignalledLevel) {
  V3C_REQUIRE_STREAMS();
  const fs::path s6 = vdmc("s6_ai_3submesh_2tiles");
  EXPECT_NE(test::slurp(s6.parent_path() / "decoder.log")
                .find("Level Limits Tests ( passed / total): 3 / 3"),
            std::string::npos);
  const fs::path relevelled = dir_ / "s6_level_2_0.vdmc";
  relevel(s6, relevelled, 66, 60);
  const std::string logs = s6.parent_path().string();
  const Json suite = {
      {"suite", "levels"},
      {"streams",
       {{{"name", "signalled"}, {"path", s6.string()}, {"reference_logs", logs}},
        {{"name", "relevelled"}, {"path", relevelled.string()}, {"reference_logs", logs}}}}};
  const test::RunResult r =
      run("conform " + write_json("levels.json", suite).string() + " --format json");
  EXPECT_EQ(r.code, 4) << r.err;
  const Json report = Json::parse(r.out);
  const Json& signalled = stream_of(report, "signalled");
  EXPECT_EQ(signalled["verdict"], "pass") << signalled["reason"];
  size_t level_checks = 0;
  for (const Json& c : signalled["checks"]) level_checks += c["kind"] == "level";
  EXPECT_EQ(level_checks, 9u);  // 7 of the atlas log, 2 of the base-mesh log
  std::map<std::string, std::pair<std::string, std::string>> over;
  for (const Json& c : stream_of(report, "relevelled")["checks"])
    if (c["kind"] == "level" && c["verdict"] == "fail")
      over[c["key"]] = {c["expected"], c["actual"]};
  const std::map<std::string, std::pair<std::string, std::string>> expected = {
      {"ASPSFrameSize", {"<= 65536 (level 2.0, Table A-8)", "81920"}},
      {"NumSubmeshes", {"<= 1 (level 2.0, Table A-8)", "3"}},
      {"NumGeometryTilesAtlasFrame", {"<= 1 (level 2.0, Table A-8)", "2"}}};
  EXPECT_EQ(over, expected);
}

// A manifest that is not valid is refused, naming the member.
TEST_F(Conform, InvalidManifestNamesTheMember) {
  const test::RunResult unknown =
      run("conform " +
          write("bad.json", R"({"suite": "x", "streams": [{"name": "a", "path": "a", "nmae": 1}]})")
              .string());
  EXPECT_EQ(unknown.code, 3);
  EXPECT_NE(unknown.err.find("$.streams[0].nmae: not a member"), std::string::npos) << unknown.err;
  const test::RunResult sha =
      run("conform " +
          write("sha.json",
                R"({"suite": "x", "streams": [{"name": "a", "path": "a", "sha256": "12"}]})")
              .string());
  EXPECT_EQ(sha.code, 3);
  EXPECT_NE(sha.err.find("$.streams[0].sha256"), std::string::npos) << sha.err;
  const test::RunResult twice =
      run("conform " + write("twice.json", R"({"suite": "x", "streams": [{"name": "a", "path": "a"},
                                          {"name": "a", "path": "b"}]})")
                           .string());
  EXPECT_EQ(twice.code, 3);
  EXPECT_NE(twice.err.find("$.streams[1].name"), std::string::npos) << twice.err;
}

}  // namespace
}  // namespace v3c
