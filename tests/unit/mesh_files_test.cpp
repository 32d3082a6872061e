// The mesh files of decode --base-mesh, by a hand-made mesh: the OBJ lines and number format of
// the test model's OBJ writer (C++ stream defaults: 6 significant digits), and a PLY whose
// doubles and indices are the mesh's, bit for bit.
#include <gtest/gtest.h>

#include <cstring>

#include "v3c/decoder/mesh/mesh_files.hpp"

namespace v3c::decoder {
namespace {

Mesh two_triangles() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1.5, -2, 1023}, {0.1, 1234567, 1e-7}, {3, 3, 3}};
  m.triangles = {{0, 1, 2}, {2, 1, 3}};
  m.texcoords = {{0.25, 0.75}, {1.0 / 3, 0}, {1, 1}};
  m.texcoord_triangles = {{0, 1, 2}, {2, 1, 0}};
  return m;
}

TEST(MeshFiles, ObjHasTheModelsLinesAndNumbers) {
  EXPECT_EQ(obj_text(two_triangles(), {.material_library = "a.mtl"}),
            "mtllib a.mtl\n"
            "v 0 0 0\n"
            "v 1.5 -2 1023\n"
            "v 0.1 1.23457e+06 1e-07\n"
            "v 3 3 3\n"
            "vt 0.25 0.75\n"
            "vt 0.333333 0\n"
            "vt 1 1\n"
            "f 1/1 2/2 3/3\n"
            "f 3/3 2/2 4/1\n");
  Mesh plain = two_triangles();
  plain.texcoords.clear();
  plain.texcoord_triangles.clear();
  EXPECT_EQ(obj_text(plain),
            "v 0 0 0\nv 1.5 -2 1023\nv 0.1 1.23457e+06 1e-07\nv 3 3 3\n"
            "f 1 2 3\nf 3 2 4\n");
}

// Normals with their own index, as a decoded base mesh has them: faces name them as the model's
// writer does (v/vt/vn, or v//vn without texture coordinates); normals that share the positions'
// index are listed and not named.
TEST(MeshFiles, ObjNamesNormalsByTheirOwnIndex) {
  Mesh m = two_triangles();
  m.normals = {{0, 0, 1}, {0.5, -0.5, 0}};
  m.normal_triangles = {{0, 0, 1}, {1, 1, 0}};
  const std::string faces = "f 1/1/1 2/2/1 3/3/2\nf 3/3/2 2/2/2 4/1/1\n";
  const std::string with_uv = obj_text(m);
  EXPECT_NE(with_uv.find("vt 1 1\nvn 0 0 1\nvn 0.5 -0.5 0\nf "), std::string::npos) << with_uv;
  EXPECT_TRUE(with_uv.ends_with(faces)) << with_uv;
  m.texcoords.clear();
  m.texcoord_triangles.clear();
  EXPECT_TRUE(obj_text(m).ends_with("f 1//1 2//1 3//2\nf 3//2 2//2 4//1\n")) << obj_text(m);
  m.normal_triangles.clear();
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  EXPECT_TRUE(obj_text(m).ends_with("vn 0 0 1\nf 1 2 3\nf 3 2 4\n")) << obj_text(m);
}

template <class T>
T read_at(const std::string& s, size_t& at) {
  T v{};
  std::memcpy(&v, s.data() + at, sizeof v);
  at += sizeof v;
  return v;
}

TEST(MeshFiles, PlyKeepsEveryDoubleAndIndex) {
  const Mesh m = two_triangles();
  const std::string ply = ply_bytes(m);
  const size_t body = ply.find("end_header\n");
  ASSERT_NE(body, std::string::npos);
  EXPECT_TRUE(ply.starts_with("ply\nformat binary_little_endian 1.0\n"));
  const std::string header = ply.substr(0, body);
  for (const char* line :
       {"element vertex 4\n", "property double x\n", "element face 2\n",
        "property list uchar int vertex_indices\n", "property list uchar double texcoord\n",
        "property list uchar int texcoord_indices\n", "element texcoord 3\n", "property double u\n",
        "property double v\n"})
    EXPECT_NE(header.find(line), std::string::npos) << line;
  size_t at = body + 11;
  for (const auto& p : m.positions)
    for (double x : p) EXPECT_EQ(read_at<double>(ply, at), x);
  for (size_t f = 0; f < 2; ++f) {
    EXPECT_EQ(read_at<uint8_t>(ply, at), 3);
    for (int32_t v : m.triangles[f]) EXPECT_EQ(read_at<int32_t>(ply, at), v);
    EXPECT_EQ(read_at<uint8_t>(ply, at), 6);
    for (int32_t c : m.texcoord_triangles[f])
      for (double x : m.texcoords[static_cast<size_t>(c)]) EXPECT_EQ(read_at<double>(ply, at), x);
    EXPECT_EQ(read_at<uint8_t>(ply, at), 3);
    for (int32_t c : m.texcoord_triangles[f]) EXPECT_EQ(read_at<int32_t>(ply, at), c);
  }
  for (const auto& uv : m.texcoords)
    for (double x : uv) EXPECT_EQ(read_at<double>(ply, at), x);
  EXPECT_EQ(at, ply.size());
}

}  // namespace
}  // namespace v3c::decoder
