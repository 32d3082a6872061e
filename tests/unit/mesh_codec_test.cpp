// Static-mesh coding payloads: the Draco header against libdraco on every Draco file of the
// streams directory, MPEG Edgebreaker on every intra submesh payload of the V-DMC streams (located
// from the test model's trace, not by our base-mesh code), hand-built structures through Writer,
// Reader and Writer with edge values, truncation, trailing data and unknown codecs.
#include <gtest/gtest.h>

#include <draco/compression/decode.h>
#include <draco/compression/point_cloud/point_cloud_decoder.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "support/streams.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"
#include "v3c/syntax/rbsp.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c {
namespace {

// Records what the tests look at: the bits covered by elements, and each bytes event.
class Recorder final : public Sink {
 public:
  void element(const Element& e) override {
    if (e.inferred) return;
    covered += e.len;
    if (e.desc == Desc::bytes) bytes.push_back({to_string(e.name), e.bit, e.len / 8});
    if (e.value_name) value_names[to_string(e.name)] = e.value_name;
    elements[to_string(e.name)] = e;
  }
  struct BytesEvent {
    std::string name;
    uint64_t bit = 0;
    uint64_t size = 0;
  };
  uint64_t covered = 0;
  std::vector<BytesEvent> bytes;
  std::map<std::string, std::string> value_names;
  std::map<std::string, Element> elements;
};

struct ReadResult {
  Status status;
  MeshCodecPayload payload;
  Recorder rec;
  DiagnosticCollector diags;
};

void read(std::span<const uint8_t> data, uint64_t codec, ReadResult& out) {
  BitReader br(data);
  PositionMap map;
  MultiSink sink({&out.rec, &out.diags});
  Reader r(br, map, &sink);
  out.status = mesh_codec_payload(r, out.payload, codec, data.size());
}

std::vector<uint8_t> write(const MeshCodecPayload& p, uint64_t codec, uint64_t bytes,
                           Status* status = nullptr) {
  BitWriter bw;
  Writer w(&bw);
  Status st = mesh_codec_payload(w, p, codec, bytes);
  if (status) *status = st;
  EXPECT_TRUE(status || st.ok()) << st.describe();
  Measurer m;
  Status ms = mesh_codec_payload(m, p, codec, bytes);
  if (st.ok()) {
    EXPECT_TRUE(ms.ok()) << ms.describe();
    EXPECT_EQ(m.bits(), bw.position());
  }
  return bw.take();
}

std::string listed(const DiagnosticCollector& d) {
  std::string s;
  for (const auto& x : d.kept()) s += "\n  " + x.code + ": " + x.message + " at " + x.path;
  return s;
}

// ------------------------------------------------------------------------------------- Draco

std::vector<std::filesystem::path> draco_files() {
  std::vector<std::filesystem::path> out;
  const auto dir = test::streams_dir() / "draco";
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".drc") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  out.push_back(test::streams_dir() / "vdmc" / "tm14-unit-data" / "gof_0_fr_0_cbase.drc");
  return out;
}

// What libdraco says about a Draco bitstream.
struct DracoTruth {
  draco::DracoHeader header{};
  bool decoded = false;
  int att_metadata = -1;  // number of attribute metadata, -1 without metadata
  int file_entries = -1;  // entries of the geometry metadata
  int file_sub_metadata = -1;
  uint32_t faces = 0;
  int32_t position_values = -1;  // unique values of the position attribute
};

DracoTruth draco_truth(std::span<const uint8_t> data) {
  DracoTruth t;
  draco::DecoderBuffer buf;
  buf.Init(reinterpret_cast<const char*>(data.data()), data.size());
  EXPECT_TRUE(draco::PointCloudDecoder::DecodeHeader(&buf, &t.header).ok());
  draco::DecoderBuffer all;
  all.Init(reinterpret_cast<const char*>(data.data()), data.size());
  draco::Decoder decoder;
  std::unique_ptr<draco::PointCloud> pc;
  if (t.header.encoder_type == draco::TRIANGULAR_MESH) {
    auto mesh = decoder.DecodeMeshFromBuffer(&all);
    if (mesh.ok()) {
      t.faces = mesh.value()->num_faces();
      pc = std::move(mesh).value();
    }
  } else {
    auto cloud = decoder.DecodePointCloudFromBuffer(&all);
    if (cloud.ok()) pc = std::move(cloud).value();
  }
  if (pc) {
    t.decoded = true;
    if (const auto* md = pc->GetMetadata()) {
      t.att_metadata = static_cast<int>(md->attribute_metadatas().size());
      t.file_entries = md->num_entries();
      t.file_sub_metadata = static_cast<int>(md->sub_metadatas().size());
    }
    if (const auto* pos = pc->GetNamedAttribute(draco::GeometryAttribute::POSITION))
      t.position_values = static_cast<int32_t>(pos->size());
  }
  return t;
}

// `tm_options`: whether the payload carries the test model's option byte before the Draco
// bitstream (V-DMC payloads do, Draco files do not).
void check_draco(std::span<const uint8_t> data, const std::string& what, bool tm_options) {
  SCOPED_TRACE(what);
  ReadResult r;
  read(data, kMeshCodecDraco, r);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.diags.count(Severity::error), 0u) << listed(r.diags);
  ASSERT_EQ(r.payload.draco.tm_options_present, tm_options);
  const DracoTruth t = draco_truth(data.subspan(tm_options ? 1 : 0));
  const auto& h = r.payload.draco.header;
  EXPECT_EQ(h.draco_string, kDracoString);
  EXPECT_EQ(h.major_version, t.header.version_major);
  EXPECT_EQ(h.minor_version, t.header.version_minor);
  EXPECT_EQ(h.encoder_type, t.header.encoder_type);
  EXPECT_EQ(h.encoder_method, t.header.encoder_method);
  EXPECT_EQ(h.flags, t.header.flags);
  EXPECT_TRUE(t.decoded) << "libdraco does not decode it";
  if (t.decoded) {
    // libdraco keeps metadata only when it decodes it; its maps merge repeated keys.
    EXPECT_EQ(r.payload.draco.has_metadata(), t.att_metadata >= 0);
    if (r.payload.draco.has_metadata() && t.att_metadata >= 0) {
      const auto& md = r.payload.draco.metadata;
      EXPECT_EQ(static_cast<int>(md.num_att_metadata), t.att_metadata);
      EXPECT_GE(static_cast<int>(md.file_metadata.num_entries), t.file_entries);
      EXPECT_EQ(static_cast<int>(md.file_metadata.num_sub_metadata), t.file_sub_metadata);
    }
  }
  // The header, the metadata and the geometry data cover the payload.
  EXPECT_EQ(r.rec.covered, 8 * data.size());
  EXPECT_EQ(r.rec.bytes.back().name, "draco_geometry_data");
  EXPECT_EQ(write(r.payload, kMeshCodecDraco, data.size()),
            std::vector<uint8_t>(data.begin(), data.end()));
}

