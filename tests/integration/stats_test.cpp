// Bit allocation (v3c stats) on the external streams: the totals add up to the file size, unit
// sizes and frame counts equal the MANIFEST's, and the per-frame bits of the atlas, base-mesh
// and displacement sub-bitstreams equal what the V-DMC reference decoder's syntax trace gives.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "support/streams.hpp"
#include "support/tile_log.hpp"
#include "v3c/analyzer/stats_output.hpp"
#include "v3c/parser/stream_parser.hpp"

namespace v3c::analyzer {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct Analyzed {
  std::unique_ptr<BitAllocation> allocation = std::make_unique<BitAllocation>();
  AnalyzeResult result;
  Json json;
};

Analyzed analyze(const fs::path& path) {
  Analyzed a;
  InputFile input;
  EXPECT_TRUE(input.open(path.string()).ok());
  a.result = analyze_stream(input, *a.allocation);
  a.json = stats_json(*a.allocation, path.filename().string());
  return a;
}

// Every node's bits are its children's (a leaf: an element).
void expect_tree_adds_up(const Json& node, const std::string& path) {
  if (!node.contains("children")) return;
  uint64_t sum = 0;
  for (const Json& c : node["children"]) {
    sum += c["bits"].get<uint64_t>();
    expect_tree_adds_up(c, path + "/" + c["name"].get<std::string>());
  }
  EXPECT_EQ(sum, node["bits"].get<uint64_t>()) << path;
}

TEST(Stats, TotalsAddUpToTheFileSize) {
  V3C_REQUIRE_STREAMS();
  for (const fs::path& path : test::all_v3c_streams()) {
    SCOPED_TRACE(path.string());
    const Analyzed a = analyze(path);
    ASSERT_TRUE(a.result.fatal.ok());
    EXPECT_TRUE(a.result.errors.empty());
    const Json& j = a.json;
    const uint64_t file_bits = 8 * fs::file_size(path);
    EXPECT_EQ(j["total_bits"].get<uint64_t>(), file_bits);
    EXPECT_EQ(j["unparsed_bits"].get<uint64_t>(), 0u);
    EXPECT_EQ(j["tree"]["bits"].get<uint64_t>(), file_bits);
    expect_tree_adds_up(j["tree"], "file");
    // The first two levels are the unit types and their NAL unit types, as in the tables.
    std::map<std::string, uint64_t> tree_types, table_types, tree_nals, table_nals;
    for (const Json& t : j["tree"]["children"]) {
      if (t["kind"] != "unit_type") continue;
      tree_types[t["name"]] = t["bits"];
      for (const Json& n : t.value("children", Json::array()))
        if (n["kind"] == "nal_unit_type")
          tree_nals[t["name"].get<std::string>() + "/" + n["name"].get<std::string>()] = n["bits"];
    }
    for (const auto& [name, v] : j["by_unit_type"].items()) table_types[name] = v["bits"];
    for (const Json& n : j["by_nal_unit_type"])
      table_nals[n["unit_type"].get<std::string>() + "/" + n["nal_unit_type"].get<std::string>()] =
          n["bits"];
    EXPECT_EQ(tree_types, table_types);
    EXPECT_EQ(tree_nals, table_nals);

    uint64_t by_type = j["sample_stream_header_bits"].get<uint64_t>();
    for (const auto& [name, v] : j["by_unit_type"].items()) {
      const uint64_t bits = v["bits"].get<uint64_t>();
      EXPECT_EQ(bits, v["size_field_bits"].get<uint64_t>() + v["header_bits"].get<uint64_t>() +
                          v["payload_bits"].get<uint64_t>());
      by_type += bits;
    }
    EXPECT_EQ(by_type, file_bits);

    uint64_t frames = j["non_frame_bits"].get<uint64_t>();
    for (const Json& f : j["frames"]) {
      uint64_t components = 0;
      for (const auto& [c, bits] : f["components"].items()) components += bits.get<uint64_t>();
      EXPECT_EQ(components, f["bits"].get<uint64_t>());
      frames += components;
    }
    EXPECT_EQ(frames, file_bits);

    // NAL units: their size fields, headers and payloads are their units' payloads.
    uint64_t nal_bits = 0;
    for (const Json& n : j["by_nal_unit_type"]) nal_bits += n["bits"].get<uint64_t>();
    uint64_t nal_unit_payloads = 0;
    for (const Json& u : j["units"])
      if (u["nal_units"].get<uint64_t>() > 0)
        nal_unit_payloads += u["payload_bits"].get<uint64_t>();
    EXPECT_LE(nal_bits, nal_unit_payloads);
    EXPECT_GE(nal_bits + 8 * j["units"].size(), nal_unit_payloads);  // + sample stream NAL headers
  }
}

// The V-DMC table of the MANIFEST: frames and "VPS(44) AD(224) ..." unit sizes, per stream.
struct ManifestRow {
  uint64_t frames = 0;
  std::vector<std::pair<std::string, uint64_t>> units;
};

std::map<std::string, ManifestRow> vdmc_manifest() {
  std::ifstream in(test::streams_dir() / "MANIFEST.md");
  std::map<std::string, ManifestRow> rows;
  const std::regex row(R"(^\| (s\d+_\w+) \| (\d+) \| (\d+) \| .* \| ((?:[A-Z]+\(\d+\) ?)+) \|$)");
  const std::regex unit(R"(([A-Z]+)\((\d+)\))");
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    ManifestRow r;
    r.frames = std::stoull(m[2]);
    const std::string units = m[4];
    for (auto it = std::sregex_iterator(units.begin(), units.end(), unit);
         it != std::sregex_iterator(); ++it)
      r.units.emplace_back("V3C_" + (*it)[1].str(), std::stoull((*it)[2]));
    rows[m[1]] = r;
  }
  return rows;
}

