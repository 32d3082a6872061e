// Element selection: pattern parsing, matching on hand-built event sequences, the match writers,
// and `v3c parse --select` on the real streams, checked against /work/shared/streams/MANIFEST.md.
#include "v3c/analyzer/element_select.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli.hpp"
#include "support/streams.hpp"
#include "support/tile_log.hpp"

namespace v3c {
namespace {

using analyzer::parse_select_condition;
using analyzer::parse_select_pattern;
using analyzer::SelectCondition;
using analyzer::SelectPattern;
using analyzer::SelectSegment;
using analyzer::SelectSink;
using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

SelectPattern pattern(const std::string& text) {
  SelectPattern p;
  const Status st = parse_select_pattern(text, p);
  EXPECT_TRUE(st.ok()) << text << ": " << (st.ok() ? "" : st.error().message);
  return p;
}

// ---- pattern parsing ----------------------------------------------------------------------

TEST(ElementSelectPattern, ParsesNamesSubscriptsAndWildcards) {
  const SelectPattern p = pattern("units[*].**.vps_frame_width.*.a[1][-2][*]");
  ASSERT_EQ(p.segments.size(), 5u);
  EXPECT_EQ(p.text, "units[*].**.vps_frame_width.*.a[1][-2][*]");

  EXPECT_EQ(p.segments[0].kind, SelectSegment::Kind::name);
  EXPECT_EQ(p.segments[0].name, "units");
  EXPECT_TRUE(p.segments[0].subscripted);
  ASSERT_EQ(p.segments[0].count, 1);
  EXPECT_TRUE(p.segments[0].sub[0].any);

  EXPECT_EQ(p.segments[1].kind, SelectSegment::Kind::any_many);

  EXPECT_EQ(p.segments[2].name, "vps_frame_width");
  EXPECT_FALSE(p.segments[2].subscripted);
  EXPECT_EQ(p.segments[2].count, 0);

  EXPECT_EQ(p.segments[3].kind, SelectSegment::Kind::any_one);

  const SelectSegment& a = p.segments[4];
  EXPECT_EQ(a.name, "a");
  ASSERT_EQ(a.count, 3);
  EXPECT_FALSE(a.sub[0].any);
  EXPECT_EQ(a.sub[0].value, 1);
  EXPECT_EQ(a.sub[1].value, -2);
  EXPECT_TRUE(a.sub[2].any);
}

TEST(ElementSelectPattern, AcceptsTheInt32Range) {
  // A name alone is that name anywhere: ** in front of it.
  EXPECT_EQ(pattern("a[2147483647]").segments[1].sub[0].value, 2147483647);
  EXPECT_EQ(pattern("a[-2147483648]").segments[1].sub[0].value, -2147483647 - 1);
  EXPECT_EQ(pattern("**").segments.size(), 1u);
  ASSERT_EQ(pattern("x").segments.size(), 2u);
  EXPECT_EQ(pattern("x").segments[0].kind, SelectSegment::Kind::any_many);
  EXPECT_EQ(pattern("x.y").segments.size(), 2u);
  EXPECT_EQ(pattern("*").segments.size(), 1u);
}

struct Malformed {
  const char* text;
  const char* message;  // the expected message, position included
};

TEST(ElementSelectPattern, MalformedFailsNamingThePosition) {
  const Malformed cases[] = {
      {"", "empty pattern at position 1"},
      {"a..b", "empty segment at position 3"},
      {".a", "empty segment at position 1"},
      {"a.", "empty segment at position 3"},
      {"a[", "expected a number or '*', found the end at position 3"},
      {"a[x]", "expected a number or '*', found 'x' at position 3"},
      {"a[]", "expected a number or '*', found ']' at position 3"},
      {"a[-]", "expected a number or '*', found '-' at position 3"},
      {"a[1", "expected ']', found the end at position 4"},
      {"a[1x]", "expected ']', found 'x' at position 4"},
      {"a[**]", "expected ']', found '*' at position 4"},
      {"a]", "expected '.' or '[', found ']' at position 2"},
      {"a b", "expected '.' or '[', found ' ' at position 2"},
      {"vps_*", "'*' must be a whole segment at position 5"},
      {"a.*x", "'*' must be a whole segment at position 4"},
      {"**x", "'**' must be a whole segment at position 3"},
      {"*[0]", "'*' must be a whole segment at position 2"},
      {"***", "'**' must be a whole segment at position 3"},
      {"a[1][2][3][4]", "more than 3 subscripts at position 11"},
      {"a[2147483648]", "subscript out of range at position 3"},
      {"a[-2147483649]", "subscript out of range at position 3"},
      {"[0]", "expected a name, '*' or '**', found '[' at position 1"},
  };
  for (const Malformed& c : cases) {
    SCOPED_TRACE(c.text);
    SelectPattern p;
    const Status st = parse_select_pattern(c.text, p);
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.error().message, c.message);
  }
}

// ---- matching on hand-built events ---------------------------------------------------------

class Recorder final : public analyzer::MatchWriter {
 public:
  void match(std::string_view path, const Element& e) override {
    paths.emplace_back(path);
    values.push_back(e.value);
  }
  void fact(std::string_view path, std::string_view value, bool) override {
    facts.emplace_back(std::string(path) + " = " + std::string(value));
  }
  std::vector<std::string> paths;
  std::vector<uint64_t> values;
  std::vector<std::string> facts;
};

// Names are built from their own buffers, so matching must compare the text, not the pointers.
class Names {
 public:
  const char* operator()(const std::string& s) {
    store_.push_back(std::make_unique<std::string>(s));
    return store_.back()->c_str();
  }