TEST(DracoHeader, EveryDracoFileAgreesWithLibdracoAndRewrites) {
  V3C_REQUIRE_STREAMS();
  size_t files = 0, with_metadata = 0;
  std::map<std::string, size_t> kinds;
  for (const auto& path : draco_files()) {
    const auto data = test::read_file(path);
    ASSERT_FALSE(data.empty()) << path;
    check_draco(data, path.filename().string(), false);
    ReadResult r;
    read(data, kMeshCodecDraco, r);
    ++files;
    if (r.payload.draco.has_metadata()) ++with_metadata;
    ++kinds[std::to_string(r.payload.draco.header.major_version) + "." +
            std::to_string(r.payload.draco.header.minor_version) + " " +
            r.rec.value_names["encoder_type"] + "/" + r.rec.value_names["encoder_method"]];
  }
  EXPECT_EQ(files, 26u);  // 25 Draco testdata files (MANIFEST) and the test model's base mesh
  std::cout << "[ DRACO    ] " << files << " files, " << with_metadata << " with metadata\n";
  for (const auto& [k, n] : kinds) std::cout << "[ DRACO    ] " << k << ": " << n << "\n";
}

// MANIFEST: the test model's base mesh is Draco v2.2, edgebreaker.
TEST(DracoHeader, TestModelBaseMeshIsEdgebreaker22) {
  V3C_REQUIRE_STREAMS();
  const auto data =
      test::read_file(test::streams_dir() / "vdmc" / "tm14-unit-data" / "gof_0_fr_0_cbase.drc");
  ReadResult r;
  read(data, kMeshCodecDraco, r);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.payload.draco.header.major_version, 2);
  EXPECT_EQ(r.payload.draco.header.minor_version, 2);
  EXPECT_EQ(r.rec.value_names["encoder_type"], "triangular_mesh");
  EXPECT_EQ(r.rec.value_names["encoder_method"], "mesh_edgebreaker");
  EXPECT_EQ(draco_truth(data).faces, 1178u);  // MANIFEST
}

// -------------------------------------------------------------------------- V-DMC streams

// One intra submesh payload as the test model's trace locates it.
struct TracedPayload {
  size_t bmd_nal = 0;  // index among the stream's BMD NAL units
  uint64_t size = 0;   // meshdata.getMeshDataSize()
};

struct StreamTrace {
  std::optional<uint64_t> intra_codec_id;  // BmspsIntraMeshCodecId
  size_t bmd_nal_units = 0;
  std::vector<uint64_t> nal_sizes;  // BM_NALUSIZE
  std::vector<TracedPayload> payloads;
};

StreamTrace read_trace(const std::filesystem::path& p) {
  StreamTrace t;
  std::ifstream in(p);
  std::string line;
  const std::regex size_re(R"(getMeshDataSize\(\): (\d+)\()");
  const std::regex value_re(R"(= *(-?\d+))");
  std::smatch m;
  while (std::getline(in, line)) {
    // Printed after the NAL unit it names, so it closes the NAL unit traced above it.
    if (line.find("NalUnit(basemesh) Index:") != std::string::npos) {
      ++t.bmd_nal_units;
    } else if (line.find("BM_NALUSIZE") != std::string::npos &&
               std::regex_search(line, m, value_re)) {
      t.nal_sizes.push_back(std::stoull(m[1]));
    } else if (line.find("BmspsIntraMeshCodecId") != std::string::npos &&
               std::regex_search(line, m, value_re)) {
      t.intra_codec_id = std::stoull(m[1]);
    } else if (line.find("baseMeshSubmeshDataUnitIntra meshdata") != std::string::npos &&
               std::regex_search(line, m, size_re)) {
      t.payloads.push_back({t.bmd_nal_units, std::stoull(m[1])});
    }
  }
  return t;
}

// NumVertices and NumAttributes of every submesh the decoder logged, in log order.
struct LoggedSubmesh {
  uint64_t vertices = 0;
  uint64_t attributes = 0;
};
std::vector<LoggedSubmesh> read_basemesh_log(const std::filesystem::path& dir) {
  std::vector<LoggedSubmesh> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find("_conformance_dec_basemesh_log.txt") == std::string::npos) continue;
    std::ifstream in(e.path());
    std::string line;
    const std::regex re(R"(NumVertices = (\d+), NumAttributes = (\d+))");
    std::smatch m;
    while (std::getline(in, line))
      if (std::regex_search(line, m, re)) out.push_back({std::stoull(m[1]), std::stoull(m[2])});
  }
  return out;
}

struct FoundPayload {
  std::vector<uint8_t> bytes;
  uint64_t codec = 0;
};

