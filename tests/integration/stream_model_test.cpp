// The stream model (v3c::Stream): units that outlive the stream and stay whole, the parameter-set
// stores read-only, each unit's VPS.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "support/streams.hpp"
#include "v3c/parser/stream.hpp"
#include "v3c/parser/stream_writer.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;

fs::path vdmc(const std::string& name) {
  return test::streams_dir() / "vdmc" / name / (name + ".vdmc");
}

std::vector<uint8_t> file_bytes(std::FILE* f) {
  std::vector<uint8_t> out;
  std::rewind(f);
  for (int c; (c = std::fgetc(f)) != EOF;) out.push_back(static_cast<uint8_t>(c));
  return out;
}

// Every unit kept past the end of its stream still writes back to the file's bytes: the units
// keep the mapped file, their payload views included, alive.
TEST(StreamModel, UnitsOutliveTheStreamWithTheirBytes) {
  V3C_REQUIRE_STREAMS();
  for (const char* name : {"s3_ld_inter_gvd", "s11_ra_inter_gvd"}) {
    SCOPED_TRACE(name);
    std::vector<UnitRef> units;
    SampleStreamV3cHeader header;
    {
      std::unique_ptr<Stream> stream;
      ASSERT_TRUE(Stream::open(vdmc(name).string(), ParseOptions{Depth::full}, stream).ok());
      header = stream->header();
      Status st;
      for (UnitRef u; stream->next(u, st);) units.push_back(u);
      ASSERT_TRUE(st.ok()) << st.describe();
      EXPECT_NE(stream->file(), nullptr);
    }
    std::FILE* out = std::tmpfile();
    ASSERT_NE(out, nullptr);
    StreamWriter writer(out);
    ASSERT_TRUE(writer.write_header(header).ok());
    for (const UnitRef& u : units) ASSERT_TRUE(writer.write_unit(*u).ok());
    std::fflush(out);
    EXPECT_EQ(file_bytes(out), test::read_file(vdmc(name)));
    std::fclose(out);
  }
}

// The parameter sets as the stream's units carry them (MANIFEST: s7 codes its base mesh with
// Draco, intra mesh codec id 0; s1 with MPEG Edgebreaker), and each unit's VPS by its id.
TEST(StreamModel, ParameterSetsAndTheVpsOfEachUnit) {
  V3C_REQUIRE_STREAMS();
  for (const auto& [name, codec] : {std::pair{"s7_ai_draco_basemesh", 0u}, {"s1_ai_gvd", 1u}}) {
    SCOPED_TRACE(name);
    std::unique_ptr<Stream> stream;
    ASSERT_TRUE(Stream::open(vdmc(name).string(), ParseOptions{Depth::full}, stream).ok());
    EXPECT_EQ(stream->parameter_sets(0), nullptr);
    Status st;
    bool saw_layer = false;
    for (UnitRef u; stream->next(u, st);) {
      const V3cUnitHeader& h = u->unit.header;
      if (h.vuh_unit_type == V3C_VPS) continue;
      const V3cParameterSet* vps = stream->vps_of(h);
      ASSERT_NE(vps, nullptr);
      EXPECT_EQ(vps->vps_v3c_parameter_set_id, h.vuh_v3c_parameter_set_id);
      if (h.vuh_unit_type != V3C_BMD) continue;
      const SubBitstreamSets* sets = stream->parameter_sets(h.vuh_atlas_id);
      ASSERT_NE(sets, nullptr);
      for (const NalUnit& n : u->unit.nal_stream.nal_units) {
        const auto* layer = std::get_if<BaseMeshSubmeshLayer>(&n.structure);
        if (!layer) continue;
        const auto* fps =
            sets->base_mesh.find_fps(layer->header.smh_submesh_frame_parameter_set_id);
        ASSERT_NE(fps, nullptr);
        const auto* sps = sets->base_mesh.find_sps(fps->bfps_mesh_sequence_parameter_set_id);
        ASSERT_NE(sps, nullptr);
        EXPECT_EQ(sps->bmsps_intra_mesh_codec_id, codec);
        saw_layer = true;
      }
    }
    EXPECT_TRUE(st.ok()) << st.describe();
    EXPECT_TRUE(saw_layer);
  }
}

// Bytes given by the caller: no file, the same units.
TEST(StreamModel, ReadsBytesTheCallerKeeps) {
  V3C_REQUIRE_STREAMS();
  const std::vector<uint8_t> data = test::read_file(vdmc("s19_ld_skip"));
  Stream stream(data, ParseOptions{Depth::full});
  ASSERT_TRUE(stream.read_header().ok());
  EXPECT_EQ(stream.file(), nullptr);
  Status st;
  size_t units = 0;
  for (UnitRef u; stream.next(u, st);) ++units;
  EXPECT_TRUE(st.ok());
  EXPECT_GE(units, 4u);
  EXPECT_EQ(stream.position(), data.size());
}

}  // namespace
}  // namespace v3c
