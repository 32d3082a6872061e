// The base-mesh log's layout, by hand-made frames, against what the reference decoder writes
// (its getBasemeshLog): one slot per order count from 0 with the largest submesh count, empty
// slots with 0 vertices and the MD5 of nothing, the submesh id it logs (the first index whose
// signalled id equals the submesh index, -1 if none), and the mesh MD5 over the four arrays.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "v3c/decoder/logs/base_mesh_log.hpp"
#include "v3c/decoder/md5.hpp"

namespace v3c::decoder {
namespace {

std::shared_ptr<const DecodedBaseMeshFrame> frame(int64_t order, std::vector<uint32_t> ids,
                                                  std::vector<uint32_t> decoded_indices,
                                                  std::shared_ptr<const Mesh> mesh) {
  auto f = std::make_shared<DecodedBaseMeshFrame>();
  f->order = order;
  f->submesh_count = static_cast<uint32_t>(ids.size());
  f->submesh_ids = std::move(ids);
  for (uint32_t i : decoded_indices) {
    DecodedSubmesh s;
    s.submesh_index = i;
    s.submesh_id = f->submesh_ids[i];
    s.mesh = mesh;
    f->submeshes.push_back(s);
  }
  return f;
}

// MD5 of nothing (RFC 1321's test suite).
constexpr const char* kEmptyMd5 = "d41d8cd98f00b204e9800998ecf8427e";

TEST(BaseMeshLog, SlotsByOrderCountAndTheModelsSubmeshId) {
  auto mesh = std::make_shared<Mesh>();
  mesh->positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh->triangles = {{0, 1, 2}};
  // Signalled ids 1, 0: the model logs for index 0 the index whose id is 0 (1), for index 1
  // the index whose id is 1 (0).
  const auto lines =
      base_mesh_log_lines({frame(2, {1, 0}, {0, 1}, mesh), frame(0, {1, 0}, {1}, mesh)});
  const std::string md5 = conformance_md5(*mesh);
  const std::vector<std::string> expected = {
      "IdxOutOrderCntVal = 0, NumSubmeshes = 2,",
      "SubmeshID = 1, NumVertices = 0, NumAttributes = 0, MD5checkSumSubmesh = " +
          std::string(kEmptyMd5) + ",",
      "SubmeshID = 0, NumVertices = 3, NumAttributes = 0, MD5checkSumSubmesh = " + md5 + ",",
      "IdxOutOrderCntVal = 1, NumSubmeshes = 2,",
      "SubmeshID = 1, NumVertices = 0, NumAttributes = 0, MD5checkSumSubmesh = " +
          std::string(kEmptyMd5) + ",",
      "SubmeshID = 0, NumVertices = 0, NumAttributes = 0, MD5checkSumSubmesh = " +
          std::string(kEmptyMd5) + ",",
      "IdxOutOrderCntVal = 2, NumSubmeshes = 2,",
      "SubmeshID = 1, NumVertices = 3, NumAttributes = 0, MD5checkSumSubmesh = " + md5 + ",",
      "SubmeshID = 0, NumVertices = 3, NumAttributes = 0, MD5checkSumSubmesh = " + md5 + ",",
  };
  EXPECT_EQ(lines, expected);
  // One submesh of id 5: no index has id 0.
  const auto five = base_mesh_log_lines({frame(0, {5}, {0}, mesh)});
  ASSERT_EQ(five.size(), 2u);
  EXPECT_EQ(five[1].rfind("SubmeshID = -1, NumVertices = 3,", 0), 0u) << five[1];
}

// The MD5 over positions, triangles, texture coordinates and their triangles in that order, as
// little-endian doubles and int32: the bytes laid out by hand hash alike.
TEST(BaseMeshLog, MeshMd5IsOverTheFourArraysInOrder) {
  Mesh m;
  m.positions = {{1.5, -2.0, 3.25}};
  m.triangles = {{0, 0, 0}};
  m.texcoords = {{0.5, 0.25}};
  m.texcoord_triangles = {{0, 0, 0}};
  std::vector<uint8_t> bytes;
  auto put = [&](const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    bytes.insert(bytes.end(), b, b + n);
  };
  for (double d : {1.5, -2.0, 3.25}) put(&d, 8);
  for (int32_t i : {0, 0, 0}) put(&i, 4);
  for (double d : {0.5, 0.25}) put(&d, 8);
  for (int32_t i : {0, 0, 0}) put(&i, 4);
  EXPECT_EQ(conformance_md5(m), md5_hex(bytes));
  EXPECT_EQ(conformance_md5(Mesh{}), kEmptyMd5);
}

// Order counts far apart: the empty slots between them are bounded.
TEST(BaseMeshLog, EmptySlotsAreBounded) {
  auto mesh = std::make_shared<Mesh>();
  const auto lines =
      base_mesh_log_lines({frame(0, {0}, {0}, mesh), frame(1'000'000, {0}, {0}, mesh)});
  EXPECT_EQ(lines.size(), 2 * (2 + kMaxEmptyFrameSlots));
  EXPECT_EQ(lines[lines.size() - 2], "IdxOutOrderCntVal = 1000000, NumSubmeshes = 1,");
}

}  // namespace
}  // namespace v3c::decoder
