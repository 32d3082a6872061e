// A triangle mesh as the decoding processes hold it: positions, triangles, texture coordinates
// with their own triangles (indices into the texture coordinates, corner by corner), in doubles
// and int32 as the reference decoder holds them, so that its conformance hashes can be taken.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace v3c::decoder {

// A generic attribute of a decoded base mesh (MPEG Edgebreaker; not hashed): `components` values
// a position, or an index's where it has its own index table (`triangles`, one per triangle).
struct GenericAttribute {
  int components = 1;
  std::vector<double> values;  // [index * components + k]
  std::vector<std::array<int32_t, 3>> triangles;

  bool operator==(const GenericAttribute&) const = default;
};

struct Mesh {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<int32_t, 3>> triangles;  // into positions
  std::vector<std::array<double, 2>> texcoords;
  std::vector<std::array<int32_t, 3>> texcoord_triangles;  // into texcoords, one per triangle
  std::vector<int32_t> face_ids;  // a material id a triangle, where coded (not hashed)
  // Normals (not hashed), where made or decoded: a normal a position, or indexed by
  // normal_triangles where they have their own index (a decoded base mesh's).
  std::vector<std::array<double, 3>> normals;
  std::vector<std::array<int32_t, 3>> normal_triangles;
  std::vector<GenericAttribute> generic;  // a decoded base mesh's, in the order coded

  bool operator==(const Mesh&) const = default;
};

// The MD5 the reference decoder's conformance logs give a mesh (docs/hashes.md): positions as 3
// little-endian doubles a vertex, then the triangles as 3 int32, then the texture coordinates as
// 2 doubles, then their triangles as 3 int32; an empty array adds nothing.
std::string conformance_md5(const Mesh& mesh);

}  // namespace v3c::decoder