TEST(Stats, UnitsAndFramesAreTheManifests) {
  V3C_REQUIRE_STREAMS();
  const auto manifest = vdmc_manifest();
  ASSERT_EQ(manifest.size(), 13u);
  for (const auto& [name, row] : manifest) {
    SCOPED_TRACE(name);
    const fs::path path = test::streams_dir() / "vdmc" / name / (name + ".vdmc");
    const Analyzed a = analyze(path);
    const Json& units = a.json["units"];
    // ssvh_unit_size_precision_bytes_minus1: the first 3 bits of the file.
    const uint64_t size_bits = 8 * ((test::read_file(path).at(0) >> 5) + 1u);
    ASSERT_EQ(units.size(), row.units.size());
    for (size_t i = 0; i < units.size(); ++i) {
      EXPECT_EQ(units[i]["type"], row.units[i].first);
      EXPECT_EQ(units[i]["size_field_bits"].get<uint64_t>(), size_bits);
      EXPECT_EQ(units[i]["header_bits"].get<uint64_t>() + units[i]["payload_bits"].get<uint64_t>(),
                8 * row.units[i].second);
    }
    EXPECT_EQ(a.json["frames"].size(), row.frames);
    for (const Json& f : a.json["frames"])
      for (const auto& [c, bits] : f["components"].items())
        EXPECT_GT(bits.get<uint64_t>(), 0u) << "frame " << f["frame"] << " " << c;
    // One picture a frame in each video unit.
    std::map<uint64_t, uint64_t> pictures;
    for (const Json& p : a.json["pictures"]) pictures[p["unit"].get<uint64_t>()]++;
    for (const Json& u : units) {
      const std::string type = u["type"];
      if (type == "V3C_GVD" || type == "V3C_AVD" || type == "V3C_PVD") {
        EXPECT_EQ(pictures[u["index"].get<uint64_t>()], row.frames) << type;
      }
    }
  }
  // V-PCC: 2 and 4 frames; two maps time-interleaved in the geometry and attribute video.
  for (const auto& [name, frames] : std::map<std::string, uint64_t>{{"bunny_vox9_AI_2f.vpcc", 2},
                                                                    {"bunny_vox9_RA_4f.vpcc", 4}}) {
    SCOPED_TRACE(name);
    const Analyzed a = analyze(test::streams_dir() / "vpcc" / name);
    EXPECT_EQ(a.json["frames"].size(), frames);
    std::map<std::string, uint64_t> nal_counts;
    for (const Json& n : a.json["by_nal_unit_type"])
      if (n["unit_type"] == "V3C_AD") nal_counts[n["nal_unit_type"]] = n["count"];
    // MANIFEST: ASPS, AFPS, one IDR_N_LP a frame, EOB.
    EXPECT_EQ(nal_counts,
              (std::map<std::string, uint64_t>{
                  {"NAL_ASPS", 1}, {"NAL_AFPS", 1}, {"NAL_IDR_N_LP", frames}, {"NAL_EOB", 1}}));
    std::map<std::string, uint64_t> pictures;
    for (const Json& p : a.json["pictures"]) pictures[p["type"]]++;
    EXPECT_EQ(pictures["V3C_OVD"], frames);
    EXPECT_EQ(pictures["V3C_GVD"], 2 * frames);
    EXPECT_EQ(pictures["V3C_AVD"], 2 * frames);
  }
}

