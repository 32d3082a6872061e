// The HTML report of `v3c stats --format html` (analyzer/html_report.hpp, docs/stats.md).
//
// html_report.*: the page as text, on documents built by hand after docs/stats.md: one document,
// no external reference of any kind, hostile names escaped, the document embedded intact, and
// missing or mistyped keys handled.
//
// html_report_browser.*: the page loaded in headless Chromium (`--dump-dom` prints the DOM after
// the load event, so after the report's script ran): the bar chart has one segment per (frame,
// component) with bits, the treemap has its rects, the tables their rows; header clicks sort
// numerically and treemap clicks zoom. No network request: Chromium writes every URL request of
// its network stack to a net log (`--log-net-log`); a request made by the page is one whose
// initiator is the page (Chromium's own background requests, to update and sign-in servers, have
// "not an origin" as initiator). A control page that does request http, https and ws URLs checks
// that the method sees such requests, and a copy of the report with an injected script that tries
// an <img>, fetch() and a WebSocket checks that the page's Content-Security-Policy stops them.
// Skipped, with the reason, when chromium is not installed (scripts/install-deps.sh installs it).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/html_page.hpp"
#include "support/streams.hpp"
#include "v3c/analyzer/html_report.hpp"

namespace v3c {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using test::BrowserRun;
using test::count_of;
using test::dom_text;
using test::element;
using test::file_url;
using test::find_chromium;
using test::has_class;
using test::load_in_chromium;
using test::local_reference;
using test::lower;
using test::page_requests;
using test::shell_quote;
using test::tags;
using test::url_attributes;
using test::write_text;

constexpr const char* kCsp =
    "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src "
    "'unsafe-inline'; script-src 'unsafe-inline'; img-src data:\">";

const std::string kHostileFile =
    "evil</script><script>alert(\"x\")</script><img src=x onerror=alert(1)>&amp;'"
    "//cdn.example/<!--.vdmc";
const std::string kHostileElement = "sei_x</script><b>&lt;bold</b>";

// ---------------------------------------------------------------------------------------------
// Documents built by hand following docs/stats.md.

Json unit_type_row(uint64_t units, uint64_t bits) {
  const uint64_t size_field = 16 * units, header = 32 * units;
  return Json{{"units", units},
              {"bits", bits},
              {"size_field_bits", size_field},
              {"header_bits", header},
              {"payload_bits", bits - size_field - header}};
}

Json node(const std::string& name, const std::string& kind, uint64_t bits,
          std::vector<Json> children = {}) {
  Json n = {{"name", name}, {"kind", kind}, {"count", 1}, {"bits", bits}};
  if (!children.empty()) n["children"] = children;
  return n;
}

// 2000 bytes: four unit types, three frames of four components (one with no displacement, one with
// 0 displacement bits), a tree of depth 4, pictures, patch modes, tiles, submeshes and `n_units`
// units (the units of the unit types, then made-up ones to fill a long table).
Json sample_doc(const std::string& file_name, int n_units = 4) {
  Json d;
  d["schema_version"] = 2;
  d["file"] = {{"name", file_name}, {"size", 2000}};
  d["total_bits"] = 16000;
  d["unparsed_bits"] = 0;
  d["sample_stream_header_bits"] = 8;
  d["by_unit_type"] = Json{{"V3C_VPS", unit_type_row(1, 368)},
                           {"V3C_AD", unit_type_row(1, 2400)},
                           {"V3C_BMD", unit_type_row(1, 6000)},
                           {"V3C_GVD", unit_type_row(1, 7224)}};
  Json units = Json::array();
  const char* types[] = {"V3C_VPS", "V3C_AD", "V3C_BMD", "V3C_GVD"};
  for (int i = 0; i < n_units; ++i) {
    units.push_back(Json{{"index", i},
                         {"type", types[i % 4]},
                         {"atlas_id", i == 0 ? Json(nullptr) : Json(0)},
                         {"attribute_index", nullptr},
                         {"map_index", i % 4 == 3 ? Json(0) : Json(nullptr)},
                         {"byte_offset", 1 + 100 * i},
                         {"bits", 368 + i},
                         {"size_field_bits", 16},
                         {"header_bits", 32},
                         {"payload_bits", 320 + i},
                         {"nal_units", i % 4 == 0 ? 0 : 3}});
  }
  d["units"] = units;
  d["by_nal_unit_type"] = Json::array({Json{{"unit_type", "V3C_AD"},
                                            {"nal_unit_type", "NAL_ASPS"},
                                            {"count", 1},
                                            {"bits", 800},
                                            {"size_field_bits", 8},
                                            {"header_bits", 16},
                                            {"payload_bits", 776},
                                            {"emulation_prevention_bits", 0},
                                            {"trailing_bits", 3}},
                                       Json{{"unit_type", "V3C_AD"},
                                            {"nal_unit_type", "NAL_IDR_N_LP"},
                                            {"count", 3},
                                            {"bits", 1500},
                                            {"size_field_bits", 24},
                                            {"header_bits", 48},
                                            {"payload_bits", 1428},
                                            {"emulation_prevention_bits", 8},
                                            {"trailing_bits", 12}},
                                       Json{{"unit_type", "V3C_GVD"},
                                            {"nal_unit_type", "IDR_W_RADL"},
                                            {"count", 2},
                                            {"bits", 7000},
                                            {"size_field_bits", 64},
                                            {"header_bits", 32},
                                            {"payload_bits", 6904},
                                            {"emulation_prevention_bits", 16},
                                            {"trailing_bits", 0}}});
  d["tree"] = node("file", "file", 16000,
                   {node("V3C_GVD", "unit_type", 7224,
                         {node("IDR_W_RADL", "nal_unit_type", 7000,
                               {node("slice_segment_data", "structure", 6000),
                                node("slice_segment_header", "structure", 1000,
                                     {node("slice_qp_delta", "element", 400),
                                      node("first_slice_segment_in_pic_flag", "element", 600)})})}),
                    node("V3C_BMD", "unit_type", 6000,
                         {node("NAL_BMSL_IDR", "nal_unit_type", 5800,
                               {node("base_mesh_sub_layer_rbsp", "structure", 5800,
                                     {node("mesh_coded_data", "element", 5000),
                                      node(kHostileElement, "element", 800)})})}),
                    node("V3C_AD", "unit_type", 2400,
                         {node("NAL_ASPS", "nal_unit_type", 800,
                               {node("atlas_sequence_parameter_set_rbsp", "structure", 760,
                                     {node("asps_frame_width", "element", 300),
                                      node("asps_frame_height", "element", 460)})}),
                          node("NAL_IDR_N_LP", "nal_unit_type", 1500)}),
                    node("V3C_VPS", "unit_type", 368,
                         {node("v3c_parameter_set", "structure", 320,
                               {node("ptl_level_idc", "element", 120),
                                node("vps_frame_width", "element", 200)})})});
  d["components"] = {"atlas", "base_mesh", "displacement", "geometry_video"};
  // Frame bits 6400, 900, 4924: sorted as numbers 900 < 4924 < 6400, as text "900" is last.
  d["frames"] = Json::array(
      {Json{{"frame", 0},
            {"bits", 6400},
            {"components", {{"atlas", 400}, {"base_mesh", 3000}, {"geometry_video", 3000}}}},
       Json{{"frame", 1},
            {"bits", 900},
            {"components",
             {{"atlas", 100}, {"base_mesh", 300}, {"displacement", 0}, {"geometry_video", 500}}}},
       Json{{"frame", 2},
            {"bits", 4924},
            {"components",
             {{"atlas", 500},
              {"base_mesh", 1500},
              {"displacement", 700},
              {"geometry_video", 2224}}}}});
  d["non_frame_bits"] = 16000 - (6400 + 900 + 4924);
  Json pictures = Json::array();
  for (int f = 0; f < 3; ++f) {
    pictures.push_back(Json{{"unit", 3},
                            {"type", "V3C_GVD"},
                            {"atlas_id", 0},
                            {"attribute_index", nullptr},
                            {"map_index", 0},
                            {"decode_index", f},
                            {"output_index", f},
                            {"poc", f},
                            {"nal_unit_type", f == 0 ? "IDR_W_RADL" : "TRAIL_R"},
                            {"slice_type", f == 0 ? "I" : "P"},
                            {"frame", f},
                            {"nal_units", 1},
                            {"bits", f == 0   ? 3000
                                     : f == 1 ? 500
                                              : 2224}});
  }
  d["pictures"] = pictures;
  d["patch_modes"] =
      Json::array({Json{{"atlas_id", 0}, {"mode", "I_MESH"}, {"count", 1}, {"bits", 600}}});
  d["tiles"] = Json::array({Json{{"atlas_id", 0}, {"tile_id", 0}, {"frames", 3}, {"bits", 1000}}});
  d["submeshes"] = Json::array({Json{{"atlas_id", 0},
                                     {"submesh_id", 0},
                                     {"layers", 3},
                                     {"bits", 4000},
                                     {"types", {{"I", 1}, {"P", 2}, {"SKIP", 0}}}},
                                Json{{"atlas_id", 0},
                                     {"submesh_id", 1},
                                     {"layers", 3},
                                     {"bits", 800},
                                     {"types", {{"I", 1}, {"P", 1}, {"SKIP", 1}}}}});
  return d;
}

// A V-PCC-like document with the least: no frames, no tree, no pictures, no submeshes.
Json minimal_doc() {
  Json d;
  d["schema_version"] = 2;
  d["file"] = {{"name", "empty.vpcc"}, {"size", 47}};
  d["total_bits"] = 376;
  d["unparsed_bits"] = 0;
  d["by_unit_type"] = Json{{"V3C_VPS", unit_type_row(1, 368)}};
  d["components"] = Json::array();
  d["frames"] = Json::array();
  d["non_frame_bits"] = 376;
  return d;
}

// ---------------------------------------------------------------------------------------------
// Text helpers.

// The text of the <script type="application/json" id="v3c-stats"> element, and the page without it.
std::pair<std::string, std::string> split_blob(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"v3c-stats\">";
  const std::size_t a = html.find(open);
  if (a == std::string::npos) return {};
  const std::size_t b = html.find("</script>", a + open.size());
  if (b == std::string::npos) return {};
  return {html.substr(a + open.size(), b - a - open.size()),
          html.substr(0, a + open.size()) + html.substr(b)};
}

// The checks shared by every page: one document, the CSP, and nothing that could load anything.
void expect_self_contained(const std::string& html) {
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count_of(lower(html), "<html"), 1u);
  EXPECT_EQ(count_of(lower(html), "</html>"), 1u);
  EXPECT_EQ(count_of(lower(html), "<body"), 1u);
  EXPECT_NE(html.find(kCsp), std::string::npos) << "the Content-Security-Policy meta is missing";
  // No absolute or protocol-relative URL anywhere, not even inside the script or the data.
  EXPECT_EQ(html.find("//"), std::string::npos) << html.substr(html.find("//") - 80, 160);
  const std::string l = lower(html);
  for (const char* bad :
       {"http:", "https:", "<link", "<iframe", "<object", "<embed", "<base", "<img", "@import",
        "url(", "fetch(", "xmlhttprequest", "websocket", "eventsource", "sendbeacon", "import(",
        "<form", "window.open", "location"}) {
    EXPECT_EQ(l.find(bad), std::string::npos) << "the page holds " << bad;
  }
  const auto [blob, rest] = split_blob(html);
  ASSERT_FALSE(blob.empty()) << "no JSON blob";
  // Nothing in the blob can end the script element or start markup.
  EXPECT_EQ(blob.find('<'), std::string::npos);
  EXPECT_EQ(blob.find('>'), std::string::npos);
  for (const auto& v : url_attributes(rest)) {
    EXPECT_TRUE(local_reference(v)) << "reference to " << v;
  }
}

