// Base-mesh decoding: the Draco submeshes against the reference decoder's base-mesh log, and on
// every V-DMC stream one decoded entry per submesh layer, a submesh that does not decode
// carrying its reason and a diagnostic (conformance_logs_test.cpp compares every stream's log).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "support/assemble.hpp"
#include "support/streams.hpp"
#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/decoder/logs/base_mesh_log.hpp"
#include "v3c/parser/stream.hpp"

namespace v3c::decoder {
namespace {

namespace fs = std::filesystem;

using Decoded = test::Assembled;

Decoded decode(const fs::path& path) {
  FrameAssembler::Options options;
  options.decode_base_mesh = true;
  return test::assemble(path, options);
}

std::string without_spaces(std::string s) {
  std::erase_if(s, [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
  return s;
}

std::vector<std::string> reference_lines(const fs::path& log) {
  std::vector<std::string> lines;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(without_spaces(line));
  return lines;
}

std::vector<std::string> our_lines(const Decoded& d) {
  std::vector<std::shared_ptr<const DecodedBaseMeshFrame>> frames;
  for (const AssembledFrame& f : d.frames)
    if (f.base_mesh && f.base_mesh->decoded) frames.push_back(f.base_mesh->decoded);
  std::vector<std::string> lines{without_spaces(kBaseMeshLogHeader)};
  for (const std::string& l : base_mesh_log_lines(frames)) lines.push_back(without_spaces(l));
  return lines;
}

// MANIFEST: s7's three Draco payloads decode to 215 vertices each; the reference decoder's log
// gives their MD5s. Stock libdraco (the payloads set none of the model's Draco options) gives the
// model's vertex and corner order.
TEST(BaseMeshDecoding, DracoSubmeshesEqualTheReferenceLog) {
  V3C_REQUIRE_STREAMS();
  const fs::path s7 =
      test::streams_dir() / "vdmc" / "s7_ai_draco_basemesh" / "s7_ai_draco_basemesh.vdmc";
  const Decoded d = decode(s7);
  EXPECT_TRUE(d.diagnostics.empty()) << d.diagnostics.front();
  ASSERT_EQ(d.frames.size(), 3u);
  EXPECT_EQ(our_lines(d), reference_lines(test::conformance_log(s7, "basemesh_log")));
  for (const AssembledFrame& f : d.frames) {
    ASSERT_TRUE(f.base_mesh && f.base_mesh->decoded);
    for (const DecodedSubmesh& s : f.base_mesh->decoded->submeshes) {
      ASSERT_TRUE(s.mesh) << s.status.describe();
      EXPECT_EQ(s.mesh->positions.size(), 215u);
      // Texture coordinates scaled into [0, 1] by the BMSPS bit depth; one per corner triangle.
      EXPECT_EQ(s.mesh->texcoord_triangles.size(), s.mesh->triangles.size());
      for (const auto& uv : s.mesh->texcoords) {
        EXPECT_GE(uv[0], 0.0);
        EXPECT_LE(uv[1], 1.0);
      }
    }
  }
}

// Every base-mesh frame of every stream is decoded or says why not, never silently dropped.
TEST(BaseMeshDecoding, EverySubmeshIsDecodedOrSaysWhy) {
  V3C_REQUIRE_STREAMS();
  size_t streams = 0;
  for (const fs::path& path : test::all_v3c_streams()) {
    if (path.extension() != ".vdmc") continue;
    ++streams;
    SCOPED_TRACE(path.filename().string());
    const Decoded d = decode(path);
    ASSERT_FALSE(d.frames.empty());
    size_t failed = 0;
    for (const AssembledFrame& f : d.frames) {
      ASSERT_TRUE(f.base_mesh && f.base_mesh->decoded);
      const DecodedBaseMeshFrame& b = *f.base_mesh->decoded;
      EXPECT_EQ(b.submeshes.size(), f.base_mesh->layers.size());
      EXPECT_EQ(b.order, f.base_mesh->order);
      bool frame_failed = false;
      for (const DecodedSubmesh& s : b.submeshes) {
        EXPECT_EQ(!s.mesh, !s.status.ok());
        if (!s.mesh) {
          frame_failed = true;
          EXPECT_NE(s.status.error().message.find("submesh"), std::string::npos);
        }
      }
      failed += frame_failed;
    }
    EXPECT_EQ(d.diagnostics.size(), failed);
  }
  EXPECT_EQ(streams, 20u);  // MANIFEST: s1..s20
}

}  // namespace
}  // namespace v3c::decoder