// Bits per output frame of the atlas, base-mesh and displacement NAL units, from the reference
// decoder's trace: "X_NALUSIZE = N u(k)" opens a NAL unit of k + 8N bits; the frame order count
// LSB after it names its frame (the streams are short: order count = LSB). NAL units without one
// count with the next frame of their sub-bitstream, those after the last with the last decoded.
std::map<std::string, std::map<uint64_t, uint64_t>> trace_frame_bits(const fs::path& trace) {
  std::ifstream in(trace);
  const std::regex size(R"(^\[[ 0-9-]+\](AD|BM|DISPL)_NALUSIZE \.* = (\d+) +u\((\d+)\))");
  const std::regex lsb(
      R"(^\[[ 0-9-]+\](AtlasFrmOrderCntLsb|SmhBasemeshFrmOrderCntLsb|DisplFrmOrderCntLsb) \.* = (\d+))");
  const std::map<std::string, std::string> component{
      {"AD", "atlas"}, {"BM", "base_mesh"}, {"DISPL", "displacement"}};
  std::map<std::string, std::map<uint64_t, uint64_t>> out;
  std::map<std::string, uint64_t> pending;
  std::map<std::string, int64_t> last_frame;
  std::string current;
  uint64_t current_bits = 0;
  std::optional<uint64_t> current_frame;
  auto close = [&] {
    if (current.empty()) return;
    if (current_frame) {
      out[current][*current_frame] += pending[current] + current_bits;
      pending[current] = 0;
      last_frame[current] = static_cast<int64_t>(*current_frame);
    } else {
      pending[current] += current_bits;
    }
    current.clear();
  };
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, size)) {
      close();
      current = component.at(m[1]);
      current_bits = std::stoull(m[3]) + 8 * std::stoull(m[2]);
      current_frame.reset();
    } else if (std::regex_search(line, m, lsb) && !current.empty() && !current_frame) {
      current_frame = std::stoull(m[2]);
    }
  }
  close();
  for (const auto& [c, bits] : pending)
    if (bits && last_frame.count(c)) out[c][static_cast<uint64_t>(last_frame[c])] += bits;
  return out;
}

TEST(Stats, FrameBitsEqualTheReferenceTrace) {
  V3C_REQUIRE_STREAMS();
  for (const auto& [name, row] : vdmc_manifest()) {
    SCOPED_TRACE(name);
    const fs::path dir = test::streams_dir() / "vdmc" / name;
    const auto expected = trace_frame_bits(dir / (name + "_hls_dec_bitstream.txt"));
    ASSERT_TRUE(expected.count("atlas") && expected.count("base_mesh"));
    const Analyzed a = analyze(dir / (name + ".vdmc"));
    for (const auto& [component, frames] : expected) {
      SCOPED_TRACE(component);
      ASSERT_EQ(frames.size(), a.json["frames"].size());
      for (const auto& [frame, bits] : frames) {
        ASSERT_LT(frame, a.json["frames"].size());
        EXPECT_EQ(a.json["frames"][frame]["components"][component].get<uint64_t>(), bits)
            << "frame " << frame;
      }
    }
  }
}

TEST(Stats, PatchesPerFrameEqualTheTileLog) {
  V3C_REQUIRE_STREAMS();
  for (const auto& [name, row] : vdmc_manifest()) {
    SCOPED_TRACE(name);
    const fs::path dir = test::streams_dir() / "vdmc" / name;
    // The sum of TileTotalMeshpatches over the tiles of each AtlasFrameOrderCntVal.
    std::map<uint64_t, uint64_t> expected;
    for (const test::TileLogLine& t : test::tile_log(dir / (name + ".vdmc")))
      expected[t.order_cnt] += t.patches;
    ASSERT_EQ(expected.size(), row.frames);
    const Analyzed a = analyze(dir / (name + ".vdmc"));
    for (const auto& [frame, patches] : expected) {
      ASSERT_LT(frame, a.json["frames"].size());
      EXPECT_EQ(a.json["frames"][frame]["patches"].get<uint64_t>(), patches) << "frame " << frame;
    }
  }
}