// The intra submesh payloads of a stream: the last N bytes of each traced BMD NAL unit's RBSP
// before its final 0x80 byte.
std::vector<FoundPayload> intra_payloads(const std::filesystem::path& stream,
                                         const StreamTrace& trace) {
  std::vector<FoundPayload> out;
  const auto data = test::read_file(stream);
  StreamParser parser(data, ParseOptions{Depth::nal});
  EXPECT_TRUE(parser.read_header().ok());
  std::vector<const NalUnit*> bmd;
  std::vector<SampleStreamV3cUnit> units;
  SampleStreamV3cUnit unit;
  Status st;
  while (parser.next(unit, st)) {
    EXPECT_TRUE(st.ok()) << st.describe();
    units.push_back(std::move(unit));
    unit = {};
  }
  for (const auto& u : units)
    if (u.unit.header.vuh_unit_type == V3C_BMD)
      for (const auto& n : u.unit.nal_stream.nal_units) bmd.push_back(&n);
  EXPECT_EQ(bmd.size(), trace.bmd_nal_units) << stream;
  EXPECT_EQ(trace.nal_sizes.size(), bmd.size());
  for (size_t i = 0; i < bmd.size() && i < trace.nal_sizes.size(); ++i)
    EXPECT_EQ(bmd[i]->ssnu_nal_unit_size, trace.nal_sizes[i]) << "BMD NAL unit " << i;
  for (const auto& tp : trace.payloads) {
    if (tp.bmd_nal >= bmd.size()) {
      ADD_FAILURE() << "traced NAL unit " << tp.bmd_nal << " not found";
      continue;
    }
    const Rbsp rbsp = extract_rbsp(bmd[tp.bmd_nal]->payload.view(), 0);
    EXPECT_FALSE(rbsp.bytes.empty());
    if (rbsp.bytes.empty()) continue;
    EXPECT_EQ(rbsp.bytes.back(), 0x80) << "BMD NAL unit " << tp.bmd_nal;
    EXPECT_GE(rbsp.bytes.size(), tp.size + 1);
    if (rbsp.bytes.size() < tp.size + 1) continue;
    const auto end = rbsp.bytes.end() - 1;
    out.push_back({std::vector<uint8_t>(end - static_cast<ptrdiff_t>(tp.size), end),
                   trace.intra_codec_id.value_or(~uint64_t{0})});
  }
  return out;
}

