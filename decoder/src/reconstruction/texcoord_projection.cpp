#include "v3c/decoder/reconstruction/texcoord_projection.hpp"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "../failure.hpp"

namespace v3c::decoder {
namespace {

using Uv = std::array<double, 2>;

// The projections whose u axis runs the other way.
bool flipped(uint32_t projection) {
  switch (projection) {
    case 0:
    case 4:
    case 5:
    case 6:
    case 9:
    case 11:
    case 12:
    case 14:
    case 15:
      return true;
    default:
      return false;
  }
}

// A position on the projection's axis pair (0 and 3: z, y; 1 and 4: z, x; 2 and 5: x, y).
Uv projected(const std::array<double, 3>& p, uint32_t projection) {
  switch (projection % 3) {
    case 0:
      return {p[2], p[1]};
    case 1:
      return {p[2], p[0]};
    default:
      return {p[0], p[1]};
  }
}

// What a sub-patch needs to convert a position.
struct Subpatch {
  const ProjectionSubpatch* info = nullptr;
  bool raw = false;
  double scale = 1;
  int64_t u1 = 0, v1 = 0, size_u = 0, size_v = 0;
  size_t next_raw = 0;  // the raw coordinates taken so far
};

Uv convert(const std::array<double, 3>& position, const Subpatch& s,
           const TexcoordProjectionFrame& f) {
  const ProjectionSubpatch& i = *s.info;
  const int64_t block = f.block_size;
  Uv uv = projected(position, i.projection_id);
  double u = uv[0], v = uv[1];
  v = v - double(s.v1);
  u = flipped(i.projection_id) ? double(s.u1) - u : u - double(s.u1);
  u = u * s.scale;
  v = v * s.scale;
  u = u + double(f.gutter);
  v = v + double(f.gutter);
  const double uu = u, vv = v;
  switch (i.orientation_id) {
    case 1:
      u = double(s.size_v * block) - vv;
      v = uu;
      break;
    case 2:
      u = double(s.size_u * block) - uu;
      v = double(s.size_v * block) - vv;
      break;
    case 3:
      u = vv;
      v = double(s.size_u * block) - uu;
      break;
    default:
      break;
  }
  u = u + double(int64_t(i.pos_x) * block);
  v = v + double(int64_t(i.pos_y) * block);
  // As the model: a division by the frame size.
  return {u / double(f.width), v / double(f.height)};
}

// Exact equality, a zero of either sign equal to the other, as the model's search compares.
uint64_t key_bits(double x) { return x == 0 ? 0 : std::bit_cast<uint64_t>(x); }
struct UvKey {
  uint64_t u, v;
  bool operator==(const UvKey&) const = default;
};
struct UvHash {
  size_t operator()(const UvKey& k) const { return std::hash<uint64_t>()(k.u * 31 + k.v); }
};

}  // namespace

Status project_texcoords(const TextureProjection& projection, const TexcoordProjectionFrame& f,
                         Mesh& mesh) {
  if (f.mapping == TexcoordProjectionFrame::Mapping::components)
    return failure(stage::texcoord_projection,
                   "sub-patches by connected components are not derived yet");
  if (f.width == 0 || f.height == 0)
    return failure(stage::texcoord_projection, "the projected frame has no size");
  const size_t count = projection.subpatches.size();
  std::vector<Subpatch> subpatches(count);
  // The sub-patch of each triangle.
  std::vector<size_t> of_triangle(mesh.triangles.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    int64_t id = 0;
    if (f.mapping == TexcoordProjectionFrame::Mapping::face_group) {
      if (t >= mesh.face_ids.size())
        return failure(stage::texcoord_projection, "the base mesh has no face group ids");
      id = mesh.face_ids[t];
    } else {
      if (t >= mesh.texcoord_triangles.size())
        return failure(stage::texcoord_projection, "the base mesh has no texture coordinates");
      const int32_t c = mesh.texcoord_triangles[t][0];
      if (c < 0 || size_t(c) >= mesh.texcoords.size())
        return failure(stage::texcoord_projection, "a texture coordinate is missing");
      id = static_cast<int64_t>(mesh.texcoords[size_t(c)][0]);
    }
    size_t k = 0;
    while (k < count && projection.subpatches[k].face_id != id) ++k;
    if (k == count)
      return failure(stage::texcoord_projection,
                     fmt::format("triangle {} (face {}) is in no sub-patch", t, id));
    of_triangle[t] = k;
  }
  for (const auto& tri : mesh.triangles)
    for (int32_t v : tri)
      if (v < 0 || size_t(v) >= mesh.positions.size())
        return failure(stage::texcoord_projection, "a triangle names no vertex");

  // Each sub-patch's scale, corner and size.
  for (size_t k = 0; k < count; ++k) {
    const ProjectionSubpatch& i = projection.subpatches[k];
    Subpatch& s = subpatches[k];
    s.info = &i;
    s.raw = i.projection_id == f.raw_projection_id;
    if (s.raw) continue;
    if (i.projection_id > 5)
      return failure(stage::texcoord_projection,
                     fmt::format("projection {} is not derived yet", i.projection_id));
    s.scale = projection.frame_scale;
    // As the model: one multiply a step, not a power.
    if (i.scale_present)
      for (uint64_t n = 0; n <= i.subpatch_scale; ++n) s.scale = s.scale * f.pack_scale;
    if (f.bbox_bias) {
      s.u1 = static_cast<int64_t>(i.bias_x);
      s.v1 = static_cast<int64_t>(i.bias_y);
      s.size_u = static_cast<int64_t>(i.size_x_minus1) + 1;
      s.size_v = static_cast<int64_t>(i.size_y_minus1) + 1;
      continue;
    }
    // The projected bounding box of its triangles' corners; as the model, the maximum starts
    // at the smallest positive double.
    Uv lo = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Uv hi = {std::numeric_limits<double>::min(), std::numeric_limits<double>::min()};
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (of_triangle[t] != k) continue;
      for (int32_t v : mesh.triangles[t]) {
        const Uv p = projected(mesh.positions[size_t(v)], i.projection_id);
        for (size_t a = 0; a < 2; ++a) {
          lo[a] = std::min(lo[a], p[a]);
          hi[a] = std::max(hi[a], p[a]);
        }
      }
    }
    s.u1 = static_cast<int64_t>(flipped(i.projection_id) ? std::ceil(hi[0]) : std::floor(lo[0]));
    s.v1 = static_cast<int64_t>(std::floor(lo[1]));
    const double gutters = double(uint32_t(2 * f.gutter));
    s.size_u = static_cast<int64_t>(
        std::ceil(((hi[0] * s.scale + gutters) - lo[0] * s.scale) / double(f.block_size)));
    s.size_v = static_cast<int64_t>(
        std::ceil(((hi[1] * s.scale + gutters) - lo[1] * s.scale) / double(f.block_size)));
  }

