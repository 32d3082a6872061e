// The sinks: JSON places subscripted elements by index, NDJSON and trace lines carry paths and
// positions, statistics add up.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/streams.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/sinks/json_sink.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"
#include "v3c/syntax/sinks/text_sinks.hpp"
#include "v3c/syntax/v3c/names.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {
namespace {

struct Loop {
  uint8_t kind = 0;
  std::vector<uint8_t> ids;
  std::vector<uint8_t> values;
};

template <class V, class S>
Status loop(V& v, S& s) {
  auto scope = v.scope("loop_structure");
  TRY(v.u(5, "kind", s.kind, names::v3c_unit_type));
  for (size_t k = 0; k < s.ids.size(); ++k) {
    TRY(v.u(4, Name("id", k), s.ids[k]));
    auto inner = v.scope(Name("inner", s.ids[k]));
    TRY(v.u(8, Name("value", s.ids[k]), s.values[k]));
  }
  return {};
}

std::string slurp(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}

TEST(JsonSink, PlacesSubscriptedEntriesAtTheirIndex) {
  Loop s{1, {0, 2}, {10, 12}};
  JsonSink json;
  Measurer m(&json);
  ASSERT_TRUE(loop(m, s).ok());
  const Json& root = json.root();
  const Json& l = root.at("loop_structure");
  EXPECT_EQ(l.at("kind").at("value"), 1);
  EXPECT_EQ(l.at("kind").at("name"), "V3C_AD");
  EXPECT_EQ(l.at("kind").at("bit"), 0);
  EXPECT_EQ(l.at("kind").at("len"), 5);
  EXPECT_EQ(l.at("kind").at("desc"), "u(5)");
  ASSERT_EQ(l.at("id").size(), 2u);
  EXPECT_EQ(l.at("id")[1].at("value"), 2);
  ASSERT_EQ(l.at("inner").size(), 3u);  // indices 0 and 2; 1 is null
  EXPECT_TRUE(l.at("inner")[1].is_null());
  EXPECT_EQ(l.at("inner")[2].at("value")[2].at("value"), 12);
  EXPECT_EQ(l.at("inner")[2].at("value")[2].at("bit"), 5 + 4 + 8 + 4);
}

// Subscripts read from the stream (tile ids, patch indices): one that an array would need
// billions of nulls to reach makes the array an object keyed by the subscripts, and the document
// stays in proportion to its events (docs/json-schema.md). Found by fuzzing v3c_stream: a
// decoded_atlas_tile_hash of tile id 2056373991 (regressions/v3c_stream/daih_tile_id_of_2e9).
struct Tiles {
  std::vector<uint32_t> ids;
};

template <class V, class S>
Status tiles(V& v, S& s) {
  auto scope = v.scope("tiles_structure");
  for (size_t k = 0; k < s.ids.size(); ++k) {
    auto tile = v.scope(Name("tile", s.ids[k]));
    uint8_t value = static_cast<uint8_t>(k);
    TRY(v.u(8, "tile_value", value));
  }
  return {};
}

// The JSON of `tile` from the events of tiles(s).
Json tile_json(const Tiles& s) {
  JsonSink json;
  Measurer m(&json);
  EXPECT_TRUE(tiles(m, s).ok());
  return json.root().at("tiles_structure").at("tile");
}

TEST(JsonSink, MakesAnArrayAStreamIdWouldPadTooFarAnObject) {
  const Json t = tile_json({{0, 3, 2056373991u, 5}});
  ASSERT_TRUE(t.is_object());
  // The entries so far keep their index as their key; absent ones (the nulls) are gone.
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t.at("0").at("tile_value").at("value"), 0);
  EXPECT_EQ(t.at("3").at("tile_value").at("value"), 1);
  EXPECT_EQ(t.at("2056373991").at("tile_value").at("value"), 2);
  EXPECT_EQ(t.at("5").at("tile_value").at("value"), 3);
  EXPECT_EQ(t.at("5").at("tile_value").at("bit"), 3 * 8);
}

TEST(JsonSink, PadsWithinABudgetInProportionToTheEvents) {
  // Ids 1000 apart: some 66 of them fit the budget (65536 nulls, and 8 more an event), then
  // the array becomes an object.
  Tiles s;
  for (uint32_t k = 0; k < 5000; ++k) s.ids.push_back(1000 * k);
  const Json t = tile_json(s);
  ASSERT_TRUE(t.is_object());
  EXPECT_EQ(t.size(), 5000u);
  EXPECT_EQ(t.at("4999000").at("tile_value").at("value"), 4999 % 256);
  // And close ids stay an array, nulls where an index is absent.
  const Json c = tile_json({{0, 100, 7}});
  ASSERT_TRUE(c.is_array());
  EXPECT_EQ(c.size(), 101u);
  EXPECT_TRUE(c[50].is_null());
  EXPECT_EQ(c[7].at("tile_value").at("value"), 2);
}