std::vector<std::filesystem::path> vdmc_dirs() {
  std::vector<std::filesystem::path> out;
  for (const auto& d : std::filesystem::directory_iterator(test::streams_dir() / "vdmc"))
    if (std::filesystem::is_regular_file(d.path() / (d.path().filename().string() + ".vdmc")))
      out.push_back(d.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(MebStreams, EveryIntraSubmeshPayloadParsesExactly) {
  V3C_REQUIRE_STREAMS();
  size_t payloads = 0, streams = 0, against_log = 0;
  std::map<std::string, size_t> shapes;
  for (const auto& dir : vdmc_dirs()) {
    const std::string name = dir.filename().string();
    SCOPED_TRACE(name);
    const StreamTrace trace = read_trace(dir / (name + "_hls_dec_bitstream.txt"));
    ASSERT_TRUE(trace.intra_codec_id.has_value());
    if (*trace.intra_codec_id != kMeshCodecMpegEdgebreaker) {
      EXPECT_EQ(name, "s7_ai_draco_basemesh");  // MANIFEST: the one Draco stream
      continue;
    }
    ++streams;
    const auto found = intra_payloads(dir / (name + ".vdmc"), trace);
    EXPECT_EQ(found.size(), trace.payloads.size());
    const auto logged = read_basemesh_log(dir);
    // In the all-intra streams every logged submesh is an intra payload, in the same order.
    const bool all_intra = logged.size() == found.size();
    for (size_t k = 0; k < found.size(); ++k) {
      SCOPED_TRACE("intra payload " + std::to_string(k));
      const auto& bytes = found[k].bytes;
      ReadResult r;
      read(bytes, kMeshCodecMpegEdgebreaker, r);
      ASSERT_TRUE(r.status.ok()) << r.status.describe();
      EXPECT_EQ(r.diags.count(Severity::error), 0u) << listed(r.diags);
      EXPECT_TRUE(r.payload.trailing_data.empty());
      // Elements and packets cover the payload exactly.
      EXPECT_EQ(r.rec.covered, 8 * bytes.size());
      const auto& m = r.payload.meb;
      uint64_t packets = m.position.mesh_geo_entropy_packet_size;
      for (const auto& a : m.attributes) packets += a.mesh_attribute_entropy_packet_size;
      uint64_t events = 0;
      for (const auto& b : r.rec.bytes) events += b.size;
      EXPECT_EQ(events, packets);
      EXPECT_LT(packets, bytes.size());
      EXPECT_EQ(write(r.payload, kMeshCodecMpegEdgebreaker, bytes.size()), bytes);
      if (all_intra) {
        // The log's NumAttributes is whether the decoded submesh has texture coordinates
        // (VMCDecoder::getBasemeshLog of the test model: texCoordCount() > 0), not the count.
        const bool texcoords = std::any_of(m.header.attributes.begin(), m.header.attributes.end(),
                                           [](const MeshAttributeHeader& a) {
                                             return a.mesh_attribute_type == MEB_ATTR_TEXCOORD;
                                           });
        EXPECT_EQ(texcoords ? 1u : 0u, logged[k].attributes);
        const uint64_t positions = uint64_t{m.position.mesh_position_start_count} +
                                   m.position.mesh_position_fine_residuals_count +
                                   m.position.mesh_position_coarse_residuals_count;
        EXPECT_EQ(positions, logged[k].vertices);
        ++against_log;
      }
      std::string shape = "attributes";
      for (const auto& a : r.rec.value_names)
        if (a.first.rfind("mesh_attribute_type", 0) == 0) shape += " " + a.second;
      shape += ", entropy packets " + std::to_string(m.header.mesh_entropy_packet_flag) +
               ", dedup " + std::to_string(m.header.mesh_deduplicate_method) + ", handles " +
               std::to_string(m.position.mesh_handles_count);
      ++shapes[shape];
      ++payloads;
    }
  }
  EXPECT_EQ(streams, 19u);  // MANIFEST: s1-s20, of which s7 alone codes its base mesh with Draco
  EXPECT_GT(against_log, 30u);
  std::cout << "[ MEB      ] " << payloads << " intra submesh payloads in " << streams
            << " streams, " << against_log << " checked against the basemesh logs\n";
  for (const auto& [k, n] : shapes) std::cout << "[ MEB      ] " << k << ": " << n << "\n";
}

// MANIFEST: s4's base mesh is the source mesh (7168 vertices, 14336 triangles); s1's base mesh
// has 215 vertices (basemesh log) and its decoded OBJ 27520 faces after 3 subdivision iterations
// (AsveSubdivisionIterationCount in the trace), i.e. 430 base triangles.
TEST(MebStreams, TriangleCountsAgreeWithTheSource) {
  V3C_REQUIRE_STREAMS();
  const std::map<std::string, uint32_t> triangles = {{"s4_ai_lossless", 14336}, {"s1_ai_gvd", 430}};
  for (const auto& [name, expected] : triangles) {
    const auto dir = test::streams_dir() / "vdmc" / name;
    const StreamTrace trace = read_trace(dir / (name + "_hls_dec_bitstream.txt"));
    const auto found = intra_payloads(dir / (name + ".vdmc"), trace);
    ASSERT_FALSE(found.empty()) << name;
    for (const auto& f : found) {
      ReadResult r;
      read(f.bytes, kMeshCodecMpegEdgebreaker, r);
      ASSERT_TRUE(r.status.ok()) << r.status.describe();
      EXPECT_EQ(r.payload.meb.position.mesh_triangle_count, expected) << name;
    }
  }
}

// MANIFEST: s7's three base meshes are Draco (intra mesh codec id 0) and decode to 215 vertices
// and 430 triangles. Each payload is the test model's option byte, then the Draco bitstream.
TEST(MebStreams, S7PayloadsParseAsDraco) {
  V3C_REQUIRE_STREAMS();
  const std::string name = "s7_ai_draco_basemesh";
  const auto dir = test::streams_dir() / "vdmc" / name;
  const StreamTrace trace = read_trace(dir / (name + "_hls_dec_bitstream.txt"));
  ASSERT_EQ(trace.intra_codec_id, kMeshCodecDraco);
  EXPECT_STREQ(mesh_codec_name(*trace.intra_codec_id), "draco");
  const auto found = intra_payloads(dir / (name + ".vdmc"), trace);
  ASSERT_EQ(found.size(), 3u);
  for (const auto& f : found) {
    check_draco(f.bytes, name, true);
    ReadResult r;
    read(f.bytes, f.codec, r);
    EXPECT_EQ(r.rec.value_names["encoder_type"], "triangular_mesh");
    // The model's option byte: its encoder defaults (baseMeshEncoder.hpp: dracoUsePosition,
    // dracoUseUV, dracoMeshLossless all false), which s7's encoder.cfg does not change.
    const auto& o = r.payload.draco.tm_options;
    EXPECT_FALSE(o.tm_draco_use_position_flag || o.tm_draco_use_uv_flag ||
                 o.tm_draco_mesh_lossless_flag);
    const DracoTruth t = draco_truth(std::span<const uint8_t>(f.bytes).subspan(1));
    EXPECT_EQ(t.faces, 430u);
    EXPECT_EQ(t.position_values, 215);
  }
}

// ---------------------------------------------------------------------------------- by hand

Bytes counting(size_t n, uint8_t seed) {
  std::vector<uint8_t> b(n);
  for (size_t i = 0; i < n; ++i) b[i] = static_cast<uint8_t>(i * 13 + seed);
  return Bytes(std::move(b));
}

MeshCodecPayload hand_built_meb() {
  MeshCodecPayload p;
  auto& h = p.meb.header;
  h.mesh_codec_type = 3;
  h.mesh_vertex_traversal_method = 1;
  h.position_encoding.mesh_position_bit_depth_minus1 = 31;
  h.position_encoding.mesh_position_prediction_method = 0;
  h.position_encoding.mesh_position_reverse_unification_flag = true;
  h.mesh_position_dequantize_flag = true;
  for (unsigned i = 0; i < 3; ++i) {
    h.position_dequantize.mesh_position_min[i] = 0xff800000u;  // -inf
    h.position_dequantize.mesh_position_max[i] = 0x7f7fffffu;  // FLT_MAX
  }
  h.mesh_entropy_packet_flag = true;
  h.mesh_deduplicate_method = MEB_DEDUP_DEFAULT;
  h.mesh_reindex_output = 3;
  // texcoord with separate index and stretch; octahedral normal; generic with 4 components and
  // dequantisation; material id, per face; color with a reference index.
  MeshAttributeHeader tc;
  tc.mesh_attribute_type = MEB_ATTR_TEXCOORD;
  tc.encoding.mesh_attribute_bit_depth_minus1 = 11;
  tc.encoding.mesh_attribute_separate_index_flag = true;
  MeshAttributeHeader nrm;
  nrm.mesh_attribute_type = MEB_ATTR_NORMAL;
  nrm.mesh_normal_octahedral_flag = true;
  nrm.encoding.mesh_attribute_bit_depth_minus1 = 0;
  nrm.encoding.mesh_attribute_prediction_method = 2;
  MeshAttributeHeader gen;
  gen.mesh_attribute_type = MEB_ATTR_GENERIC;
  gen.mesh_attribute_num_components_minus1 = 3;
  gen.encoding.mesh_attribute_bit_depth_minus1 = 31;
  gen.mesh_attribute_dequantize_flag = true;
  gen.dequantize.mesh_attribute_min = {0, 1, 0x80000000u, 0xffffffffu};
  gen.dequantize.mesh_attribute_max = {0x3f800000u, 2, 3, 4};
  MeshAttributeHeader mat;
  mat.mesh_attribute_type = MEB_ATTR_MATERIAL_ID;
  mat.encoding.mesh_attribute_per_face_flag = true;
  mat.encoding.mesh_attribute_bit_depth_minus1 = 7;
  MeshAttributeHeader col;
  col.mesh_attribute_type = MEB_ATTR_COLOR;
  col.encoding.mesh_attribute_reference_index_plus1 = 1000;
  col.encoding.mesh_attribute_bit_depth_minus1 = 7;
  h.attributes = {tc, nrm, gen, mat, col};
  h.mesh_attribute_count = static_cast<uint8_t>(h.attributes.size());

  auto& pos = p.meb.position;
  pos.mesh_triangle_count = std::numeric_limits<uint32_t>::max();  // 5 vu(v) bytes
  pos.mesh_position_start_count = 2;
  pos.mesh_position_fine_residuals_count = 127;    // 1 byte
  pos.mesh_position_coarse_residuals_count = 128;  // 2 bytes
  pos.mesh_clers_count = 16383;
  pos.mesh_cc_with_boundary_count = 16384;
  pos.mesh_handles_count = 0;
  pos.mesh_geo_entropy_packet_size = 300;
  pos.mesh_geo_entropy_packet = counting(300, 1);
  pos.mesh_position_start = {0, 0xffffffffu, 1, 2, 3, 0x80000000u};
  pos.deduplicate.mesh_position_deduplicate_count = 2;
  pos.deduplicate.mesh_position_deduplicate_idx = {0, 200000};
  auto& d = pos.difference;
  d.mesh_add_point_count = 3;
  d.mesh_add_point_idx_delta = {0, -1, std::numeric_limits<int32_t>::min()};
  d.mesh_delete_point_count = 1;
  d.mesh_delete_point_idx_delta = {std::numeric_limits<int32_t>::max()};
  d.mesh_modify_point_count = 2;
  d.mesh_modify_triangle_idx_delta = {-64, 63};
  d.mesh_modify_idx = {5, 70000};
  d.mesh_modify_point_idx_delta = {-65, 64};

  p.meb.attributes.resize(h.attributes.size());
  for (size_t i = 0; i < h.attributes.size(); ++i) {
    auto& a = p.meb.attributes[i];
    const uint32_t n = meb_num_components(h.attributes[i]);
    a.mesh_attribute_start_count = static_cast<uint32_t>(i % 3);
    a.mesh_attribute_fine_residuals_count = static_cast<uint32_t>(1000 * i);
    a.mesh_attribute_coarse_residuals_count = 1;
    a.mesh_attribute_entropy_packet_size = static_cast<uint32_t>(i == 3 ? 0 : 20 + i);
    a.mesh_attribute_entropy_packet = counting(a.mesh_attribute_entropy_packet_size, 7);
    const uint32_t depth = h.attributes[i].encoding.mesh_attribute_bit_depth_minus1 + 1u;
    for (uint32_t j = 0; j < a.mesh_attribute_start_count * n; ++j)
      a.mesh_attribute_start.push_back(depth == 32 ? 0xffffffffu - j
                                                   : ((1u << depth) - 1u) & (j * 977u));
  }
  p.meb.attributes[0].extra.mesh_texcoord_stretch_orientations_count = 77;
  p.meb.attributes[0].mesh_attribute_seams_count = 9;
  p.meb.attributes[0].deduplicate.mesh_attribute_deduplicate_count = 1;
  p.meb.attributes[0].deduplicate.mesh_attribute_deduplicate_idx = {12345};
  p.meb.attributes[1].extra.normal_octahedral.mesh_normal_octahedral_bit_depth_minus1 = 31;
  p.meb.attributes[1].extra.normal_octahedral.mesh_normal_octahedral_second_residual_flag = true;
  p.meb.attributes[1].extra.normal_octahedral.mesh_normal_octahedral_second_residual_count = 4;
  p.meb.attributes[3].extra.material_id = {1, 2, 300, 40000};
  return p;
}

// The bytes the Edgebreaker bitstream of a structure takes.
uint64_t meb_size(const MeshCodecPayload& p) {
  Measurer m;
  Status st = mesh_coding(m, p.meb);
  EXPECT_TRUE(st.ok()) << st.describe();
  return m.bits() / 8;
}

TEST(MebByHand, WriteReadWriteWithEdgeValues) {
  const MeshCodecPayload p = hand_built_meb();
  const uint64_t n = meb_size(p);
  const auto bytes = write(p, kMeshCodecMpegEdgebreaker, n);
  ASSERT_EQ(bytes.size(), n);
  ReadResult r;
  read(bytes, kMeshCodecMpegEdgebreaker, r);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.diags.total(), 0u) << listed(r.diags);
  EXPECT_EQ(r.rec.covered, 8 * n);
  EXPECT_EQ(write(r.payload, kMeshCodecMpegEdgebreaker, n), bytes);
  const auto& m = r.payload.meb;
  EXPECT_EQ(m.header.mesh_attribute_count, 5);
  EXPECT_EQ(m.header.position_dequantize.mesh_position_min[2], 0xff800000u);
  EXPECT_EQ(m.header.attributes[2].dequantize.mesh_attribute_min[3], 0xffffffffu);
  EXPECT_EQ(m.header.attributes[4].encoding.mesh_attribute_reference_index_plus1, 1000u);
  EXPECT_EQ(m.position.mesh_triangle_count, std::numeric_limits<uint32_t>::max());
  EXPECT_EQ(m.position.mesh_position_start[1], 0xffffffffu);
  EXPECT_EQ(m.position.difference.mesh_add_point_idx_delta[2], std::numeric_limits<int32_t>::min());
  EXPECT_EQ(m.position.difference.mesh_delete_point_idx_delta[0],
            std::numeric_limits<int32_t>::max());
  EXPECT_EQ(m.position.difference.mesh_modify_point_idx_delta[0], -65);
  EXPECT_EQ(m.attributes[2].mesh_attribute_start, p.meb.attributes[2].mesh_attribute_start);
  EXPECT_EQ(m.attributes[3].extra.material_id.mesh_materialid_f_count, 40000u);
  EXPECT_EQ(m.attributes[1].extra.normal_octahedral.mesh_normal_octahedral_second_residual_count,
            4u);
  EXPECT_EQ(m.attributes[0].deduplicate.mesh_attribute_deduplicate_idx[0], 12345u);
  EXPECT_TRUE(m.position.mesh_geo_entropy_packet == p.meb.position.mesh_geo_entropy_packet);
  // Each packet is one named bytes event of its size.
  ASSERT_EQ(r.rec.bytes.size(), 6u);  // the geometry packet and one packet per attribute
  EXPECT_EQ(r.rec.bytes[0].name, "mesh_geo_entropy_packet");
  EXPECT_EQ(r.rec.bytes[0].size, 300u);
  EXPECT_EQ(r.rec.bytes[1].name, "mesh_attribute_entropy_packet[0]");
  EXPECT_EQ(r.rec.bytes[1].size, 20u);
  // vu(v) of 2^32 - 1 takes 5 bytes, 127 one, 128 two; the value is the element's.
  EXPECT_EQ(r.rec.elements["mesh_triangle_count"].len, 40u);
  EXPECT_EQ(r.rec.elements["mesh_position_fine_residuals_count"].len, 8u);
  EXPECT_EQ(r.rec.elements["mesh_position_coarse_residuals_count"].len, 16u);
  EXPECT_EQ(r.rec.elements["mesh_position_coarse_residuals_count"].value, 128u);
  EXPECT_EQ(r.rec.value_names["mesh_attribute_type[3]"], "material_id");
  // vi(v) events carry the signed value; -65 maps to code 129, two bytes.
  EXPECT_EQ(r.rec.elements["mesh_modify_point_idx_delta[0]"].signed_value(), -65);
  EXPECT_EQ(r.rec.elements["mesh_modify_point_idx_delta[0]"].len, 16u);
}

// A mesh with a triangle count of 128 (two vu(v) bytes), a 300-byte geometry packet and one
// added point of index delta -1.
MeshCodecPayload two_byte_counts_meb() {
  MeshCodecPayload p;
  p.meb.position.mesh_triangle_count = 128;
  p.meb.position.mesh_position_start_count = 0;
  p.meb.position.mesh_geo_entropy_packet_size = 300;
  p.meb.position.mesh_geo_entropy_packet = counting(300, 0);
  p.meb.header.position_encoding.mesh_position_reverse_unification_flag = true;
  p.meb.position.difference.mesh_add_point_count = 1;
  p.meb.position.difference.mesh_add_point_idx_delta = {-1};
  return p;
}

// vu(v) is MSB-first (the test model's readVu): 128 is 0x81 0x00, 300 is 0x82 0x2C; vi(v) of -1
// is vu(v) of 1.
TEST(MebByHand, VariableLengthCodesAreMsbFirst) {
  const MeshCodecPayload p = two_byte_counts_meb();
  const uint64_t n = meb_size(p);
  const auto bytes = write(p, kMeshCodecMpegEdgebreaker, n);
  // header: u(2) u(2) u(5) ue(v) u(1) u(1) u(1) u(5) ue(v) u(2) = 21 bits, padded to 3 bytes.
  ASSERT_GT(bytes.size(), 10u);
  EXPECT_EQ(bytes[3], 0x81);
  EXPECT_EQ(bytes[4], 0x00);
  EXPECT_EQ(bytes[11], 0x82);  // mesh_geo_entropy_packet_size after six 1-byte counts
  EXPECT_EQ(bytes[12], 0x2c);
  const size_t after_packet = 13 + 300;
  EXPECT_EQ(bytes[after_packet], 0x01);      // mesh_add_point_count
  EXPECT_EQ(bytes[after_packet + 1], 0x01);  // vi(v) -1
}

// A vu(v) may take more bytes than its value needs (leading zero groups): the reader warns and
// keeps the length, so that the rewrite gives the same bytes.
TEST(MebByHand, LongerThanNeededVariableLengthCodesRewriteAsRead) {
  const MeshCodecPayload p = two_byte_counts_meb();
  auto bytes = write(p, kMeshCodecMpegEdgebreaker, meb_size(p));
  // As in VariableLengthCodesAreMsbFirst: mesh_triangle_count 0x81 0x00 at byte 3,
  // mesh_add_point_count 0x01 after the packet. Give each a leading zero group.
  const size_t add_point_count = 13 + 300;
  ASSERT_EQ(bytes[add_point_count], 0x01);
  bytes.insert(bytes.begin() + add_point_count, 0x80);
  ASSERT_EQ(bytes[3], 0x81);
  bytes.insert(bytes.begin() + 3, 0x80);
  ReadResult r;
  read(bytes, kMeshCodecMpegEdgebreaker, r);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.diags.count(Severity::warning), 2u) << listed(r.diags);
  EXPECT_EQ(r.diags.count(Severity::error), 0u) << listed(r.diags);
  EXPECT_EQ(r.payload.meb.position.mesh_triangle_count, 128u);
  EXPECT_EQ(r.payload.meb.position.difference.mesh_add_point_count, 1u);
  EXPECT_EQ(r.rec.elements["mesh_triangle_count"].len, 24u);
  EXPECT_EQ(write(r.payload, kMeshCodecMpegEdgebreaker, bytes.size()), bytes);
  // A structure changed after reading keeps the lengths of the varints it still has.
  MeshCodecPayload q = r.payload;
  q.meb.position.mesh_triangle_count = 5;
  const auto rewritten = write(q, kMeshCodecMpegEdgebreaker, bytes.size());
  ASSERT_EQ(rewritten.size(), bytes.size());
  EXPECT_EQ(rewritten[3], 0x80);
  EXPECT_EQ(rewritten[4], 0x80);
  EXPECT_EQ(rewritten[5], 0x05);
}