// ---------------------------------------------------------------------------------------------
// The page as text.

TEST(html_report, OneSelfContainedDocument) {
  const std::string html = analyzer::html_report(sample_doc("s3_ld_inter_gvd.vdmc"));
  expect_self_contained(html);
  EXPECT_EQ(count_of(html, "<script"), 2u);  // the data and the drawing code
  EXPECT_EQ(count_of(html, "</script>"), 2u);
  EXPECT_EQ(count_of(html, "<style>"), 1u);
  EXPECT_NE(html.find("<script type=\"application/json\" id=\"v3c-stats\">"), std::string::npos);
  EXPECT_NE(html.find("<svg id=\"bar-chart\""), std::string::npos);
  EXPECT_NE(html.find("<svg id=\"treemap\""), std::string::npos);
  EXPECT_NE(html.find("<div id=\"tables\">"), std::string::npos);
  // The method of the checks above can fail: a reference, a URL, a second document.
  std::string bad = html;
  bad.insert(bad.find("</body>"), "<img src=\"x.png\">");
  EXPECT_FALSE(local_reference(url_attributes(bad).back()));
  EXPECT_EQ(url_attributes("<a href='#x'>x</a><p data-x=1 src = q.js>").size(), 2u);
  EXPECT_EQ(url_attributes("<a href='#x'>x</a><p data-x=1 src = q.js>").back(), "q.js");
}