  // One coordinate a corner, the first equal one made before if any.
  std::vector<Uv> uvs;
  std::vector<std::array<int32_t, 3>> uv_triangles;
  std::unordered_map<UvKey, int32_t, UvHash> first;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    Subpatch& s = subpatches[of_triangle[t]];
    std::array<int32_t, 3> c{};
    for (size_t k = 0; k < 3; ++k) {
      if (s.raw) {
        const size_t r = s.next_raw++;
        if (r >= s.info->u.size() || r >= s.info->v.size())
          return failure(stage::texcoord_projection,
                         "a raw sub-patch has fewer coordinates than corners");
        c[k] = int32_t(uvs.size());
        uvs.push_back({double(s.info->u[r]), double(s.info->v[r])});
        continue;
      }
      const Uv uv = convert(mesh.positions[size_t(mesh.triangles[t][k])], s, f);
      const auto [it, added] =
          first.try_emplace(UvKey{key_bits(uv[0]), key_bits(uv[1])}, int32_t(uvs.size()));
      if (added) uvs.push_back(uv);
      c[k] = it->second;
    }
    // A triangle whose corners share a coordinate gets copies of it.
    auto copy = [&](int32_t of) {
      uvs.push_back(uvs[size_t(of)]);
      return int32_t(uvs.size() - 1);
    };
    if (c[0] == c[1] && c[0] == c[2]) {
      c[1] = copy(c[0]);
      c[2] = copy(c[0]);
    } else if (c[0] == c[1]) {
      c[1] = copy(c[0]);
    } else if (c[0] == c[2]) {
      c[2] = copy(c[0]);
    } else if (c[1] == c[2]) {
      c[2] = copy(c[1]);
    }
    uv_triangles.push_back(c);
  }
  mesh.texcoords = std::move(uvs);
  mesh.texcoord_triangles = std::move(uv_triangles);
  return {};
}

}  // namespace v3c::decoder