TEST(MebByHand, TruncationFailsAtTheElementThatRunsPastTheEnd) {
  const MeshCodecPayload p = hand_built_meb();
  const uint64_t n = meb_size(p);
  const auto bytes = write(p, kMeshCodecMpegEdgebreaker, n);
  ReadResult full;
  read(bytes, kMeshCodecMpegEdgebreaker, full);
  ASSERT_TRUE(full.status.ok());
  const uint64_t packet_bit = full.rec.bytes[0].bit;
  // Inside the geometry packet: the packet fails at its first byte.
  {
    ReadResult r;
    read(std::span<const uint8_t>(bytes).first(packet_bit / 8 + 10), kMeshCodecMpegEdgebreaker, r);
    ASSERT_FALSE(r.status.ok());
    EXPECT_EQ(r.status.error().bit, packet_bit) << r.status.describe();
    EXPECT_NE(r.status.error().message.find("mesh_geo_entropy_packet"), std::string::npos);
  }
  // Inside the 5-byte mesh_triangle_count: fails at its first bit.
  {
    const uint64_t bit = full.rec.elements["mesh_triangle_count"].bit;
    ReadResult r;
    read(std::span<const uint8_t>(bytes).first(bit / 8 + 3), kMeshCodecMpegEdgebreaker, r);
    ASSERT_FALSE(r.status.ok());
    EXPECT_EQ(r.status.error().bit, bit) << r.status.describe();
    EXPECT_NE(r.status.error().message.find("mesh_triangle_count"), std::string::npos);
  }
  // Every shorter length fails; none crashes.
  for (size_t len = 0; len < bytes.size(); ++len) {
    ReadResult r;
    read(std::span<const uint8_t>(bytes).first(len), kMeshCodecMpegEdgebreaker, r);
    EXPECT_FALSE(r.status.ok()) << len;
  }
}

