// Frame reconstruction against the reference decoder's mesh-frame logs: on every V-DMC stream,
// every frame's mesh (its submeshes appended) hashes to the MD5 the model logs before
// post-reconstruction, and after it.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <bit>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <string>

#include "support/archive.hpp"
#include "support/assemble.hpp"
#include "support/geometry_video.hpp"
#include "support/ply.hpp"
#include "support/streams.hpp"
#include "v3c/decoder/mesh/mesh_files.hpp"
#include "v3c/decoder/reconstruction/frame_reconstruction.hpp"
#include "v3c/decoder/video/video_decoder.hpp"

namespace v3c::decoder {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> logged_md5s(const fs::path& log, const std::string& header) {
  std::vector<std::string> out;
  std::ifstream in(log);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("*")) {
      inside = line == header;
      continue;
    }
    std::smatch m;
    if (inside && std::regex_search(line, m, std::regex("MD5checksum = ([0-9a-f]{32})")))
      out.push_back(m[1]);
  }
  return out;
}

// Bit for bit, the sign of a zero too.
template <class Rows>
bool same_bits(const Rows& a, const Rows& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].size() != b[i].size()) return false;
    for (size_t k = 0; k < a[i].size(); ++k)
      if (std::bit_cast<uint64_t>(a[i][k]) != std::bit_cast<uint64_t>(b[i][k])) return false;
  }
  return true;
}