TEST(html_report, HeaderHasTheTotals) {
  const std::string html = analyzer::html_report(sample_doc("s3_ld_inter_gvd.vdmc"));
  EXPECT_NE(html.find("<title>v3c stats: s3_ld_inter_gvd.vdmc</title>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"file\">s3_ld_inter_gvd.vdmc</span>"), std::string::npos);
  EXPECT_NE(html.find("<dt>file size</dt><dd>2,000 bytes</dd>"), std::string::npos);
  EXPECT_NE(html.find("<dt>total bits</dt><dd>16,000</dd>"), std::string::npos);
  EXPECT_NE(html.find("<dt>V3C units</dt><dd>4</dd>"), std::string::npos);
  EXPECT_NE(html.find("<dt>NAL units</dt><dd>6</dd>"), std::string::npos);
  EXPECT_NE(html.find("<dt>frames</dt><dd>3</dd>"), std::string::npos);
  EXPECT_NE(html.find("<dt>video pictures</dt><dd>3</dd>"), std::string::npos);
  EXPECT_NE(html.find("<dt>non-frame bits</dt><dd>3,776 (23.6%)</dd>"), std::string::npos);
  EXPECT_EQ(html.find("unparsed bits"), std::string::npos);  // shown only when there are some
  Json d = sample_doc("x.vdmc");
  d["unparsed_bits"] = 1234567;
  d["schema_version"] = 3;
  const std::string damaged = analyzer::html_report(d);
  EXPECT_NE(damaged.find("<dt>unparsed bits</dt><dd>1,234,567</dd>"), std::string::npos);
  EXPECT_NE(damaged.find("schema_version 3: this report was written for version 2"),
            std::string::npos);
}