TEST(MebByHand, TrailingBytesAreAnErrorAndRewriteExactly) {
  const MeshCodecPayload p = hand_built_meb();
  auto bytes = write(p, kMeshCodecMpegEdgebreaker, meb_size(p));
  bytes.insert(bytes.end(), {0xde, 0xad, 0x00});
  ReadResult r;
  read(bytes, kMeshCodecMpegEdgebreaker, r);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.diags.count(Severity::error), 1u) << listed(r.diags);
  ASSERT_FALSE(r.diags.kept().empty());
  EXPECT_EQ(r.diags.kept()[0].code, "mesh-codec-trailing-data");
  EXPECT_EQ(r.payload.trailing_data.size(), 3u);
  EXPECT_EQ(r.rec.covered, 8 * bytes.size());
  EXPECT_EQ(write(r.payload, kMeshCodecMpegEdgebreaker, bytes.size()), bytes);
  // A structure that does not fill the signalled size does not write.
  MeshCodecPayload q = r.payload;
  q.trailing_data = Bytes();
  Status st;
  (void)write(q, kMeshCodecMpegEdgebreaker, bytes.size(), &st);
  EXPECT_FALSE(st.ok());
}

TEST(MebByHand, ReservedAttributeTypeWarnsAndHasNoComponents) {
  MeshCodecPayload p;
  p.meb.position.mesh_geo_entropy_packet_size = 1;
  p.meb.position.mesh_geo_entropy_packet = counting(1, 0);
  MeshAttributeHeader a;
  a.mesh_attribute_type = 6;
  p.meb.header.attributes = {a};
  p.meb.header.mesh_attribute_count = 1;
  p.meb.attributes.resize(1);
  p.meb.attributes[0].mesh_attribute_start_count = 3;
  const uint64_t n = meb_size(p);
  const auto bytes = write(p, kMeshCodecMpegEdgebreaker, n);
  ReadResult r;
  read(bytes, kMeshCodecMpegEdgebreaker, r);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.diags.count(Severity::warning), 1u) << listed(r.diags);
  EXPECT_EQ(write(r.payload, kMeshCodecMpegEdgebreaker, n), bytes);
}