TEST(Stats, SubmeshesAndTilesOfS6) {
  V3C_REQUIRE_STREAMS();
  // MANIFEST: 3 submeshes in 2 geometry tiles plus an attribute tile, 3 frames.
  const Analyzed a =
      analyze(test::streams_dir() / "vdmc/s6_ai_3submesh_2tiles/s6_ai_3submesh_2tiles.vdmc");
  ASSERT_EQ(a.json["submeshes"].size(), 3u);
  for (const Json& s : a.json["submeshes"]) {
    EXPECT_EQ(s["layers"].get<uint64_t>(), 3u);
    EXPECT_EQ(s["types"]["I"].get<uint64_t>(), 3u);
  }
  ASSERT_EQ(a.json["tiles"].size(), 3u);
  for (const Json& t : a.json["tiles"]) EXPECT_EQ(t["frames"].get<uint64_t>(), 3u);
}

// MANIFEST: s4's base mesh is the source torus, 7168 vertices and 14336 triangles; s1's is the
// decimated mesh whose Draco form in s7 decodes to 215 vertices and 430 triangles (libdraco).
// Both are all-intra, one Edgebreaker submesh a frame.
TEST(Stats, IntraMeshCountsAreTheManifests) {
  V3C_REQUIRE_STREAMS();
  const std::map<std::string, std::pair<uint64_t, uint64_t>> meshes = {
      {"s4_ai_lossless", {14336, 7168}}, {"s1_ai_gvd", {430, 215}}};
  for (const auto& [name, counts] : meshes) {
    const Analyzed a = analyze(test::streams_dir() / "vdmc" / name / (name + ".vdmc"));
    ASSERT_FALSE(a.json["frames"].empty()) << name;
    for (const Json& f : a.json["frames"]) {
      EXPECT_EQ(f["submeshes"].get<uint64_t>(), 1u) << name;
      EXPECT_EQ(f["intra_mesh"]["submeshes"].get<uint64_t>(), 1u) << name;
      EXPECT_EQ(f["intra_mesh"]["triangles"].get<uint64_t>(), counts.first) << name;
      EXPECT_EQ(f["intra_mesh"]["vertices"].get<uint64_t>(), counts.second) << name;
    }
  }
  // s7 codes its base meshes with Draco, whose geometry is not parsed: no counts.
  const Analyzed d =
      analyze(test::streams_dir() / "vdmc/s7_ai_draco_basemesh/s7_ai_draco_basemesh.vdmc");
  for (const Json& f : d.json["frames"])
    EXPECT_EQ(f["intra_mesh"]["submeshes"].get<uint64_t>(), 0u);
}

// Every frame's base-mesh vertices, inter and skip frames included (their counts carried from
// their submesh's last intra layer), are the reference decoder's: the sum of its base-mesh log's
// NumVertices over the frame's submeshes, on every Edgebreaker stream.
TEST(Stats, FrameMeshCountsAreTheReferenceDecodersOnEveryFrame) {
  V3C_REQUIRE_STREAMS();
  size_t streams = 0, inter_frames = 0;
  for (const auto& entry : fs::directory_iterator(test::streams_dir() / "vdmc")) {
    const std::string name = entry.path().filename().string();
    const fs::path log = entry.path() / (name + "_GOF_0_conformance_dec_basemesh_log.txt");
    if (!fs::exists(log) || name == "s7_ai_draco_basemesh") continue;  // s7: Draco, not parsed
    SCOPED_TRACE(name);
    std::map<uint64_t, uint64_t> vertices;  // output frame -> the log's vertices
    std::ifstream in(log);
    std::string line;
    uint64_t frame = 0;
    const std::regex frame_re("IdxOutOrderCntVal = ([0-9]+)"), count_re("NumVertices = ([0-9]+)");
    for (std::smatch m; std::getline(in, line);) {
      if (std::regex_search(line, m, frame_re)) frame = std::stoull(m[1]);
      if (std::regex_search(line, m, count_re)) vertices[frame] += std::stoull(m[1]);
    }
    const Analyzed a = analyze(entry.path() / (name + ".vdmc"));
    ASSERT_EQ(a.json["frames"].size(), vertices.size());
    for (const Json& f : a.json["frames"]) {
      const uint64_t k = f["frame"].get<uint64_t>();
      EXPECT_EQ(f["mesh"]["submeshes"], f["submeshes"]) << "frame " << k;
      EXPECT_EQ(f["mesh"]["vertices"].get<uint64_t>(), vertices[k]) << "frame " << k;
      if (f["intra_mesh"]["submeshes"] != f["submeshes"]) ++inter_frames;
    }
    ++streams;
  }
  EXPECT_GE(streams, 18u);
  EXPECT_GT(inter_frames, 10u);  // s3, s5, s11, s19: inter and skip frames
}