TEST(html_report, EscapesAHostileFileName) {
  Json d = sample_doc(kHostileFile);
  d["components"].push_back("</script><svg onload=alert(1)>");
  const std::string html = analyzer::html_report(d);
  expect_self_contained(html);
  EXPECT_EQ(count_of(lower(html), "<script"), 2u);
  EXPECT_EQ(count_of(lower(html), "</script"), 2u);
  EXPECT_EQ(html.find("<svg onload"), std::string::npos);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_EQ(html.find("<!--"), std::string::npos);
  EXPECT_EQ(html.find(kHostileFile), std::string::npos);
  const std::string escaped =
      "evil&lt;&#47;script&gt;&lt;script&gt;alert(&quot;x&quot;)&lt;&#47;script&gt;&lt;img "
      "src=x onerror=alert(1)&gt;&amp;amp;&#39;&#47;&#47;cdn.example&#47;&lt;!--.vdmc";
  EXPECT_NE(html.find("<title>v3c stats: " + escaped + "</title>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"file\">" + escaped + "</span>"), std::string::npos);
  // In the JSON blob: escaped as JSON, and read back intact.
  const auto [blob, rest] = split_blob(html);
  EXPECT_NE(
      blob.find(
          "\"file\":{\"name\":\"evil\\u003c\\/script\\u003e\\u003cscript\\u003ealert(\\\"x\\\")"),
      std::string::npos);
  EXPECT_EQ(Json::parse(blob)["file"]["name"], kHostileFile);
}

TEST(html_report, EmbedsTheWholeDocument) {
  const Json d = sample_doc("s3_ld_inter_gvd.vdmc", 40);
  const std::string html = analyzer::html_report(d);
  const auto [blob, rest] = split_blob(html);
  const Json back = Json::parse(blob);
  EXPECT_EQ(back, d);
  EXPECT_EQ(back["tree"]["children"][1]["children"][0]["children"][0]["children"][1]["name"],
            kHostileElement);
  EXPECT_EQ(back["units"].size(), 40u);
  // Nothing of the data is in the markup but the header's totals.
  EXPECT_EQ(rest.find("asps_frame_width"), std::string::npos);
}

TEST(html_report, MissingKeys) {
  const std::string html = analyzer::html_report(minimal_doc());
  expect_self_contained(html);
  EXPECT_NE(html.find("id=\"no-frames\""), std::string::npos);
  EXPECT_NE(html.find("This stream has no frames: no bar chart."), std::string::npos);
  EXPECT_EQ(html.find("id=\"bar-chart\""), std::string::npos);
  EXPECT_NE(html.find("id=\"no-tree\""), std::string::npos);
  EXPECT_EQ(html.find("id=\"treemap\""), std::string::npos);
  EXPECT_NE(html.find("<dt>frames</dt><dd>0</dd>"), std::string::npos);
  EXPECT_NE(html.find("<dt>V3C units</dt><dd>1</dd>"), std::string::npos);  // from by_unit_type
  EXPECT_EQ(html.find("video pictures"), std::string::npos);
  // Keys of the wrong type, or no stats document at all: a page, no exception.
  Json wrong = sample_doc("w.vdmc");
  wrong["frames"] = "many";
  wrong["tree"] = 5;
  wrong["by_unit_type"] = Json::array({1, 2});
  wrong["by_nal_unit_type"] = Json{{"a", 1}};
  wrong["file"]["size"] = -3;
  wrong["total_bits"] = 1.5;
  for (const Json& doc :
       {wrong, Json(nullptr), Json::array({1, 2}), Json("stats"), Json::object()}) {
    std::string page;
    ASSERT_NO_THROW(page = analyzer::html_report(doc)) << doc.dump();
    expect_self_contained(page);
    EXPECT_NE(page.find("id=\"no-frames\""), std::string::npos) << doc.dump();
  }
  EXPECT_NE(analyzer::html_report(wrong).find("<dt>file size</dt><dd>-3 bytes</dd>"),
            std::string::npos);
  EXPECT_NE(analyzer::html_report(Json::array()).find("This is not a v3c stats document"),
            std::string::npos);
}

TEST(html_report, InvalidUtf8IsReplaced) {
  Json d = sample_doc(std::string("bad\xff\xfe name\x01.vdmc"));
  d["tree"]["children"][0]["name"] = std::string("\xc3(");
  std::string html;
  ASSERT_NO_THROW(html = analyzer::html_report(d));
  EXPECT_NE(html.find("bad\xEF\xBF\xBD\xEF\xBF\xBD name\xEF\xBF\xBD.vdmc"), std::string::npos);
  EXPECT_NO_THROW((void)Json(html).dump()) << "the page is not valid UTF-8";
}

// ---------------------------------------------------------------------------------------------
// In headless Chromium.