TEST(MebByHand, EmptyGeometryPacketIsAnError) {
  MeshCodecPayload p;
  const uint64_t n = meb_size(p);
  const auto bytes = write(p, kMeshCodecMpegEdgebreaker, n);
  ReadResult r;
  read(bytes, kMeshCodecMpegEdgebreaker, r);
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.diags.count(Severity::error), 1u);
  EXPECT_EQ(r.diags.kept()[0].code, "meb-empty-entropy-packet");
}

TEST(MebByHand, OverlongVariableLengthCodeFails) {
  // A mesh_coding_header of zero values (3 bytes: the two ue(v) are '1' bits), then a vu(v)
  // with six continuation bytes.
  std::vector<uint8_t> bytes = {0x00, 0x40, 0x20, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x01};
  ReadResult r;
  read(bytes, kMeshCodecMpegEdgebreaker, r);
  ASSERT_FALSE(r.status.ok());
  EXPECT_EQ(r.status.error().bit, 24u) << r.status.describe();
}

TEST(MeshCodec, UnknownCodecIsOneBytesEventAndAWarning) {
  const std::vector<uint8_t> bytes = {1, 2, 3, 4, 5};
  ReadResult r;
  read(bytes, 7, r);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(mesh_codec_name(7), nullptr);
  EXPECT_EQ(r.diags.count(Severity::warning), 1u);
  EXPECT_EQ(r.diags.kept()[0].code, "mesh-codec-unknown");
  ASSERT_EQ(r.rec.bytes.size(), 1u);
  EXPECT_EQ(r.rec.bytes[0].name, "mesh_codec_payload");
  EXPECT_EQ(r.rec.bytes[0].size, 5u);
  EXPECT_EQ(write(r.payload, 7, bytes.size()), bytes);
}

TEST(MeshCodec, NamesFollowTheTestModel) {
  EXPECT_STREQ(mesh_codec_name(0), "draco");
  EXPECT_STREQ(mesh_codec_name(1), "mpeg_edgebreaker");
  EXPECT_EQ(mesh_codec_name(2), nullptr);
}