// A stream cut anywhere: the bits read are all accounted for, in the tree, the unit types and
// the frames, and nothing is lost or counted twice (run under ASan in CI).
TEST(Stats, TruncatedStreamsStillAddUp) {
  V3C_REQUIRE_STREAMS();
  for (const char* name : {"vdmc/s13_ai_geometry_only/s13_ai_geometry_only.vdmc",
                           "vdmc/s5_ld_inter_acd/s5_ld_inter_acd.vdmc"}) {
    const auto data = test::read_file(test::streams_dir() / name);
    ASSERT_FALSE(data.empty());
    const fs::path cut =
        fs::temp_directory_path() / ("v3c_stats_cut_" + std::to_string(::getpid()) + ".v3c");
    for (size_t size = 1; size < data.size(); size += 1 + size / 16) {
      SCOPED_TRACE(std::string(name) + " cut at " + std::to_string(size));
      {
        std::ofstream out(cut, std::ios::binary);
        out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(size));
      }
      const Analyzed a = analyze(cut);
      const Json& j = a.json;
      const uint64_t total = j["total_bits"].get<uint64_t>();
      EXPECT_LE(total, 8 * size);
      EXPECT_EQ(total + j["unparsed_bits"].get<uint64_t>(), 8 * size);
      EXPECT_EQ(j["tree"]["bits"].get<uint64_t>(), total);
      expect_tree_adds_up(j["tree"], "file");
      uint64_t frames = j["non_frame_bits"].get<uint64_t>();
      for (const Json& f : j["frames"]) frames += f["bits"].get<uint64_t>();
      EXPECT_EQ(frames, total);
    }
    fs::remove(cut);
  }
}

// The rows page to a temporary file on long streams: with pages of one row and two of them in
// memory, every stream gives the same document, text and CSV as with the whole tables in memory
// (which the tests above check against the MANIFEST and the reference traces).
TEST(Stats, PagingTheRowsChangesNothing) {
  V3C_REQUIRE_STREAMS();
  for (const fs::path& path : test::all_v3c_streams()) {
    SCOPED_TRACE(path.string());
    BitAllocation whole, paged(RowPaging{1, 2});
    for (BitAllocation* a : {&whole, &paged}) {
      InputFile input;
      ASSERT_TRUE(input.open(path.string()).ok());
      (void)analyze_stream(input, *a);
    }
    EXPECT_FALSE(whole.frames().spilled());
    if (paged.frames().size() > 2) {
      EXPECT_TRUE(paged.frames().spilled());
    }
    EXPECT_EQ(stats_json(paged, "s"), stats_json(whole, "s"));
    EXPECT_EQ(stats_text(paged, "s"), stats_text(whole, "s"));
    EXPECT_EQ(stats_csv(paged), stats_csv(whole));
  }
}