// The number of rows drawn in the body of table `id`, or -1 when there is no such table.
int table_rows(const std::string& dom, const std::string& id) {
  const std::string table = element(dom, "<table id=\"table-" + id + "\"", "</table>");
  if (table.empty()) return -1;
  return static_cast<int>(count_of(element(table, "<tbody>", "</tbody>"), "<tr>"));
}

void collect_paths(const Json& n, const std::string& parent, int depth,
                   std::vector<std::string>& out) {
  const std::string name = n["name"].get<std::string>();
  const std::string path = depth <= 1 ? name : parent + " / " + name;
  out.push_back(path);
  if (n.contains("children"))
    for (const auto& c : n["children"]) collect_paths(c, path, depth + 1, out);
}

class html_report_browser : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto c = find_chromium();
    if (!c) {
      GTEST_SKIP() << "chromium is not installed (not on the PATH, V3C_CHROMIUM not set): the "
                      "report is not checked in a browser. scripts/install-deps.sh installs it "
                      "(Debian package chromium); CI does.";
    }
    chromium_ = *c;
    work_ = fs::path(V3C_BINARY_DIR) / "tests" / "html_report" /
            ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(work_);
    fs::create_directories(work_);
  }

  // Loads the page and checks what every report must show: drawn, no error, no request, no
  // reference in the DOM to anything outside the page.
  BrowserRun load_report(const fs::path& page, const std::string& run_name,
                         bool dom_references = true) {
    BrowserRun r = load_in_chromium(chromium_, page, work_ / run_name);
    EXPECT_EQ(r.exit_code, 0) << r.log;
    EXPECT_NE(r.dom.find("<html lang=\"en\" data-report=\"drawn\">"), std::string::npos)
        << "the report's script did not finish: "
        << element(r.dom, "<p id=\"report-error\"", "</p>") << "\n"
        << r.log;
    std::string error;
    const auto requests = page_requests(r.net_log, error);
    EXPECT_TRUE(error.empty()) << error;
    for (const auto& url : requests) ADD_FAILURE() << "the page requested " << url;
    if (dom_references) {
      for (const auto& v : url_attributes(r.dom)) EXPECT_TRUE(local_reference(v)) << v;
    }
    return r;
  }

  std::string chromium_;
  fs::path work_;
};

// The method of the no-request check finds requests when a page makes them.
TEST_F(html_report_browser, NetLogSeesRequestsOfAPage) {
  const fs::path page = work_ / "control.html";
  write_text(page,
             "<!DOCTYPE html><html><body><img src=\"http://127.0.0.1:9/control.png\"><script>"
             "fetch('https://127.0.0.1:9/control.json').catch(function () {});"
             "try { new WebSocket('ws://127.0.0.1:9/control'); } catch (e) {}"
             "</script></body></html>");
  const BrowserRun r = load_in_chromium(chromium_, page, work_ / "control");
  ASSERT_EQ(r.exit_code, 0) << r.log;
  std::string error;
  const auto requests = page_requests(r.net_log, error);
  ASSERT_TRUE(error.empty()) << error;
  const std::set<std::string> got(requests.begin(), requests.end());
  EXPECT_TRUE(got.count("http://127.0.0.1:9/control.png")) << ::testing::PrintToString(requests);
  EXPECT_TRUE(got.count("https://127.0.0.1:9/control.json")) << ::testing::PrintToString(requests);
  EXPECT_TRUE(got.count("ws://127.0.0.1:9/control")) << ::testing::PrintToString(requests);
}

