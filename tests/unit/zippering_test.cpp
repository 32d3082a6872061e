// Zippering on hand-made submeshes: border vertices matched within the signalled distance (the
// squared distance rounded up, strictly below it) and moved to their mid-point; nothing moves
// with one submesh or when no pair is close enough. (s14 checks it against the reference
// decoder: stage_dumps_test, reconstruction_test.)
#include <gtest/gtest.h>

#include <vector>

#include "v3c/decoder/reconstruction/zippering.hpp"

namespace v3c::decoder {
namespace {

Mesh triangle(std::array<double, 3> a, std::array<double, 3> b, std::array<double, 3> c) {
  Mesh m;
  m.positions = {a, b, c};
  m.triangles = {{0, 1, 2}};
  return m;
}

Zippering frame_distance(uint32_t distance) {
  Zippering z;
  z.zp_persistence_flag = true;
  z.zp_instances_updated = 1;
  ZipperingInstance& n = z.instances.emplace_back();
  n.zp_method_type = 1;
  n.zp_max_match_distance = distance;
  return z;
}

TEST(Zippering, CloseBorderVerticesMeetHalfway) {
  std::vector<Mesh> meshes = {triangle({0, 0, 0}, {10, 0, 0}, {0, 10, 0}),
                              triangle({10, 1, 0}, {20, 0, 0}, {10, 11, 0})};
  const std::vector<Mesh> before = meshes;
  // (10, 0, 0) and (10, 1, 0) are 1 apart (squared); the next closest pair is 100 apart.
  ASSERT_TRUE(zipper(frame_distance(2), false, meshes).ok());
  EXPECT_EQ(meshes[0].positions[1], (std::array<double, 3>{10, 0.5, 0}));
  EXPECT_EQ(meshes[1].positions[0], (std::array<double, 3>{10, 0.5, 0}));
  for (size_t v : {0u, 2u}) EXPECT_EQ(meshes[0].positions[v], before[0].positions[v]);
  for (size_t v : {1u, 2u}) EXPECT_EQ(meshes[1].positions[v], before[1].positions[v]);
  EXPECT_EQ(meshes[0].triangles, before[0].triangles);

  // Strictly below the distance: 1 does not match within 1.
  std::vector<Mesh> strict = before;
  ASSERT_TRUE(zipper(frame_distance(1), false, strict).ok());
  EXPECT_EQ(strict[0].positions, before[0].positions);
  EXPECT_EQ(strict[1].positions, before[1].positions);

  // One submesh: nothing to zip.
  std::vector<Mesh> one = {before[0]};
  ASSERT_TRUE(zipper(frame_distance(1000), false, one).ok());
  EXPECT_EQ(one[0].positions, before[0].positions);
}

TEST(Zippering, CracksAreNotAppliedYet) {
  Zippering z = frame_distance(2);
  z.instances[0].zp_method_type = 3;
  std::vector<Mesh> meshes = {triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}),
                              triangle({1, 0, 0}, {2, 0, 0}, {1, 1, 0})};
  const Status st = zipper(z, false, meshes);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("method type 3"), std::string::npos) << st.error().message;
  EXPECT_FALSE(zippering_missing_tool(z, false).empty());
}

}  // namespace
}  // namespace v3c::decoder