 private:
  std::vector<std::unique_ptr<std::string>> store_;
};

Element element(Name n, uint64_t value) {
  Element e;
  e.name = n;
  e.value = value;
  return e;
}

// units[0]: ssvu_v3c_unit_size, v3c_unit_header.vuh_unit_type, v3c_parameter_set with
// profile_tier_level.ptl_level_idc, vps_frame_width[0], vps_frame_width[1] and
// vps_map_absolute_coding_enabled_flag[0][1]; units[1]: v3c_unit_header.vuh_unit_type and two
// NAL units, the second with atlas_tile_layer_rbsp.atlas_tile_header.ath_type. Values count up
// from 1 in stream order.
void play(Sink& s) {
  Names n;
  s.begin(Name(n("units"), 0));
  s.element(element(n("ssvu_v3c_unit_size"), 1));
  s.begin(n("v3c_unit_header"));
  s.element(element(n("vuh_unit_type"), 2));
  s.end();
  s.begin(n("v3c_parameter_set"));
  s.begin(n("profile_tier_level"));
  s.element(element(n("ptl_level_idc"), 3));
  s.end();
  s.element(element(Name(n("vps_frame_width"), 0), 4));
  s.element(element(Name(n("vps_frame_width"), 1), 5));
  s.element(element(Name(n("vps_map_absolute_coding_enabled_flag"), 0, 1), 6));
  s.end();
  s.end();
  s.begin(Name(n("units"), 1));
  s.begin(n("v3c_unit_header"));
  s.element(element(n("vuh_unit_type"), 7));
  s.end();
  s.begin(Name(n("nal_units"), 0));
  s.begin(n("nal_unit_header"));
  s.element(element(n("nal_unit_type"), 8));
  s.end();
  s.end();
  s.begin(Name(n("nal_units"), 1));
  s.begin(n("nal_unit_header"));
  s.element(element(n("nal_unit_type"), 9));
  s.end();
  s.begin(n("atlas_tile_layer_rbsp"));
  s.begin(n("atlas_tile_header"));
  s.element(element(n("ath_type"), 10));
  s.end();
  s.end();
  s.end();
  s.end();
}

std::vector<uint64_t> selected(const std::vector<std::string>& texts) {
  std::vector<SelectPattern> patterns;
  for (const auto& t : texts) patterns.push_back(pattern(t));
  Recorder r;
  SelectSink sink(std::move(patterns), r);
  play(sink);
  EXPECT_EQ(sink.matches(), r.values.size());
  return r.values;
}
std::vector<uint64_t> selected(const std::string& text) {
  return selected(std::vector<std::string>{text});
}
using V = std::vector<uint64_t>;

// A scope's facts match by name as elements do, at their scope's path; a dead subtree's do not.
TEST(ElementSelectSink, SelectsFactsOfScopes) {
  Recorder r;
  SelectSink sink({pattern("units[*].offset"), pattern("codec")}, r);
  sink.begin(Name("units", 0));
  sink.attribute("offset", uint64_t{5});
  sink.attribute("size", uint64_t{44});
  sink.end();
  sink.begin(Name("units", 1));
  sink.attribute("offset", uint64_t{53});
  sink.begin("video_sub_bitstream");
  sink.attribute("codec", std::string_view("HEVC"));
  sink.attribute("offset", uint64_t{60});  // not a unit's
  sink.end();
  sink.end();
  EXPECT_EQ(r.facts, (std::vector<std::string>{"units[0].offset = 5", "units[1].offset = 53",
                                               "units[1].video_sub_bitstream.codec = HEVC"}));
  EXPECT_EQ(sink.matches(), 3u);
  EXPECT_EQ(sink.matches_of(0), 2u);
  EXPECT_EQ(sink.matches_of(1), 1u);
}

// Two atlas tile layers, each with its frame index as a fact after its header, inside a unit
// with its size; the second layer's header holds a scope of its own.
void play_layers(Sink& s) {
  s.begin(Name("units", 1));
  s.attribute("size", uint64_t{40});
  for (uint64_t frame = 0; frame < 2; ++frame) {
    s.begin(Name("nal_units", static_cast<int32_t>(frame)));
    s.begin("atlas_tile_layer_rbsp");
    s.begin("atlas_tile_header");
    s.element(element("ath_type", 10 + frame));
    if (frame == 1) {
      s.begin("ref_list_struct");
      s.attribute("atlas_frame_index", uint64_t{7});  // nearer than the layer's
      s.element(element("num_ref_entries", 20));
      s.end();
    }
    s.end();
    s.attribute("atlas_frame_index", frame);
    s.element(element("atdu_patch_mode", 30 + frame));
    s.end();
    s.end();
  }
  s.element(element("trailing", 40));  // in the unit, in no layer
  s.end();
}

std::vector<uint64_t> selected_where(const std::vector<std::string>& texts,
                                     const std::vector<SelectCondition>& conditions) {
  std::vector<SelectPattern> patterns;
  for (const auto& t : texts) patterns.push_back(pattern(t));
  Recorder r;
  SelectSink sink(std::move(patterns), r, conditions);
  play_layers(sink);
  EXPECT_EQ(sink.matches(), r.values.size() + r.facts.size());
  return r.values;
}

// The nearest scope with the fact decides, for the elements before the fact too; a match in no
// scope with the fact is dropped; conditions all hold; the matches keep stream order.
TEST(ElementSelectSink, WhereKeepsTheMatchesOfScopesWhoseFactHasTheValue) {
  const std::vector<std::string> all{"**.ath_type", "**.num_ref_entries", "**.atdu_patch_mode",
                                     "**.trailing"};
  EXPECT_EQ(selected_where(all, {}), (V{10, 30, 11, 20, 31, 40}));
  EXPECT_EQ(selected_where(all, {{"atlas_frame_index", "0"}}), (V{10, 30}));
  EXPECT_EQ(selected_where(all, {{"atlas_frame_index", "1"}}), (V{11, 31}));
  EXPECT_EQ(selected_where(all, {{"atlas_frame_index", "7"}}), (V{20}));
  EXPECT_EQ(selected_where(all, {{"size", "40"}}), (V{10, 30, 11, 20, 31, 40}));
  EXPECT_EQ(selected_where(all, {{"size", "40"}, {"atlas_frame_index", "1"}}), (V{11, 31}));
  EXPECT_EQ(selected_where(all, {{"size", "41"}, {"atlas_frame_index", "1"}}), V{});
  EXPECT_EQ(selected_where(all, {{"submesh_id", "0"}}), V{});
  // A fact selected is inside its own scope.
  Recorder r;
  SelectSink sink({pattern("atlas_frame_index")}, r, {{"atlas_frame_index", "1"}});
  play_layers(sink);
  EXPECT_EQ(r.facts, std::vector<std::string>{
                         "units[1].nal_units[1].atlas_tile_layer_rbsp.atlas_frame_index = 1"});
}

TEST(ElementSelectCondition, IsKeyEqualsValue) {
  SelectCondition c;
  ASSERT_TRUE(parse_select_condition("atlas_frame_index=12", c).ok());
  EXPECT_EQ(c.key, "atlas_frame_index");
  EXPECT_EQ(c.value, "12");
  ASSERT_TRUE(parse_select_condition("submesh_type=", c).ok());
  EXPECT_EQ(c.value, "");
  EXPECT_FALSE(parse_select_condition("atlas_frame_index", c).ok());
  EXPECT_FALSE(parse_select_condition("=1", c).ok());
  EXPECT_FALSE(parse_select_condition("a.b=1", c).ok());
}

TEST(ElementSelectSink, GivesTheFullPathOfAMatch) {
  Recorder r;
  SelectSink sink({pattern("**.vps_frame_width"), pattern("**.ath_type")}, r);
  play(sink);
  EXPECT_EQ(r.paths, (std::vector<std::string>{
                         "units[0].v3c_parameter_set.vps_frame_width[0]",
                         "units[0].v3c_parameter_set.vps_frame_width[1]",
                         "units[1].nal_units[1].atlas_tile_layer_rbsp.atlas_tile_header.ath_type",
                     }));
}

TEST(ElementSelectSink, MatchesAnExactPath) {
  EXPECT_EQ(selected("units[0].v3c_unit_header.vuh_unit_type"), V{2});
  EXPECT_EQ(selected("units[1].v3c_unit_header.vuh_unit_type"), V{7});
  EXPECT_EQ(selected("units[0].v3c_parameter_set.profile_tier_level.ptl_level_idc"), V{3});
  EXPECT_EQ(selected("units[2].v3c_unit_header.vuh_unit_type"), V{});
}

TEST(ElementSelectSink, ASegmentWithoutSubscriptsTakesAnySubscripts) {
  EXPECT_EQ(selected("units.v3c_unit_header.vuh_unit_type"), (V{2, 7}));
  EXPECT_EQ(selected("units[0].v3c_parameter_set.vps_frame_width"), (V{4, 5}));
  EXPECT_EQ(selected("units[0].v3c_parameter_set.vps_map_absolute_coding_enabled_flag"), V{6});
}

TEST(ElementSelectSink, ExplicitSubscriptsMatchExactly) {
  EXPECT_EQ(selected("units[0].v3c_parameter_set.vps_frame_width[1]"), V{5});
  EXPECT_EQ(selected("units[*].v3c_parameter_set.vps_frame_width[*]"), (V{4, 5}));
  EXPECT_EQ(selected("units[0].v3c_parameter_set.vps_map_absolute_coding_enabled_flag[0][1]"),
            V{6});
  EXPECT_EQ(selected("units[0].v3c_parameter_set.vps_map_absolute_coding_enabled_flag[*][*]"),
            V{6});
  // The number of subscripts counts too.
  EXPECT_EQ(selected("units[0].v3c_parameter_set.vps_map_absolute_coding_enabled_flag[*]"), V{});
  EXPECT_EQ(selected("units[0].v3c_parameter_set.vps_map_absolute_coding_enabled_flag[0][0]"), V{});
  EXPECT_EQ(selected("units[0][0].v3c_unit_header.vuh_unit_type"), V{});
  EXPECT_EQ(selected("units[0].v3c_unit_header[0].vuh_unit_type"), V{});
}

TEST(ElementSelectSink, StarIsExactlyOneSegment) {
  EXPECT_EQ(selected("units[0].*.vuh_unit_type"), V{2});
  EXPECT_EQ(selected("*.*.vuh_unit_type"), (V{2, 7}));
  EXPECT_EQ(selected("*.vuh_unit_type"), V{});
  EXPECT_EQ(selected("*.*.*.vuh_unit_type"), V{});
  EXPECT_EQ(selected("units[1].*.*.nal_unit_type"), (V{8, 9}));
  EXPECT_EQ(selected("units[1].*.nal_unit_type"), V{});
  EXPECT_EQ(selected("units[1].*.*.*.ath_type"), V{10});
  EXPECT_EQ(selected("*.*"), V{1});
  EXPECT_EQ(selected("units[0].*"), V{1});
}

TEST(ElementSelectSink, DoubleStarIsAnyNumberOfSegments) {
  EXPECT_EQ(selected("**.nal_unit_type"), (V{8, 9}));
  EXPECT_EQ(selected("**.ath_type"), V{10});
  EXPECT_EQ(selected("**"), (V{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(selected("units[0].**"), (V{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(selected("units[1].**.nal_unit_header.**"), (V{8, 9}));
  // None at all.
  EXPECT_EQ(selected("units[0].v3c_parameter_set.**.vps_frame_width"), (V{4, 5}));
  EXPECT_EQ(selected("**.units[1].**.ath_type"), V{10});
  EXPECT_EQ(selected("**.**.ath_type"), V{10});
  EXPECT_EQ(selected("**.v3c_parameter_set.**"), (V{3, 4, 5, 6}));
  EXPECT_EQ(selected("**.nal_units[1].**"), (V{9, 10}));
  EXPECT_EQ(selected("**.*.*.*.ath_type"), V{10});
  EXPECT_EQ(selected("**.*.*.*.*.ath_type"), V{10});
  EXPECT_EQ(selected("**.*.*.*.*.*.ath_type"), V{});
  EXPECT_EQ(selected("units[1].**.vuh_unit_type.**"), V{7});
}

TEST(ElementSelectSink, SelectsElementsNotStructures) {
  EXPECT_EQ(selected("units[0].v3c_unit_header"), V{});
  EXPECT_EQ(selected("units[1]"), V{});
  EXPECT_EQ(selected("**.atlas_tile_header"), V{});
}

TEST(ElementSelectSink, SeveralPatternsGiveTheUnionInStreamOrder) {
  EXPECT_EQ(selected({"**.ath_type", "units[0].v3c_parameter_set.vps_frame_width[0]",
                      "**.vuh_unit_type"}),
            (V{2, 4, 7, 10}));
  // An element that two patterns select comes once.
  EXPECT_EQ(selected({"**.nal_unit_type", "units[1].**", "**"}),
            (V{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(selected(std::vector<std::string>{}), V{});
}

TEST(ElementSelectSink, MatchingResumesAfterADeadSubtreeAndSurvivesExtraEnds) {
  std::vector<SelectPattern> patterns;
  patterns.push_back(pattern("units[1].**.nal_unit_type"));
  Recorder r;
  SelectSink sink(std::move(patterns), r);
  play(sink);
  sink.end();
  sink.end();
  play(sink);
  EXPECT_EQ(r.values, (V{8, 9, 8, 9}));
}

// ---- match writers -------------------------------------------------------------------------

std::string written(const std::function<std::unique_ptr<analyzer::MatchWriter>(std::FILE*)>& make,
                    const std::function<void(analyzer::MatchWriter&)>& feed) {
  std::FILE* f = std::tmpfile();
  EXPECT_NE(f, nullptr);
  {
    auto w = make(f);
    w->begin();
    feed(*w);
    w->finish();
  }
  std::string out(static_cast<size_t>(std::ftell(f)), '\0');
  std::rewind(f);
  EXPECT_EQ(std::fread(out.data(), 1, out.size(), f), out.size());
  std::fclose(f);
  return out;
}

void three_kinds(analyzer::MatchWriter& w) {
  Element named;
  named.name = "vuh_unit_type";
  named.desc = Desc::u;
  named.width = 5;
  named.bit = 48;
  named.len = 5;
  named.value = 1;
  named.value_name = "V3C_AD";
  w.match("units[1].v3c_unit_header.vuh_unit_type", named);

  Element negative;
  negative.desc = Desc::se;
  negative.bit = 100;
  negative.len = 5;
  negative.value = static_cast<uint64_t>(int64_t{-3});
  negative.is_signed = true;
  w.match("a.b[2]", negative);

  Element bytes;
  bytes.desc = Desc::bytes;
  bytes.bit = 800;
  bytes.len = 22 * 8;
  bytes.value = 22;
  w.match("units[4].nal_units[0].nal_unit_payload", bytes);
}

TEST(ElementSelectWriter, Text) {
  const std::string out =
      written([](std::FILE* f) { return analyzer::make_text_match_writer(f, false); }, three_kinds);
  EXPECT_EQ(out,
            "units[1].v3c_unit_header.vuh_unit_type = 1 (V3C_AD)\n"
            "a.b[2] = -3\n"
            "units[4].nal_units[0].nal_unit_payload = 22 bytes\n");
}

TEST(ElementSelectWriter, TextValuesOnly) {
  const std::string out =
      written([](std::FILE* f) { return analyzer::make_text_match_writer(f, true); }, three_kinds);
  EXPECT_EQ(out, "1\n-3\n22\n");
}

TEST(ElementSelectWriter, JsonDocument) {
  const std::string out = written(analyzer::make_json_match_writer, three_kinds);
  const Json j = Json::parse(out);
  EXPECT_EQ(j, Json::parse(R"js({"schema_version":2,"matches":[
    {"path":"units[1].v3c_unit_header.vuh_unit_type","value":1,"name":"V3C_AD",
     "desc":"u(5)","bit":48,"len":5},
    {"path":"a.b[2]","value":-3,"desc":"se(v)","bit":100,"len":5},
    {"path":"units[4].nal_units[0].nal_unit_payload","value":22,"desc":"b(8)","bit":800,
     "len":176}]})js"));
  // Keys in the documented order.
  std::vector<std::string> keys;
  for (const auto& [k, v] : j["matches"][0].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"path", "value", "name", "desc", "bit", "len"}));
}

TEST(ElementSelectWriter, JsonDocumentWithoutMatches) {
  const std::string out = written(analyzer::make_json_match_writer, [](analyzer::MatchWriter&) {});
  EXPECT_EQ(Json::parse(out), Json::parse(R"({"schema_version":2,"matches":[]})"));
}

TEST(ElementSelectWriter, Ndjson) {
  const std::string out = written(analyzer::make_ndjson_match_writer, three_kinds);
  std::istringstream lines(out);
  std::vector<Json> docs;
  for (std::string line; std::getline(lines, line);) docs.push_back(Json::parse(line));
  ASSERT_EQ(docs.size(), 3u);
  EXPECT_EQ(docs[0]["name"], "V3C_AD");
  EXPECT_EQ(docs[1]["value"], -3);
  EXPECT_FALSE(docs[1].contains("name"));
  EXPECT_EQ(docs[2]["desc"], "b(8)");
  EXPECT_EQ(docs[2]["value"], 22);
}

// ---- the command line on the real streams --------------------------------------------------

using test::RunResult;

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class ElementSelectCli : public test::CliTest {
 protected:
  // `v3c parse FILE ARGS`, expected to succeed; its stdout lines.
  std::vector<std::string> select(const fs::path& file, const std::string& args) {
    const RunResult r = run("parse " + file.string() + " " + args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    return lines_of(r.out);
  }
  static fs::path vpcc(const std::string& name) { return test::streams_dir() / "vpcc" / name; }
  static fs::path vdmc(const std::string& name) {
    return test::streams_dir() / "vdmc" / name / (name + ".vdmc");
  }
};

// The "V3C units (payload bytes)" column of the MANIFEST, and the V-PCC unit order.
struct StreamUnits {
  fs::path file;
  std::vector<std::pair<std::string, uint64_t>> units;
};

std::vector<StreamUnits> manifest_units() {
  auto d = [](const std::string& name) {
    return test::streams_dir() / "vdmc" / name / (name + ".vdmc");
  };
  const fs::path vp = test::streams_dir() / "vpcc";
  return {
      {vp / "bunny_vox9_AI_2f.vpcc", {{"VPS", 33}}},
      {vp / "bunny_vox9_RA_4f.vpcc", {{"VPS", 33}}},
      {d("s1_ai_gvd"), {{"VPS", 44}, {"AD", 224}, {"BMD", 4329}, {"GVD", 4094}, {"AVD", 45647}}},
      {d("s2_ai_acd"), {{"VPS", 41}, {"AD", 141}, {"BMD", 4329}, {"ADD", 3894}, {"AVD", 45530}}},
      {d("s3_ld_inter_gvd"),
       {{"VPS", 44}, {"AD", 302}, {"BMD", 5546}, {"GVD", 6931}, {"AVD", 77630}}},
      {d("s4_ai_lossless"), {{"VPS", 38}, {"AD", 52}, {"BMD", 34065}, {"AVD", 797496}}},
      {d("s5_ld_inter_acd"),
       {{"VPS", 41}, {"AD", 124}, {"BMD", 4024}, {"ADD", 4995}, {"AVD", 60399}}},
      {d("s6_ai_3submesh_2tiles"),
       {{"VPS", 44}, {"AD", 465}, {"BMD", 6501}, {"GVD", 7163}, {"AVD", 38455}}},
      {d("s7_ai_draco_basemesh"),
       {{"VPS", 44}, {"AD", 180}, {"BMD", 3970}, {"GVD", 3111}, {"AVD", 34083}}},
      {d("s8_ai_packed_video"), {{"VPS", 75}, {"AD", 180}, {"BMD", 3258}, {"PVD", 37489}}},
      {d("s9_ai_lod_patches"),
       {{"VPS", 44}, {"AD", 196}, {"BMD", 3258}, {"GVD", 3104}, {"AVD", 34083}}},
      {d("s10_ai_disp3d_444"),
       {{"VPS", 44}, {"AD", 259}, {"BMD", 3258}, {"GVD", 3134}, {"AVD", 34152}}},
      {d("s11_ra_inter_gvd"),
       {{"VPS", 44}, {"AD", 444}, {"BMD", 6204}, {"GVD", 8192}, {"AVD", 75924}}},
      {d("s12_ai_lodquant_adaptive"),
       {{"VPS", 44}, {"AD", 180}, {"BMD", 3258}, {"GVD", 8304}, {"AVD", 34186}}},
      {d("s13_ai_geometry_only"), {{"VPS", 35}, {"AD", 175}, {"BMD", 3258}, {"GVD", 3105}}},
  };
}

TEST_F(ElementSelectCli, UnitTypesAreTheManifestsInOrder) {
  V3C_REQUIRE_STREAMS();
  for (const StreamUnits& s : manifest_units()) {
    SCOPED_TRACE(s.file.string());
    const RunResult r = run("parse " + s.file.string() +
                            " --select 'units[*].v3c_unit_header.vuh_unit_type' --format json");
    ASSERT_EQ(r.code, 0) << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j["schema_version"], 2);
    std::vector<std::string> names;
    for (const Json& m : j["matches"]) names.push_back(m.value("name", std::string("?")));
    std::vector<std::string> expected;
    if (s.file.extension() == ".vpcc") {
      expected = {"V3C_VPS", "V3C_AD", "V3C_OVD", "V3C_GVD", "V3C_AVD"};
    } else {
      for (const auto& [type, size] : s.units) expected.push_back("V3C_" + type);
    }
    EXPECT_EQ(names, expected);
  }
}

TEST_F(ElementSelectCli, UnitSizesAreTheManifestsPayloadBytes) {
  V3C_REQUIRE_STREAMS();
  for (const StreamUnits& s : manifest_units()) {
    SCOPED_TRACE(s.file.string());
    const auto got = select(s.file, "--select 'units[*].ssvu_v3c_unit_size' --values-only");
    ASSERT_GE(got.size(), s.units.size());
    if (s.file.extension() != ".vpcc") {
      EXPECT_EQ(got.size(), s.units.size());
    }
    for (size_t i = 0; i < s.units.size(); ++i)
      EXPECT_EQ(got[i], std::to_string(s.units[i].second)) << "unit " << i;
    // The facts of each unit: its size, and where its header starts, one unit after the other
    // (their size fields between them) to the end of the file.
    const auto sizes = select(s.file, "--select 'units[*].size' --values-only");
    const auto offsets = select(s.file, "--select 'units[*].offset' --values-only");
    const auto precision =
        select(s.file, "--select ssvh_unit_size_precision_bytes_minus1 --values-only");
    ASSERT_EQ(sizes, got);
    ASSERT_EQ(offsets.size(), got.size());
    ASSERT_EQ(precision.size(), 1u);
    uint64_t at = 1;  // the sample stream header
    for (size_t i = 0; i < sizes.size(); ++i) {
      at += std::stoull(precision[0]) + 1;
      EXPECT_EQ(offsets[i], std::to_string(at)) << "unit " << i;
      at += std::stoull(sizes[i]);
    }
    EXPECT_EQ(at, fs::file_size(s.file));
  }
}

// Facts are selected as elements are: in JSON with "fact": true, a video unit's codec a string.
TEST_F(ElementSelectCli, FactsOfScopesAreSelected) {
  V3C_REQUIRE_STREAMS();
  const fs::path s3 = test::streams_dir() / "vdmc" / "s3_ld_inter_gvd" / "s3_ld_inter_gvd.vdmc";
  const RunResult r =
      run("parse " + s3.string() + " --select codec --select atlas_frame_index " + "--format json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = Json::parse(r.out);
  std::vector<std::string> frames, codecs;
  for (const Json& m : j["matches"]) {
    EXPECT_EQ(m["fact"], true);
    if (m["path"].get<std::string>().ends_with(".codec")) codecs.push_back(m["value"]);
    if (m["path"].get<std::string>().ends_with(".atlas_frame_index"))
      frames.push_back(m["value"].dump());
  }
  EXPECT_EQ(codecs, (std::vector<std::string>{"HEVC", "HEVC"}));  // its GVD and AVD units
  // The MANIFEST's 8 frames, one tile each.
  EXPECT_EQ(frames, (std::vector<std::string>{"0", "1", "2", "3", "4", "5", "6", "7"}));
}

TEST_F(ElementSelectCli, VpccUnitHeaderLinesAndPositions) {
  V3C_REQUIRE_STREAMS();
  EXPECT_EQ(
      select(vpcc("bunny_vox9_AI_2f.vpcc"), "--select 'units[*].v3c_unit_header.vuh_unit_type'"),
      (std::vector<std::string>{
          "units[0].v3c_unit_header.vuh_unit_type = 0 (V3C_VPS)",
          "units[1].v3c_unit_header.vuh_unit_type = 1 (V3C_AD)",
          "units[2].v3c_unit_header.vuh_unit_type = 2 (V3C_OVD)",
          "units[3].v3c_unit_header.vuh_unit_type = 3 (V3C_GVD)",
          "units[4].v3c_unit_header.vuh_unit_type = 4 (V3C_AVD)",
      }));
  // One header byte 0x80 then a 5-byte unit size: the first unit header starts at byte 6.
  const RunResult r = run("parse " + vpcc("bunny_vox9_AI_2f.vpcc").string() +
                          " --select units[0].v3c_unit_header.vuh_unit_type --format ndjson");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(Json::parse(lines[0]),
            Json::parse(R"js({"path":"units[0].v3c_unit_header.vuh_unit_type","value":0,
                "name":"V3C_VPS","desc":"u(5)","bit":48,"len":5})js"));
}

TEST_F(ElementSelectCli, VpccAtlasNalUnitsAreTheManifests) {
  V3C_REQUIRE_STREAMS();
  // ASPS (36), AFPS (37), one IDR_N_LP (23) a frame, EOB (41).
  EXPECT_EQ(
      select(vpcc("bunny_vox9_AI_2f.vpcc"), "--select 'units[1].**.nal_unit_type' --values-only"),
      (std::vector<std::string>{"36", "37", "23", "23", "41"}));
  EXPECT_EQ(
      select(vpcc("bunny_vox9_RA_4f.vpcc"), "--select 'units[1].**.nal_unit_type' --values-only"),
      (std::vector<std::string>{"36", "37", "23", "23", "23", "23", "41"}));
  EXPECT_EQ(select(vpcc("bunny_vox9_AI_2f.vpcc"),
                   "--select 'units[1].nal_units[*].nal_unit_header.nal_unit_type'"),
            (std::vector<std::string>{
                "units[1].nal_units[0].nal_unit_header.nal_unit_type = 36 (NAL_ASPS)",
                "units[1].nal_units[1].nal_unit_header.nal_unit_type = 37 (NAL_AFPS)",
                "units[1].nal_units[2].nal_unit_header.nal_unit_type = 23 (NAL_IDR_N_LP)",
                "units[1].nal_units[3].nal_unit_header.nal_unit_type = 23 (NAL_IDR_N_LP)",
                "units[1].nal_units[4].nal_unit_header.nal_unit_type = 41 (NAL_EOB)",
            }));
  // The sample stream NAL header 0x20: 2-byte sizes.
  EXPECT_EQ(
      select(vpcc("bunny_vox9_RA_4f.vpcc"),
             "--select units[1].sample_stream_nal_header.ssnh_unit_size_precision_bytes_minus1"
             " --values-only"),
      (std::vector<std::string>{"1"}));
}

TEST_F(ElementSelectCli, VpccParameterSetIsTheManifests) {
  V3C_REQUIRE_STREAMS();
  const std::string ptl = "units[0].v3c_parameter_set.profile_tier_level.";
  for (const char* name : {"bunny_vox9_AI_2f.vpcc", "bunny_vox9_RA_4f.vpcc"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(
        select(vpcc(name),
               "--values-only --select 'sample_stream_v3c_header.*'"
               " --select " +
                   ptl + "ptl_tier_flag --select " + ptl + "ptl_profile_codec_group_idc --select " +
                   ptl + "ptl_profile_toolset_idc --select " + ptl +
                   "ptl_profile_reconstruction_idc --select " + ptl +
                   "ptl_max_decodes_idc --select " + ptl + "ptl_level_idc"),
        (std::vector<std::string>{"4", "0", "0", "1", "1", "1", "15", "30"}));
    // A name without subscripts takes vps_map_count_minus1[0]; the union comes in stream order.
    EXPECT_EQ(
        select(vpcc(name),
               "--values-only --select=units[0].v3c_parameter_set.vps_geometry_video_present_flag"
               " --select units[0].v3c_parameter_set.vps_map_count_minus1"
               " --select units[0].v3c_parameter_set.vps_atlas_count_minus1"
               " --select='**.vps_multiple_map_streams_present_flag[0]'"
               " --select '**.vps_occupancy_video_present_flag[*]'"
               " --select '**.vps_attribute_video_present_flag[0]'"),
        (std::vector<std::string>{"0", "1", "0", "1", "1", "1"}));
  }
}

TEST_F(ElementSelectCli, VdmcTileTypesOneAFrame) {
  V3C_REQUIRE_STREAMS();
  // s1: all intra, 4 frames.
  EXPECT_EQ(
      select(vdmc("s1_ai_gvd"),
             "--select 'units[1].nal_units[*].atlas_tile_layer_rbsp.atlas_tile_header.ath_type'"
             " --values-only"),
      (std::vector<std::string>{"1", "1", "1", "1"}));
  const auto named = select(vdmc("s1_ai_gvd"), "--select '**.ath_type'");
  ASSERT_EQ(named.size(), 4u);
  EXPECT_EQ(named[0],
            "units[1].nal_units[2].atlas_tile_layer_rbsp.atlas_tile_header.ath_type = 1 "
            "(I_TILE)");
  // A name alone is that name anywhere.
  EXPECT_EQ(select(vdmc("s1_ai_gvd"), "--select ath_type"), named);
}

// Enumerated values carry their names (../shared/reference/V3C-TABLES.md): the patch modes by
// their tile's type, and SEI payload types.
TEST_F(ElementSelectCli, PatchModesAndSeiPayloadTypesAreNamed) {
  V3C_REQUIRE_STREAMS();
  std::set<std::string> intra;
  for (const std::string& line : select(vpcc("bunny_vox9_AI_2f.vpcc"), "--select atdu_patch_mode"))
    intra.insert(line.substr(line.find(" = ")));
  EXPECT_EQ(intra, (std::set<std::string>{" = 0 (I_INTRA)", " = 14 (I_END)"}));
  // s3's P tiles carry merge and inter patches (MANIFEST); each P-tile mode is a P_ name.
  std::set<std::string> modes;
  for (const std::string& line : select(vdmc("s3_ld_inter_gvd"), "--select atdu_patch_mode"))
    modes.insert(line.substr(line.find(" = ")));
  EXPECT_TRUE(modes.count(" = 0 (I_INTRA)")) << ::testing::PrintToString(modes);
  EXPECT_TRUE(modes.count(" = 14 (P_END)"));
  for (const std::string& m : modes) EXPECT_NE(m.find('('), std::string::npos) << m;
  // s14's zippering SEI: payloadType 192, vdmc_registered.
  const auto sei = select(vdmc("s14_ai_zippering"), "--select payloadType");
  ASSERT_FALSE(sei.empty());
  for (const std::string& line : sei)
    EXPECT_NE(line.find(" = 192 (vdmc_registered)"), std::string::npos) << line;
}

// "The patches of frame f" in one query, against the reference decoder's tile log: the tiles
// of that frame (their types and order counts) and the patches they hold. s6: three tiles a
// frame; s11: coding order not output order; s3: inter patches; s19: skip patches.
TEST_F(ElementSelectCli, WhereSelectsTheTilesAndPatchesOfOneFrame) {
  V3C_REQUIRE_STREAMS();
  for (const char* name :
       {"s6_ai_3submesh_2tiles", "s11_ra_inter_gvd", "s3_ld_inter_gvd", "s19_ld_skip"}) {
    SCOPED_TRACE(name);
    const std::vector<test::TileLogLine> log = test::tile_log(vdmc(name));
    ASSERT_FALSE(log.empty());
    for (uint64_t frame = 0; frame <= log.back().frame_index; ++frame) {
      std::vector<uint64_t> types, order_cnts;
      uint64_t patches = 0;
      for (const test::TileLogLine& t : log) {
        if (t.frame_index != frame) continue;
        types.push_back(t.tile_type);
        order_cnts.push_back(t.order_cnt);  // under 16 frames: the LSB is the whole count
        patches += t.patches;
      }
      const RunResult r = run(fmt::format(
          "parse {} --format json --select ath_type --select ath_atlas_frm_order_cnt_lsb "
          "--select atdu_patch_mode --where atlas_frame_index={}",
          vdmc(name).string(), frame));
      ASSERT_EQ(r.code, 0) << r.err;
      const Json doc = Json::parse(r.out);
      std::vector<uint64_t> got_types, got_cnts;
      uint64_t got_patches = 0;
      for (const Json& m : doc["matches"]) {
        const std::string path = m["path"];
        if (path.ends_with(".ath_type")) got_types.push_back(m["value"]);
        if (path.ends_with(".ath_atlas_frm_order_cnt_lsb")) got_cnts.push_back(m["value"]);
        if (path.find(".atdu_patch_mode[") != std::string::npos &&
            m["name"].get<std::string>().find("_END") == std::string::npos)
          ++got_patches;
      }
      EXPECT_EQ(got_types, types) << "frame " << frame;
      EXPECT_EQ(got_cnts, order_cnts) << "frame " << frame;
      EXPECT_EQ(got_patches, patches) << "frame " << frame;
    }
  }
  // A condition no scope meets: said so, and an error with --strict.
  const std::string s6 = vdmc("s6_ai_3submesh_2tiles").string();
  const RunResult none = run("parse " + s6 + " --select ath_type --where atlas_frame_index=9");
  EXPECT_EQ(none.code, 0);
  EXPECT_EQ(none.out, "");
  EXPECT_NE(none.err.find("--where: no element"), std::string::npos) << none.err;
  EXPECT_EQ(run("parse " + s6 + " --select ath_type --where atlas_frame_index=9 --strict").code, 3);
  // The matches that wait for their scope's facts are held in bounded memory.
  const RunResult big = run("parse " + s6 + " --select '**' --where size=1 --max-memory 64K");
  EXPECT_EQ(big.code, 3);
  EXPECT_NE(big.err.find("--where: the matches waiting for the facts of their scopes outgrew"),
            std::string::npos)
      << big.err;
  EXPECT_EQ(run("parse " + s6 + " --where atlas_frame_index=1").code, 1);  // no --select
  EXPECT_EQ(run("parse " + s6 + " --select ath_type --where atlas_frame_index").code, 1);
}

TEST_F(ElementSelectCli, APathThatMatchesNothingIsNamed) {
  V3C_REQUIRE_STREAMS();
  const std::string s1 = vdmc("s1_ai_gvd").string();
  const RunResult r = run("parse " + s1 + " --select ath_type --select no_such_element");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.err.find("--select 'no_such_element' matches no element"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("'ath_type'"), std::string::npos) << r.err;
  EXPECT_EQ(run("parse " + s1 + " --select no_such_element --strict").code, 3);
  EXPECT_EQ(run("parse " + s1 + " --select ath_type --strict").code, 0);
}

TEST_F(ElementSelectCli, DepthLimitsWhatCanMatch) {
  V3C_REQUIRE_STREAMS();
  const fs::path f = vpcc("bunny_vox9_AI_2f.vpcc");
  EXPECT_EQ(select(f, "--depth units --select '**.nal_unit_type'"), std::vector<std::string>{});
  EXPECT_EQ(select(f,
                   "--depth units --select 'units[*].v3c_unit_header.vuh_unit_type' "
                   "--values-only"),
            (std::vector<std::string>{"0", "1", "2", "3", "4"}));
  EXPECT_EQ(select(f, "--depth nal --select 'units[1].**.nal_unit_type' --values-only"),
            (std::vector<std::string>{"36", "37", "23", "23", "41"}));
}

// A video unit's slice data, a payload of bytes, prints as its size.
TEST_F(ElementSelectCli, PayloadsPrintTheirSize) {
  V3C_REQUIRE_STREAMS();
  const auto lines =
      select(vpcc("bunny_vox9_AI_2f.vpcc"), "--select 'units[2].**.slice_segment_data'");
  ASSERT_FALSE(lines.empty());
  for (const auto& l : lines) EXPECT_TRUE(l.ends_with(" bytes")) << l;
  const RunResult r = run("parse " + vpcc("bunny_vox9_AI_2f.vpcc").string() +
                          " --format json --select 'units[2].**.slice_segment_data'");
  ASSERT_EQ(r.code, 0);
  const Json doc = Json::parse(r.out);  // kept: a loop over a temporary's member dangles
  for (const Json& m : doc["matches"]) {
    EXPECT_EQ(m["desc"], "b(8)");
    EXPECT_EQ(m["len"].get<uint64_t>(), 8 * m["value"].get<uint64_t>());
  }
}

TEST_F(ElementSelectCli, UsageErrors) {
  V3C_REQUIRE_STREAMS();
  const std::string f = vpcc("bunny_vox9_AI_2f.vpcc").string();
  RunResult r = run("parse " + f + " --select 'units[*]..vuh_unit_type'");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--select 'units[*]..vuh_unit_type': empty segment at position 10"),
            std::string::npos)
      << r.err;
  r = run("parse " + f + " --select 'units[*].v3c_unit_header.vuh_unit_type' --select 'a[b]'");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("position 3"), std::string::npos) << r.err;
  EXPECT_EQ(run("parse " + f + " --select").code, 1);
  EXPECT_EQ(run("parse " + f + " --values-only").code, 1);
  EXPECT_EQ(run("parse " + f + " --select '**' --values-only --format json").code, 1);
  EXPECT_EQ(run("parse " + f + " --select '**' --format xml").code, 1);
  const RunResult help = run("parse --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--select PATH"), std::string::npos);
  EXPECT_NE(help.out.find("--values-only"), std::string::npos);
}

TEST_F(ElementSelectCli, MissingFileExitsWith2) {
  EXPECT_EQ(run("parse " + (dir_ / "absent.vdmc").string() + " --select '**'").code, 2);
}

TEST_F(ElementSelectCli, TruncatedStreamPrintsPartialMatchesAndExitsWith3) {
  V3C_REQUIRE_STREAMS();
  std::vector<uint8_t> data = test::read_file(vdmc("s13_ai_geometry_only"));
  // VPS(35) AD(175) BMD(3258) GVD(3105): cut inside the BMD unit.
  data.resize(1000);
  const fs::path cut = dir_ / "cut.vdmc";
  std::ofstream(cut, std::ios::binary)
      .write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));

  RunResult r = run("parse " + cut.string() + " --select 'units[*].v3c_unit_header.vuh_unit_type'");
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(lines_of(r.out), (std::vector<std::string>{
                                 "units[0].v3c_unit_header.vuh_unit_type = 0 (V3C_VPS)",
                                 "units[1].v3c_unit_header.vuh_unit_type = 1 (V3C_AD)",
                             }));
  EXPECT_NE(r.err.find("error"), std::string::npos);

  r = run("parse " + cut.string() + " --format json --select '**.vuh_unit_type'");
  EXPECT_EQ(r.code, 3);
  const Json j = Json::parse(r.out);  // still one whole document
  ASSERT_EQ(j["matches"].size(), 2u);
  EXPECT_EQ(j["matches"][1]["name"], "V3C_AD");
}

}  // namespace
}  // namespace v3c