TEST_F(html_report_browser, ChartsAndTablesAreDrawn) {
  const Json d = sample_doc(kHostileFile, 1200);
  const fs::path page = work_ / "report.html";
  write_text(page, analyzer::html_report(d));
  const BrowserRun r = load_report(page, "report");
  const std::string& dom = r.dom;

  // One bar segment per (frame, component) with bits, in the component order.
  std::vector<std::pair<std::string, std::string>> expected, got;
  for (const auto& f : d["frames"])
    for (const auto& c : d["components"])
      if (f["components"].value(c.get<std::string>(), 0) > 0)
        expected.emplace_back(std::to_string(f["frame"].get<int>()), c.get<std::string>());
  for (const auto& rect : tags(dom, "rect"))
    if (has_class(rect, "bar-seg"))
      got.emplace_back(rect.at("data-frame"), rect.at("data-component"));
  EXPECT_EQ(expected.size(), 10u);
  EXPECT_EQ(got, expected);
  EXPECT_NE(dom.find("<title>frame 2 \xE2\x80\x94 displacement\n700 bits: 14.2% of the frame, "
                     "4.38% of the file</title>"),
            std::string::npos);
  EXPECT_GE(count_of(element(dom, "<svg id=\"bar-chart\"", "</svg>"), "<text"), 8u);  // ticks
  EXPECT_EQ(count_of(element(dom, "<ul id=\"bar-legend\"", "</ul>"), "<li"), 4u);

  // The treemap: a rect per node (the tree is small enough for all to show), each with its tip.
  std::vector<std::string> paths;
  collect_paths(d["tree"], "", 0, paths);
  const std::string treemap = element(dom, "<svg id=\"treemap\"", "</svg>");
  std::size_t nodes = 0;
  for (const auto& rect : tags(treemap, "rect")) nodes += has_class(rect, "tm-node");
  EXPECT_EQ(nodes, paths.size());
  for (const auto& p : paths) {
    EXPECT_NE(treemap.find("<title>" + dom_text(p) + "\n"), std::string::npos) << p;
  }
  EXPECT_NE(treemap.find("<title>V3C_BMD / NAL_BMSL_IDR / base_mesh_sub_layer_rbsp / " +
                         dom_text(kHostileElement) + "\n800 bits, 5.00% of the file"),
            std::string::npos);
  EXPECT_GE(count_of(treemap, "class=\"tm-label\""), 10u);

  // The tables, each with its rows; the units table shows its first 1000 of 1200.
  EXPECT_EQ(table_rows(dom, "unit-types"), 4);
  EXPECT_EQ(table_rows(dom, "nal-unit-types"), 3);
  EXPECT_EQ(table_rows(dom, "frames"), 3);
  EXPECT_EQ(table_rows(dom, "pictures"), 3);
  EXPECT_EQ(table_rows(dom, "patch-modes"), 1);
  EXPECT_EQ(table_rows(dom, "tiles"), 1);
  EXPECT_EQ(table_rows(dom, "submeshes"), 2);
  EXPECT_EQ(table_rows(dom, "units"), 1000);
  EXPECT_NE(dom.find("Showing the first 1,000 of 1,200 rows"), std::string::npos);
  const std::string frames = element(dom, "<table id=\"table-frames\"", "</table>");
  EXPECT_NE(frames.find("<th scope=\"col\" tabindex=\"0\" aria-sort=\"none\" data-col=\"bits\""),
            std::string::npos);
  EXPECT_NE(frames.find("<td class=\"num\">6,400</td><td class=\"num\">40.0%</td>"),
            std::string::npos);
  const std::string submeshes = element(dom, "<table id=\"table-submeshes\"", "</table>");
  EXPECT_NE(submeshes.find(">SKIP</th>"), std::string::npos);

  // The hostile name is text, not markup, after the script ran too.
  EXPECT_EQ(count_of(dom, "<script"), 2u);
  EXPECT_EQ(dom.find("<img"), std::string::npos);
  EXPECT_EQ(dom.find("<b>"), std::string::npos);
  EXPECT_NE(dom.find("<span class=\"file\">" + dom_text(kHostileFile) + "</span>"),
            std::string::npos);
}

