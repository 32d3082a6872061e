#include "v3c/decoder/reconstruction/displacement_application.hpp"

#include <cmath>

#include "vec3.hpp"

namespace v3c::decoder {
namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// A multiply by the reciprocal of the norm, as the model normalises; a zero vector stays zero.
Vec3 normalized(Vec3 v) {
  const double n2 = dot(v, v);
  if (n2 != 0) {
    const double inverse = 1.0 / std::sqrt(n2);
    for (double& x : v) x *= inverse;
  }
  return v;
}

// Area-weighted vertex normals: each triangle's (p1 - p0) x (p2 - p0) added to its corners, in
// triangle order, then normalised.
std::vector<Vec3> area_normals(const Mesh& m) {
  std::vector<Vec3> n(m.positions.size(), Vec3{0, 0, 0});
  for (const auto& t : m.triangles) {
    const Vec3& p0 = m.positions[size_t(t[0])];
    const Vec3& p1 = m.positions[size_t(t[1])];
    const Vec3& p2 = m.positions[size_t(t[2])];
    const Vec3 f = cross({p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]},
                         {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]});
    for (int32_t v : t)
      for (size_t k = 0; k < 3; ++k) n[size_t(v)][k] = n[size_t(v)][k] + f[k];
  }
  for (Vec3& x : n) x = normalized(x);
  return n;
}

VertexFrame local_frame(const Vec3& n) {
  static constexpr std::array<Vec3, 3> kAxes = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<double, 3> d{}, ad{};
  for (size_t k = 0; k < 3; ++k) {
    d[k] = dot(n, kAxes[k]);  // the full dot product: its zeros' signs reach the tangent
    ad[k] = std::abs(d[k]);
  }
  const size_t k = ad[0] <= ad[1] && ad[0] <= ad[2] ? 0 : ad[1] <= ad[2] ? 1 : 2;
  Vec3 t{};
  for (size_t i = 0; i < 3; ++i) t[i] = kAxes[k][i] - d[k] * n[i];
  t = normalized(t);
  return {n, t, cross(n, t)};
}

}  // namespace

std::vector<VertexFrame> vertex_frames(const SubdividedMesh& mesh, const Mesh& base,
                                       bool interpolate) {
  const size_t n = mesh.mesh.positions.size();
  std::vector<Vec3> normals;
  if (!interpolate) {
    normals = area_normals(mesh.mesh);
  } else {
    // The base vertices' normals: the last normal-based iteration's where one ran (it computed
    // them over its own input mesh), the base mesh's otherwise.
    normals = mesh.normals.empty() ? area_normals(base) : mesh.normals;
    normals.resize(n, Vec3{0, 0, 0});
    for (size_t l = 0; l + 1 < mesh.levels.size(); ++l)
      for (size_t v = mesh.levels[l].points; v < mesh.levels[l + 1].points && v < n; ++v) {
        const Vec3& a = normals[size_t(mesh.parents[v][1])];
        const Vec3& b = normals[size_t(mesh.parents[v][0])];
        normals[v] =
            normalized({0.5 * a[0] + 0.5 * b[0], 0.5 * a[1] + 0.5 * b[1], 0.5 * a[2] + 0.5 * b[2]});
      }
  }
  std::vector<VertexFrame> frames;
  frames.reserve(n);
  for (size_t v = 0; v < n; ++v) frames.push_back(local_frame(normals[v]));
  return frames;
}

void apply_displacements(Mesh& mesh, const std::vector<std::array<double, 3>>& d,
                         const std::vector<VertexFrame>& frames, bool local, unsigned bit_depth) {
  const double top = double(uint64_t{1} << bit_depth);
  for (size_t v = 0; v < mesh.positions.size() && v < d.size() && v < frames.size(); ++v) {
    Vec3& p = mesh.positions[v];
    const VertexFrame& f = frames[v];
    for (size_t i = 0; i < 3; ++i) {
      const double s =
          local ? (d[v][0] * f.normal[i] + d[v][1] * f.tangent[i]) + d[v][2] * f.bitangent[i]
                : d[v][i];
      p[i] = p[i] + s;
      if (p[i] < 0.0) {
        p[i] = 0;
      } else if (p[i] >= top) {
        p[i] = top - 1;
      }
    }
  }
}

}  // namespace v3c::decoder