DracoPayload hand_built_draco() {
  DracoPayload d;
  d.header.major_version = 2;
  d.header.minor_version = 2;
  d.header.encoder_type = 1;
  d.header.encoder_method = 1;
  d.header.flags = 0x8001;
  auto entry = [](const std::string& key, size_t value_size) {
    DracoMetadataEntry e;
    e.key_size = static_cast<uint8_t>(key.size());
    e.key = Bytes(std::vector<uint8_t>(key.begin(), key.end()));
    e.value_size = static_cast<uint32_t>(value_size);
    e.value = counting(value_size, 3);
    return e;
  };
  d.metadata.num_att_metadata = 1;
  d.metadata.att_metadata.resize(1);
  d.metadata.att_metadata[0].att_metadata_id = 300;
  d.metadata.att_metadata[0].metadata.num_entries = 1;
  d.metadata.att_metadata[0].metadata.entries = {entry("name", 200)};
  auto& f = d.metadata.file_metadata;
  f.num_entries = 2;
  f.entries = {entry("", 1), entry(std::string(255, 'k'), 4)};
  f.num_sub_metadata = 1;
  f.sub_metadata.resize(1);
  f.sub_metadata[0].sub_metadata_key_size = 3;
  f.sub_metadata[0].sub_metadata_key = Bytes(std::vector<uint8_t>{'s', 'u', 'b'});
  f.sub_metadata[0].metadata.num_entries = 1;
  f.sub_metadata[0].metadata.entries = {entry("x", 1)};
  d.geometry_data = counting(17, 9);
  return d;
}

TEST(DracoByHand, HeaderAndNestedMetadataRoundTrip) {
  MeshCodecPayload p;
  p.draco = hand_built_draco();
  // 11 header bytes; the rest measured by writing once with the geometry data left out.
  Measurer m;
  ASSERT_TRUE(draco_header(m, p.draco.header).ok());
  ASSERT_TRUE(draco_meta::geometry_metadata(m, p.draco.metadata).ok());
  const uint64_t n = m.bits() / 8 + p.draco.geometry_data.size();
  const auto bytes = write(p, kMeshCodecDraco, n);
  ASSERT_EQ(bytes.size(), n);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 5), "DRACO");
  EXPECT_EQ(bytes[9], 0x01);  // flags, little endian
  EXPECT_EQ(bytes[10], 0x80);
  EXPECT_EQ(bytes[11], 0x01);  // num_att_metadata
  EXPECT_EQ(bytes[12], 0xac);  // att_metadata_id 300, LEB128
  EXPECT_EQ(bytes[13], 0x02);
  ReadResult r;
  read(bytes, kMeshCodecDraco, r);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.diags.total(), 0u) << listed(r.diags);
  EXPECT_EQ(r.payload.draco.metadata.att_metadata[0].att_metadata_id, 300u);
  EXPECT_EQ(r.payload.draco.metadata.file_metadata.entries[1].key_size, 255);
  EXPECT_EQ(r.payload.draco.metadata.file_metadata.sub_metadata[0].metadata.entries[0].value_size,
            1u);
  EXPECT_EQ(r.payload.draco.geometry_data.size(), 17u);
  EXPECT_EQ(r.rec.covered, 8 * n);
  EXPECT_EQ(write(r.payload, kMeshCodecDraco, n), bytes);
  // Bitstream 1.2 has no metadata even with the flag set: the rest is geometry data.
  MeshCodecPayload old;
  old.draco.header = p.draco.header;
  old.draco.header.major_version = 1;
  old.draco.header.minor_version = 2;
  old.draco.geometry_data = counting(5, 1);
  const auto old_bytes = write(old, kMeshCodecDraco, 16);
  ReadResult o;
  read(old_bytes, kMeshCodecDraco, o);
  ASSERT_TRUE(o.status.ok());
  EXPECT_FALSE(o.payload.draco.has_metadata());
  EXPECT_EQ(o.payload.draco.geometry_data.size(), 5u);
}

TEST(DracoByHand, BadMagicTruncationAndDeepMetadata) {
  // A wrong magic is an error diagnostic; parsing goes on.
  std::vector<uint8_t> bytes = {'D', 'R', 'A', 'C', 'A', 2, 2, 1, 1, 0, 0, 0xaa};
  ReadResult r;
  read(bytes, kMeshCodecDraco, r);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.diags.count(Severity::error), 1u);
  EXPECT_EQ(write(r.payload, kMeshCodecDraco, bytes.size()), bytes);
  // Truncated inside flags: fails at the flags.
  ReadResult t;
  read(std::span<const uint8_t>(bytes).first(10), kMeshCodecDraco, t);
  ASSERT_FALSE(t.status.ok());
  EXPECT_EQ(t.status.error().bit, 72u) << t.status.describe();
  // Metadata nested deeper than the limit fails cleanly: each level is num_entries 0 then one
  // sub-metadata with an empty key.
  std::vector<uint8_t> deep = {'D', 'R', 'A', 'C', 'O', 2, 2, 1, 1, 0x00, 0x80, 0x00};
  for (int i = 0; i < 1000; ++i) deep.insert(deep.end(), {0x00, 0x01, 0x00});
  ReadResult d;
  read(deep, kMeshCodecDraco, d);
  ASSERT_FALSE(d.status.ok());
  EXPECT_NE(d.status.error().message.find("nested"), std::string::npos);
  // A metadata count far beyond the bytes left fails before allocating.
  std::vector<uint8_t> many = {'D', 'R', 'A', 'C', 'O', 2, 2, 1, 1, 0x00, 0x80, 0xff, 0xff, 0x7f};
  ReadResult mm;
  read(many, kMeshCodecDraco, mm);
  ASSERT_FALSE(mm.status.ok());
}

}  // namespace
}  // namespace v3c