TEST(Stats, CliFormats) {
  V3C_REQUIRE_STREAMS();
  const fs::path stream = test::streams_dir() / "vdmc/s3_ld_inter_gvd/s3_ld_inter_gvd.vdmc";
  const fs::path dir = fs::temp_directory_path() / ("v3c_stats_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const std::string format : {"json", "csv", "text", "html"}) {
    const fs::path out = dir / ("out." + format);
    const std::string command = std::string(V3C_CLI_PATH) + " stats " + stream.string() +
                                " --format " + format + " -o " + out.string();
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    std::ifstream in(out);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (format == "json") {
      const Json j = Json::parse(text);
      // Written row by row, it is the document stats_json makes in memory.
      Analyzed in_memory = analyze(stream);
      in_memory.json["file"]["name"] = stream.string();
      EXPECT_EQ(j, in_memory.json);
      // Pretty: two spaces a level, one level deeper after a line that opens an object or an
      // array, one less on a line that closes one, the same otherwise.
      std::istringstream lines(text);
      std::string line, previous;
      size_t depth = 0;
      while (std::getline(lines, line)) {
        const size_t spaces = line.find_first_not_of(' ');
        const bool opens = !previous.empty() && (previous.back() == '{' || previous.back() == '[');
        const bool closes =
            spaces != std::string::npos && (line[spaces] == '}' || line[spaces] == ']');
        if (!previous.empty()) depth = opens ? depth + 2 : closes ? depth - 2 : depth;
        ASSERT_EQ(spaces, depth) << "after: " << previous << "\nthis: " << line;
        previous = line;
      }
      EXPECT_EQ(depth, 0u);
      const std::string compact_command = command + " --compact";
      ASSERT_EQ(std::system(compact_command.c_str()), 0);
      std::ifstream compact_in(out);
      const std::string compact((std::istreambuf_iterator<char>(compact_in)),
                                std::istreambuf_iterator<char>());
      EXPECT_EQ(std::count(compact.begin(), compact.end(), '\n'), 1);
      EXPECT_EQ(Json::parse(compact), j);
      EXPECT_EQ(j["schema_version"], 2);
      EXPECT_EQ(j["file"]["size"], fs::file_size(stream));
      EXPECT_EQ(j["total_bits"].get<uint64_t>(), 8 * fs::file_size(stream));
    } else if (format == "csv") {
      // 8 frames x 4 components (atlas, base mesh, geometry and attribute video), + header.
      EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 8 * 4);
      EXPECT_EQ(text.rfind("frame,component,bits\n", 0), 0u);
    } else if (format == "text") {
      EXPECT_NE(text.find("V3C_AVD"), std::string::npos);
    } else {
      EXPECT_EQ(text.rfind("<!DOCTYPE html>", 0), 0u);
    }
  }
  fs::remove_all(dir);
}

// Every table of the JSON document as CSV (--csv-dir, --table) and in the text: as many rows as
// the JSON has, and bits that add up to the file's size.
TEST(Stats, EveryTableAsCsvAndText) {
  V3C_REQUIRE_STREAMS();
  const fs::path stream =
      test::streams_dir() / "vdmc/s6_ai_3submesh_2tiles/s6_ai_3submesh_2tiles.vdmc";
  const fs::path dir =
      fs::temp_directory_path() / ("v3c_stats_tables_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string cli = std::string(V3C_CLI_PATH) + " stats " + stream.string();
  ASSERT_EQ(std::system((cli + " --csv-dir " + dir.string()).c_str()), 0);
  const Json j = analyze(stream).json;
  const auto read_csv = [&](const std::string& table) {
    std::ifstream in(dir / (table + ".csv"));
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> fields;
      std::istringstream cells(line);
      for (std::string f; std::getline(cells, f, ',');) fields.push_back(f);
      rows.push_back(fields);
    }
    return rows;
  };
  const auto column_sum = [](const std::vector<std::vector<std::string>>& rows,
                             const std::string& name) {
    const auto& header = rows.at(0);
    const size_t k =
        static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    uint64_t sum = 0;
    for (size_t r = 1; r < rows.size(); ++r) sum += std::stoull(rows[r].at(k));
    return sum;
  };
  for (const char* table : {"units", "by_nal_unit_type", "frames", "groups", "lods", "pictures",
                            "patch_modes", "tiles", "submeshes"}) {
    EXPECT_EQ(read_csv(table).size(), 1 + j.at(table).size()) << table;
  }
  const uint64_t file_bits = 8 * fs::file_size(stream);
  const uint64_t header_bits = j.at("sample_stream_header_bits");
  EXPECT_EQ(read_csv("by_unit_type").size(), 1 + j.at("by_unit_type").size());
  EXPECT_EQ(column_sum(read_csv("by_unit_type"), "bits") + header_bits, file_bits);
  EXPECT_EQ(column_sum(read_csv("units"), "bits") + header_bits, file_bits);
  EXPECT_EQ(
      column_sum(read_csv("frame_components"), "bits") + j.at("non_frame_bits").get<uint64_t>(),
      file_bits);
  const auto tree = read_csv("tree");
  EXPECT_EQ(tree.at(1).at(0), "file");
  EXPECT_EQ(std::stoull(tree.at(1).at(3)), file_bits);
  // --table gives one of them; the text has every table the JSON has.
  const std::string tiles = cli + " --format csv --table tiles -o " + (dir / "t.csv").string();
  ASSERT_EQ(std::system(tiles.c_str()), 0);
  std::ifstream t(dir / "t.csv"), c(dir / "tiles.csv");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(t), {}),
            std::string(std::istreambuf_iterator<char>(c), {}));
  const std::string text_command = cli + " -o " + (dir / "s.txt").string();
  ASSERT_EQ(std::system(text_command.c_str()), 0);
  std::ifstream in(dir / "s.txt");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* table :
       {"\nlods\n", "\npatch_modes\n", "\ntiles\n", "\nsubmeshes\n", "\npictures\n"})
    EXPECT_NE(text.find(table), std::string::npos) << table;
  EXPECT_NE(std::system((cli + " --table nope --format csv > /dev/null 2>&1").c_str()), 0);
  // --csv-dir writes every table: with --table, -o or --format it is a usage error (exit 1).
  for (const char* other : {" --table tiles", " -o x.csv", " --format csv"}) {
    const std::string both = cli + " --csv-dir " + (dir / "d2").string() + other + " 2> /dev/null";
    EXPECT_EQ(WEXITSTATUS(std::system(both.c_str())), 1) << other;
  }
  EXPECT_FALSE(fs::exists(dir / "d2"));
  fs::remove_all(dir);
}