// The stream's frames with their base meshes and displacements decoded, and its geometry
// pictures (map 0) by output index.
test::Assembled decoded_frames(const fs::path& path, std::vector<video::Picture>& geometry) {
  FrameAssembler::Options options;
  options.decode_base_mesh = true;
  options.decode_displacements = true;
  return test::assemble(path, options, [&](const SampleStreamV3cUnit& u) {
    test::add_geometry_pictures(u, geometry);
    return 1;
  });
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every frame's mesh hashes to the model's mframe log and, after post-reconstruction (s14's
// zippering), to its rec_mframe log; its OBJ file (positions, texture coordinates and normals
// printed as the model prints them) is the reference decoder's decoded OBJ byte for byte, and
// its PLY file holds the doubles of the model's exact PLY file (positions, normals, faces, each
// corner's texture coordinates) bit for bit (s7 has no exact PLY files).
TEST(Reconstruction, MeshFramesHashAsTheModelLogsThem) {
  V3C_REQUIRE_STREAMS();
  const fs::path scratch =
      fs::temp_directory_path() /
      ("v3c-reconstruction-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  size_t exact = 0, obj_files = 0, ply_files = 0;
  for (const fs::path& path : test::all_v3c_streams()) {
    if (path.extension() != ".vdmc") continue;
    const std::string name = path.stem().string();
    SCOPED_TRACE(name);
    std::vector<video::Picture> geometry;
    const test::Assembled d = decoded_frames(path, geometry);
    const auto expected =
        logged_md5s(test::conformance_log(path, "mframe_log"),
                    "**********MESH FRAME (before post-reconstruction)**********");
    ASSERT_EQ(d.frames.size(), expected.size());
    const auto rec_expected = logged_md5s(test::conformance_log(path, "rec_mframe_log"),
                                          "**********RECONSTRUCTED MESH FRAME**********");
    ASSERT_EQ(rec_expected.size(), expected.size());
    size_t equal = 0;
    for (const AssembledFrame& f : d.frames) {
      ReconstructedFrame r;
      const video::Picture* g =
          f.output_index < geometry.size() ? &geometry[f.output_index] : nullptr;
      const Status st = reconstruct_frame(f, g, {}, r);
      ASSERT_TRUE(st.ok()) << st.describe();
      EXPECT_EQ(conformance_md5(r.mesh), expected[f.output_index]) << "frame " << f.output_index;
      equal += conformance_md5(r.mesh) == expected[f.output_index];
      EXPECT_EQ(conformance_md5(r.output()), rec_expected[f.output_index])
          << "frame " << f.output_index << " after post-reconstruction";
      const fs::path objs = scratch / name;
      if (!fs::exists(objs)) {
        ASSERT_TRUE(
            test::extract_archive(path.parent_path() / (name + "_decoded_obj.tar.xz"), objs));
      }
      const std::string stem = fmt::format("{}_{:04}_dec", name, f.output_index);
      const std::string theirs = slurp(objs / (stem + ".obj"));
      const std::string ours = obj_text(r.output(), {.material_library = stem + ".mtl"});
      EXPECT_TRUE(ours == theirs) << stem << ".obj differs (" << ours.size() << " against "
                                  << theirs.size() << " bytes)";
      obj_files += ours == theirs;
      const fs::path exact_ply = path.parent_path() / "ply_exact" / (stem + ".ply.xz");
      if (!fs::exists(exact_ply)) continue;
      const fs::path their_ply = scratch / (stem + ".theirs.ply"),
                     our_ply = scratch / (stem + ".ply");
      ASSERT_TRUE(test::decompress_xz(exact_ply, their_ply));
      {
        std::ofstream out(our_ply, std::ios::binary);
        const std::string bytes = ply_bytes(r.output());
        out.write(bytes.data(), std::streamsize(bytes.size()));
      }
      test::PlyMesh a, b;
      std::string error;
      ASSERT_TRUE(test::read_ply(our_ply, a, error)) << error;
      ASSERT_TRUE(test::read_ply(their_ply, b, error)) << error;
      const bool same = same_bits(a.positions, b.positions) && same_bits(a.normals, b.normals) &&
                        a.faces == b.faces && same_bits(a.face_texcoords, b.face_texcoords);
      EXPECT_TRUE(same) << stem << ".ply: not the model's doubles";
      ply_files += same;
      fs::remove(their_ply);
      fs::remove(our_ply);
    }
    exact += equal == d.frames.size();
  }
  EXPECT_EQ(exact, 20u);      // MANIFEST: s1..s20
  EXPECT_EQ(obj_files, 69u);  // every frame of every stream
  EXPECT_EQ(ply_files, 66u);  // those but s7's 3
  fs::remove_all(scratch);
}

// --lod K: the streams decoded by the reference decoder at a target level of detail
// (MANIFEST: lod/lod0..lod2 of s1, s3, s9 and s11, its --decTargetLoD=K) give its mesh-frame
// MD5s and its OBJ files byte for byte at each K.
TEST(Reconstruction, LevelsOfDetailAreTheModelsTargetLoDDecodes) {
  V3C_REQUIRE_STREAMS();
  const fs::path scratch =
      fs::temp_directory_path() /
      ("v3c-lod-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  size_t streams = 0, frames = 0, obj_files = 0, references = 0;
  for (const fs::path& path : test::all_v3c_streams()) {
    if (path.extension() != ".vdmc" || !fs::exists(path.parent_path() / "lod")) continue;
    ++streams;
    const std::string name = path.stem().string();
    SCOPED_TRACE(name);
    std::vector<video::Picture> geometry;
    const test::Assembled d = decoded_frames(path, geometry);
    for (uint32_t k = 0; k < 3; ++k) {
      SCOPED_TRACE("K = " + std::to_string(k));
      const fs::path folder = path.parent_path() / "lod" / ("lod" + std::to_string(k));
      const auto expected =
          logged_md5s(folder / (name + "_GOF_0_conformance_dec_mframe_log.txt"),
                      "**********MESH FRAME (before post-reconstruction)**********");
      ASSERT_EQ(d.frames.size(), expected.size());
      const fs::path objs = scratch / (name + std::to_string(k));
      ASSERT_TRUE(test::extract_archive(
          folder / fmt::format("{}_lod{}_decoded_obj.tar.xz", name, k), objs));
      for (const auto& e : fs::directory_iterator(objs))
        references += e.path().extension() == ".obj";
      for (const AssembledFrame& f : d.frames) {
        ReconstructedFrame r;
        const video::Picture* g =
            f.output_index < geometry.size() ? &geometry[f.output_index] : nullptr;
        ReconstructionOptions lod;
        lod.lod = k;
        const Status st = reconstruct_frame(f, g, lod, r);
        ASSERT_TRUE(st.ok()) << st.describe();
        ++frames;
        EXPECT_EQ(conformance_md5(r.mesh), expected[f.output_index]) << "frame " << f.output_index;
        const std::string stem = fmt::format("{}_{:04}_dec", name, f.output_index);
        const std::string ours = obj_text(r.mesh, {.material_library = stem + ".mtl"});
        EXPECT_TRUE(ours == slurp(objs / (stem + ".obj"))) << stem << ".obj differs";
        obj_files += ours == slurp(objs / (stem + ".obj"));
      }
    }
  }
  EXPECT_EQ(streams, 4u);  // MANIFEST: s1, s3, s9, s11
  EXPECT_EQ(obj_files, frames);
  EXPECT_EQ(obj_files, references);
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace v3c::decoder
