// MPEG Edgebreaker decoding of what no V-DMC stream here codes, against test vectors made by the
// test model v14.0's standalone encoder and decoded by its decoder (tests/data/edgebreaker):
// normals by every predictor (delta, parallelogram, cross), octahedral or not, with and without
// the second residual, several bit depths, both traversals, their own index table; generic
// attributes of 1 to 4 components; signalled duplicate vertices; reverse unification with normals
// and without texture coordinates. expected.txt gives, per vector, the test model's decoded
// counts and three MD5s of its arrays: positions, triangles, texture coordinates and their
// triangles in the conformance layout (docs/hashes.md); normals as little-endian doubles then
// their own triangles as int32; each generic attribute's values as doubles then its own
// triangles.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "v3c/decoder/basemesh/edgebreaker/mesh_decoding.hpp"
#include "v3c/decoder/md5.hpp"
#include "v3c/syntax/bit_reader.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"

namespace {

const std::string kDir = std::string(V3C_SOURCE_DIR) + "/tests/data/edgebreaker/";

struct Vector {
  std::string name;
  size_t vertices = 0, triangles = 0, texcoords = 0, normals = 0;
  std::string conformance_md5, normals_md5, generic_md5;
};

void PrintTo(const Vector& v, std::ostream* os) { *os << v.name; }

std::vector<Vector> vectors() {
  std::vector<Vector> out;
  std::ifstream in(kDir + "expected.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Vector v;
    fields >> v.name >> v.vertices >> v.triangles >> v.texcoords >> v.normals >>
        v.conformance_md5 >> v.normals_md5 >> v.generic_md5;
    out.push_back(v);
  }
  return out;
}

template <class T>
void append(std::vector<uint8_t>& bytes, T x) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  bytes.insert(bytes.end(), b, b + sizeof(T));
}

template <class T, size_t N>
void append(std::vector<uint8_t>& bytes, const std::vector<std::array<T, N>>& values) {
  for (const auto& value : values)
    for (T x : value) append(bytes, x);
}

class EdgebreakerVector : public testing::TestWithParam<Vector> {};

TEST_P(EdgebreakerVector, DecodesAsTheTestModel) {
  const Vector& expected = GetParam();
  std::ifstream file(kDir + expected.name + ".eb", std::ios::binary);
  ASSERT_TRUE(file) << "missing " << kDir << expected.name << ".eb";
  const std::vector<uint8_t> data((std::istreambuf_iterator<char>(file)), {});
  v3c::BitReader bits({data.data(), data.size()});
  v3c::PositionMap map;
  v3c::Reader reader(bits, map, nullptr);
  v3c::MeshCodecPayload payload;
  const v3c::Status parsed =
      v3c::mesh_codec_payload(reader, payload, v3c::kMeshCodecMpegEdgebreaker, data.size());
  ASSERT_TRUE(parsed.ok()) << parsed.describe();
  namespace eb = v3c::decoder::edgebreaker;
  eb::Symbols symbols;
  const v3c::Status entropy = eb::decode_symbols(payload.meb, uint64_t{1} << 24, symbols);
  ASSERT_TRUE(entropy.ok()) << entropy.describe();
  eb::MeshDecoder decoder;
  v3c::decoder::Mesh mesh;
  const v3c::Status decoded = decoder.decode(payload.meb, symbols, mesh);
  ASSERT_TRUE(decoded.ok()) << decoded.describe();

  EXPECT_EQ(mesh.positions.size(), expected.vertices);
  EXPECT_EQ(mesh.triangles.size(), expected.triangles);
  EXPECT_EQ(mesh.texcoords.size(), expected.texcoords);
  EXPECT_EQ(mesh.normals.size(), expected.normals);
  EXPECT_EQ(v3c::decoder::conformance_md5(mesh), expected.conformance_md5);
  std::vector<uint8_t> normals;
  append(normals, mesh.normals);
  append(normals, mesh.normal_triangles);
  EXPECT_EQ(v3c::decoder::md5_hex(normals), expected.normals_md5);
  std::vector<uint8_t> generic;
  for (const v3c::decoder::GenericAttribute& g : mesh.generic) {
    for (double x : g.values) append(generic, x);
    append(generic, g.triangles);
  }
  EXPECT_EQ(v3c::decoder::md5_hex(generic), expected.generic_md5);
  for (const auto& t : mesh.normal_triangles)
    for (int32_t n : t) ASSERT_LT(size_t(n), mesh.normals.size());
}

INSTANTIATE_TEST_SUITE_P(TestModel, EdgebreakerVector, testing::ValuesIn(vectors()),
                         [](const testing::TestParamInfo<Vector>& p) { return p.param.name; });

TEST(EdgebreakerVectors, AreAllThere) { EXPECT_GE(vectors().size(), 61u); }

}  // namespace