// A NAL unit whose RBSP failed to parse keeps its structure up to the failure: here an ASPS
// whose asps_log2_max_atlas_frame_order_cnt_lsb_minus4 is 120 (the check allows 0..12). The
// patch tracker took it and shifted by 124 bits (undefined; UBSan stops this test on it). Found
// by running the stats of the v3c_stream fuzz corpus under ASan and UBSan, 2026-12-21.
TEST(Stats, NalUnitsThatFailedToParseAreNotTracked) {
  const fs::path input =
      fs::path(V3C_SOURCE_DIR) / "tests/fuzz/regressions/v3c_stream/asps_afoc_lsb_bits_124";
  Analyzed a = analyze(input);
  // The input is a fuzzed stream: units fail, and the last one runs past the end of the file.
  EXPECT_FALSE(a.result.errors.empty());
  ASSERT_FALSE(a.result.fatal.ok());
  EXPECT_NE(a.result.fatal.describe().find("runs past the end"), std::string::npos);
  EXPECT_EQ(a.json["total_bits"].get<uint64_t>(), a.allocation->total_bits());
}

// The names stats reads for more than their bits are names the descriptors emit: an element
// or attribute renamed in its descriptor fails here instead of taking its row, split or frame
// out of stats quietly.
TEST(Stats, EveryNameItReadsIsEmittedByTheStreams) {
  V3C_REQUIRE_STREAMS();
  struct Names : Sink {
    std::set<std::string, std::less<>> seen;
    void begin(const Name& n) override { seen.emplace(n.text); }
    void element(const Element& e) override { seen.emplace(e.name.text); }
    void attribute(std::string_view key, uint64_t) override { seen.emplace(key); }
    void attribute(std::string_view key, std::string_view) override { seen.emplace(key); }
  } names;
  for (const fs::path& path : test::all_v3c_streams()) {
    InputFile input;
    ASSERT_TRUE(input.open(path.string()).ok()) << path;
    // With the video headers too: the streams' emulation prevention bytes are in them.
    StreamParser parser(input.data(), ParseOptions{.depth = Depth::full, .video_headers = true},
                        &names);
    ASSERT_TRUE(parser.read_header().ok()) << path;
    SampleStreamV3cUnit unit;
    Status status;
    while (parser.next(unit, status)) EXPECT_TRUE(status.ok()) << path << ": " << status.describe();
  }
  const std::vector<std::string_view> read = names_read();
  EXPECT_GE(read.size(), 36u);
  for (std::string_view name : read) EXPECT_TRUE(names.seen.contains(name)) << name;
}

}  // namespace
}  // namespace v3c::analyzer