TEST(JsonSink, FlattensTheTopScopeForStreaming) {
  Loop s{0, {}, {}};
  JsonSink json(true);
  Measurer m(&json);
  {
    auto unit = m.scope(Name("units", 7));
    ASSERT_TRUE(loop(m, s).ok());
  }
  const Json j = json.take();
  EXPECT_TRUE(j.contains("loop_structure"));
  EXPECT_FALSE(j.contains("units"));
  EXPECT_TRUE(json.root().empty());
}

TEST(NdjsonSink, OneLinePerElementWithItsPath) {
  Loop s{4, {3}, {200}};
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    NdjsonSink nd(f);
    Measurer m(&nd);
    ASSERT_TRUE(loop(m, s).ok());
  }
  const std::string out = slurp(f);
  std::fclose(f);
  size_t lines = 0;
  for (char c : out) lines += c == '\n';
  EXPECT_EQ(lines, 3u);
  EXPECT_NE(
      out.find(
          R"x({"path":"loop_structure.kind","value":4,"name":"V3C_AVD","bit":0,"len":5,"desc":"u(5)"})x"),
      std::string::npos)
      << out;
  EXPECT_NE(out.find(R"("path":"loop_structure.inner[3].value[3]","value":200,"bit":9)"),
            std::string::npos)
      << out;
  for (size_t start = 0; start < out.size();) {
    const size_t end = out.find('\n', start);
    EXPECT_TRUE(Json::accept(out.substr(start, end - start)));
    start = end + 1;
  }
}

TEST(TraceSink, ShowsBytePositionsNamesAndDescriptors) {
  Loop s{2, {1}, {5}};
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    TraceSink trace(f);
    Measurer m(&trace);
    ASSERT_TRUE(loop(m, s).ok());
  }
  const std::string out = slurp(f);
  std::fclose(f);
  EXPECT_NE(out.find("kind = 2 (V3C_OVD)  u(5)"), std::string::npos) << out;
  EXPECT_NE(out.find("1.1     8      value[1] = 5  u(8)"), std::string::npos) << out;
}

TEST(StatsSink, AttributesBitsToElementsAndStructures) {
  Loop s{2, {1, 2}, {5, 6}};
  StatsSink stats;
  Measurer m(&stats);
  ASSERT_TRUE(loop(m, s).ok());
  EXPECT_EQ(stats.total_bits(), m.bits());
  EXPECT_EQ(stats.elements().at("loop_structure.id").count, 2u);
  EXPECT_EQ(stats.elements().at("loop_structure.id").bits, 8u);
  EXPECT_EQ(stats.elements().at("loop_structure.inner.value").bits, 16u);
  EXPECT_EQ(stats.structures().at("loop_structure").bits, m.bits());
  EXPECT_EQ(stats.structures().at("loop_structure.inner").count, 2u);
}

// The tree with its number leaves (record indices) replaced by element_json() of the records.
Json with_elements(const Json& j, const std::vector<ElementRecord>& records) {
  if (j.is_number_float()) return element_json(records.at(static_cast<size_t>(j.get<double>())));
  if (j.is_object()) {
    Json out = Json::object();
    for (const auto& [k, v] : j.items()) out[k] = with_elements(v, records);
    return out;
  }
  if (j.is_array()) {
    Json out = Json::array();
    for (const Json& v : j) out.push_back(with_elements(v, records));
    return out;
  }
  return j;
}

// Element records stand for exactly the objects a plain JsonSink builds: every element of every
// unit of the bundled example.
TEST(JsonSink, ElementRecordsStandForTheElementsObjects) {
  const auto data = test::read_file(std::string(V3C_SOURCE_DIR) + "/streams/example/example.v3c");
  ASSERT_FALSE(data.empty());
  JsonSink plain(true), records(true, true);
  MultiSink both({&plain, &records});
  StreamParser parser(data, ParseOptions{Depth::full}, &both);
  ASSERT_TRUE(parser.read_header().ok());
  (void)plain.take();
  (void)records.take();
  SampleStreamV3cUnit unit;
  Status st;
  size_t units = 0, elements = 0;
  while (parser.next(unit, st)) {
    ASSERT_TRUE(st.ok()) << st.describe();
    const Json a = plain.take(), b = records.take();
    EXPECT_EQ(a, with_elements(b, records.records())) << "unit " << units;
    EXPECT_EQ(b.dump().find("\"value\""), std::string::npos);  // no element object left
    elements += records.records().size();
    ++units;
  }
  EXPECT_GT(units, 3u);
  EXPECT_GT(elements, 100u);
}

TEST(MultiSink, FeedsEverySink) {
  Loop s{2, {1}, {5}};
  StatsSink a;
  JsonSink b;
  MultiSink both({&a, &b});
  Measurer m(&both);
  ASSERT_TRUE(loop(m, s).ok());
  EXPECT_EQ(a.total_bits(), 17u);
  EXPECT_TRUE(b.root().contains("loop_structure"));
}

}  // namespace
}  // namespace v3c