// Clicks sort the tables (as numbers) and zoom the treemap; and the page's CSP stops requests
// that a script would try.
TEST_F(html_report_browser, SortZoomAndNoRequestEvenWhenTried) {
  const std::string report = analyzer::html_report(sample_doc("s3_ld_inter_gvd.vdmc", 1200));
  const std::string probe = R"js(<script>
(function () {
  var out = {};
  function column(id) {
    return Array.prototype.map.call(document.querySelectorAll('#table-' + id + ' tbody tr'),
      function (tr) { return tr.cells[0].textContent; }).join('|');
  }
  function click(e) { e.dispatchEvent(new MouseEvent('click', {bubbles: true})); }
  var bits = document.querySelector('#table-frames th[data-col="bits"]');
  bits.click(); out.frames_by_bits_first = column('frames');
  bits.click(); out.frames_by_bits_second = column('frames');
  out.aria = bits.getAttribute('aria-sort');
  document.querySelector('#table-unit-types th[data-col="unit_type"]').click();
  out.unit_types_by_name = column('unit-types');
  document.querySelector('#table-units th[data-col="bits"]').click();
  out.units_first_by_bits = column('units').split('|')[0];
  click(document.querySelector('#sec-units button.show-all'));
  out.units_rows_after_show_all = document.querySelectorAll('#table-units tbody tr').length;
  click(document.querySelector('#treemap rect.tm-group[data-rel="1"]'));
  out.zoomed_to = document.querySelector('#treemap-path .here').textContent;
  out.zoomed_rects = document.querySelectorAll('#treemap rect.tm-node').length;
  click(document.querySelector('#treemap rect.tm-current'));
  out.zoomed_out_to = document.querySelector('#treemap-path .here').textContent;
  var img = document.createElement('img');
  img.src = 'http://127.0.0.1:9/csp-probe.png';
  document.body.appendChild(img);
  try { fetch('https://127.0.0.1:9/csp-probe.json').catch(function () {}); } catch (e) {}
  try { new WebSocket('ws://127.0.0.1:9/csp-probe'); } catch (e) {}
  out.resources = performance.getEntriesByType('resource').map(function (e) { return e.name; });
  var pre = document.createElement('pre');
  pre.id = 'probe-result';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>)js";
  std::string page_text = report;
  page_text.insert(page_text.rfind("</body>"), probe);
  const fs::path page = work_ / "probe.html";
  write_text(page, page_text);
  // No request although the probe tried three (its <img> stays in the DOM: not checked there).
  const BrowserRun r = load_report(page, "probe", false);
  std::string result = element(r.dom, "<pre id=\"probe-result\">", "</pre>");
  ASSERT_FALSE(result.empty()) << "the probe did not run:\n" << r.log;
  result = result.substr(std::string("<pre id=\"probe-result\">").size());
  result.resize(result.size() - std::string("</pre>").size());
  const Json out = Json::parse(result);             // the probe's JSON has no & < >
  EXPECT_EQ(out["frames_by_bits_first"], "0|2|1");  // 6400, 4924, 900: descending, as numbers
  EXPECT_EQ(out["frames_by_bits_second"], "1|2|0");
  EXPECT_EQ(out["aria"], "ascending");
  EXPECT_EQ(out["unit_types_by_name"], "V3C_AD|V3C_BMD|V3C_GVD|V3C_VPS");
  EXPECT_EQ(out["units_first_by_bits"], "1,199");  // bits 368 + index: the last unit first
  EXPECT_EQ(out["units_rows_after_show_all"], 1200);
  EXPECT_EQ(out["zoomed_to"], "V3C_GVD");  // the largest unit type, drawn first
  EXPECT_EQ(out["zoomed_rects"], 6);       // V3C_GVD and the 5 nodes under it
  EXPECT_EQ(out["zoomed_out_to"], "file");
  EXPECT_EQ(out["resources"], Json::array());
}

TEST_F(html_report_browser, MissingKeys) {
  const fs::path page = work_ / "minimal.html";
  write_text(page, analyzer::html_report(minimal_doc()));
  const BrowserRun r = load_report(page, "minimal");
  EXPECT_NE(r.dom.find("This stream has no frames: no bar chart."), std::string::npos);
  EXPECT_EQ(r.dom.find("<svg"), std::string::npos);
  EXPECT_EQ(table_rows(r.dom, "unit-types"), 1);
  for (const char* absent :
       {"nal-unit-types", "frames", "pictures", "patch-modes", "tiles", "submeshes", "units"}) {
    EXPECT_EQ(table_rows(r.dom, absent), -1) << absent;
  }
}

// `v3c stats --format html` on a real V-DMC stream: the page the command writes carries the same
// document as `--format json`, and is drawn from it.
// The report of the streams with the most components, tiles and submeshes fits a 1400-pixel
// window: the page does not scroll sideways (wide tables scroll in their own box).
TEST_F(html_report_browser, FitsA1400PixelWindow) {
  V3C_REQUIRE_STREAMS();
  // The probe sees a page that is too wide (the control), as it would see a report.
  const std::string probe =
      "<script>window.addEventListener('load', function () {"
      "var d = document.documentElement;"
      "d.setAttribute('data-scroll-width', String(Math.max(d.scrollWidth, "
      "document.body.scrollWidth)));"
      "d.setAttribute('data-client-width', String(d.clientWidth));});</script>";
  const auto widths = [&](const std::string& page, const std::string& run) {
    const fs::path probed = work_ / (run + ".html");
    write_text(probed, page);
    const BrowserRun r = load_in_chromium(chromium_, probed, work_ / run, 1400);
    EXPECT_EQ(r.exit_code, 0) << r.log;
    const auto attrs = tags(r.dom, "html");
    if (attrs.empty() || !attrs[0].count("data-scroll-width")) {
      ADD_FAILURE() << "the probe did not run";
      return std::pair{0, 0};
    }
    return std::pair{std::stoi(attrs[0].at("data-scroll-width")),
                     std::stoi(attrs[0].at("data-client-width"))};
  };
  const auto [control_scroll, control_client] =
      widths("<!DOCTYPE html><html><body><div style=\"width: 2000px\">wide</div>" + probe +
                 "</body></html>",
             "control");
  EXPECT_GT(control_scroll, control_client);
  for (const char* name :
       {"vdmc/s6_ai_3submesh_2tiles/s6_ai_3submesh_2tiles.vdmc",
        "vdmc/s11_ra_inter_gvd/s11_ra_inter_gvd.vdmc", "vpcc/bunny_vox9_RA_4f.vpcc"}) {
    SCOPED_TRACE(name);
    const fs::path html = work_ / "report.html";
    const std::string cmd = std::string(V3C_CLI_PATH) + " stats " +
                            shell_quote((test::streams_dir() / name).string()) +
                            " --format html -o " + shell_quote(html.string());
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    // The probe after the report: the widths once the page is drawn.
    std::string page = test::file_text(html);
    const size_t body = page.rfind("</body>");
    ASSERT_NE(body, std::string::npos);
    page.insert(body, probe);
    const auto [scroll, client] = widths(page, "report");
    EXPECT_GT(client, 1300);  // the window is 1400 pixels wide, less a scroll bar
    EXPECT_LE(scroll, client) << "the page scrolls sideways in a 1400-pixel window";
  }
}

TEST_F(html_report_browser, RealStream) {
  V3C_REQUIRE_STREAMS();
  const fs::path stream = test::streams_dir() / "vdmc" / "s3_ld_inter_gvd" / "s3_ld_inter_gvd.vdmc";
  const fs::path json_path = work_ / "s3.json", html_path = work_ / "s3.html";
  for (const auto& [format, out] : {std::pair{"json", json_path}, std::pair{"html", html_path}}) {
    const std::string cmd = std::string(V3C_CLI_PATH) + " stats " + shell_quote(stream.string()) +
                            " --format " + format + " -o " + shell_quote(out.string()) + " 2> " +
                            shell_quote((work_ / "stderr").string());
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd << "\n"
                                                               << test::file_text(work_ / "stderr");
  }
  const Json d = Json::parse(test::file_text(json_path));
  const std::string html = test::file_text(html_path);
  expect_self_contained(html);
  EXPECT_EQ(Json::parse(split_blob(html).first), d);

  const BrowserRun r = load_report(html_path, "s3");
  const std::string& dom = r.dom;
  std::vector<std::pair<std::string, std::string>> expected, got;
  for (const auto& f : d["frames"])
    for (const auto& c : d["components"])
      if (f["components"].value(c.get<std::string>(), 0) > 0)
        expected.emplace_back(std::to_string(f["frame"].get<int>()), c.get<std::string>());
  for (const auto& rect : tags(dom, "rect"))
    if (has_class(rect, "bar-seg"))
      got.emplace_back(rect.at("data-frame"), rect.at("data-component"));
  EXPECT_FALSE(expected.empty());
  EXPECT_EQ(got, expected);

  // The treemap: a rect for the file and for every node of the tree with at least 1% of it.
  const std::string treemap = element(dom, "<svg id=\"treemap\"", "</svg>");
  std::vector<std::string> paths;
  const double total = d["total_bits"].get<double>();
  std::function<void(const Json&, const std::string&, int)> walk =
      [&](const Json& n, const std::string& parent, int depth) {
        const std::string path = depth <= 1 ? n["name"].get<std::string>()
                                            : parent + " / " + n["name"].get<std::string>();
        if (depth <= 3 && n["bits"].get<double>() >= 0.01 * total) paths.push_back(path);
        if (n.contains("children"))
          for (const auto& c : n["children"]) walk(c, path, depth + 1);
      };
  walk(d["tree"], "", 0);
  std::size_t nodes = 0;
  for (const auto& rect : tags(treemap, "rect")) nodes += has_class(rect, "tm-node");
  EXPECT_GE(nodes, paths.size());
  for (const auto& p : paths) {
    EXPECT_NE(treemap.find("<title>" + dom_text(p) + "\n"), std::string::npos) << p;
  }

  // Every table the document has, with its rows (at most 1000 drawn).
  const auto rows = [](const Json& v) {
    return static_cast<int>(std::min<std::size_t>(v.size(), 1000));
  };
  EXPECT_EQ(table_rows(dom, "unit-types"), rows(d["by_unit_type"]));
  for (const auto& [id, key] :
       {std::pair{"nal-unit-types", "by_nal_unit_type"}, std::pair{"frames", "frames"},
        std::pair{"pictures", "pictures"}, std::pair{"patch-modes", "patch_modes"},
        std::pair{"tiles", "tiles"}, std::pair{"submeshes", "submeshes"},
        std::pair{"groups", "groups"}, std::pair{"lods", "lods"}, std::pair{"units", "units"}}) {
    const int want = d.contains(key) && !d[key].empty() ? rows(d[key]) : -1;
    EXPECT_EQ(table_rows(dom, id), want) << id;
  }
  EXPECT_EQ(table_rows(dom, "lifespans"), rows(d["patch_coherence"]["lifespans"]));

  // One colour per component in every chart: a unit type's treemap box has the colour of its
  // component's bars.
  std::set<std::string> bar_fills, unit_type_fills;
  for (const auto& rect : tags(dom, "rect"))
    if (has_class(rect, "bar-seg")) bar_fills.insert(rect.at("fill"));
  for (const auto& rect : tags(treemap, "rect"))
    if (rect.count("data-kind") && rect.at("data-kind") == "unit_type" && rect.count("fill"))
      unit_type_fills.insert(rect.at("fill"));
  EXPECT_EQ(bar_fills.size(), 4u);  // atlas, base mesh, geometry and attribute video
  for (const std::string& fill : bar_fills) EXPECT_TRUE(unit_type_fills.count(fill)) << fill;
  // Occupancy as a percentage (s3's patches cover their frames: 1.0 in the JSON), and long
  // column names that may break after an underscore.
  const std::string frames = element(dom, "<table id=\"table-frames\"", "</table>");
  EXPECT_EQ(d["frames"][0]["occupancy"], 1.0);
  EXPECT_NE(frames.find("<td class=\"num\">100.0%</td>"), std::string::npos);
  EXPECT_NE(frames.find("carried_<wbr>patches"), std::string::npos);
}

}  // namespace
}  // namespace v3c
