#include "v3c/decoder/reconstruction/subdivision.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "../failure.hpp"
#include "vec3.hpp"

namespace v3c::decoder {
namespace {

template <size_t D>
using Vec = std::array<double, D>;
using Triangle = std::array<int32_t, 3>;
using Edge = std::array<int32_t, 2>;  // smaller end first

template <size_t D>
Vec<D> operator+(const Vec<D>& a, const Vec<D>& b) {
  Vec<D> r;
  for (size_t k = 0; k < D; ++k) r[k] = a[k] + b[k];
  return r;
}
template <size_t D>
Vec<D> operator-(const Vec<D>& a, const Vec<D>& b) {
  Vec<D> r;
  for (size_t k = 0; k < D; ++k) r[k] = a[k] - b[k];
  return r;
}
template <size_t D>
Vec<D> operator*(const Vec<D>& a, double s) {
  Vec<D> r;
  for (size_t k = 0; k < D; ++k) r[k] = a[k] * s;
  return r;
}
Vec<3> cross(const Vec<3>& a, const Vec<3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// As the model: a multiply by the reciprocal of the norm; a zero vector stays zero.
Vec<3> normalized(Vec<3> v) {
  const double n2 = dot(v, v);
  if (n2 != 0) v = v * (1.0 / std::sqrt(n2));
  return v;
}

uint64_t key(int32_t a, int32_t b) {
  return (uint64_t(uint32_t(std::min(a, b))) << 32) | uint32_t(std::max(a, b));
}

// The squared distance of two points on the 16-bit grid: each coordinate scaled by 2^shift and
// truncated to an integer (as the model, which converts to int32), then summed left to right.
int64_t grid_distance_square(const Vec<3>& a, const Vec<3>& b, int32_t shift) {
  auto grid = [&](double x) {
    const double scaled = shift < 0 ? x / double(1 << -shift) : x * double(1 << shift);
    return static_cast<int64_t>(std::clamp(scaled, -2147483648.0, 2147483647.0));
  };
  int64_t d2 = 0;
  for (size_t k = 0; k < 3; ++k) {
    const int64_t d = grid(a[k]) - grid(b[k]);
    d2 += d * d;
  }
  return d2;
}

// The edge-length test of the adaptive variant: an edge is split when its length on the 16-bit
// grid is at least twice the threshold (every edge with threshold 0).
struct LengthTest {
  int64_t threshold = 0;
  int32_t shift = 0;
  bool splits(const Vec<3>& a, const Vec<3>& b) const {
    return threshold == 0 || grid_distance_square(a, b, shift) >= 4 * threshold * threshold;
  }
};

// The model's Loop weights of an interior vertex by its neighbour count (1 to 20; 0 beyond).
constexpr std::array<double, 20> kLoopBeta = {
    0.0000000000000000000, 0.1875000000000000000, 0.1875000000000000000, 0.1210937500000000000,
    0.0840932189257828921, 0.0625000000000000000, 0.0490249201910889013, 0.0400678098159402973,
    0.0337850179292333436, 0.0291777532480480203, 0.0256734766761676954, 0.0229266863992014756,
    0.0207192286042057368, 0.0189078057828722147, 0.0173949930162198702, 0.0161125312963783796,
    0.0150113193131492777, 0.0140552080419541169, 0.0132170329611838808, 0.0124760061060220778};

// The triangles of each vertex, in increasing triangle index (a degenerate triangle once).
std::vector<std::vector<int32_t>> vertex_triangles(const std::vector<Triangle>& triangles,
                                                   size_t vertices) {
  std::vector<std::vector<int32_t>> out(vertices);
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int32_t v : triangles[t]) {
      auto& list = out[size_t(v)];
      if (list.empty() || list.back() != int32_t(t)) list.push_back(int32_t(t));
    }
  return out;
}

// The neighbours of v in order of first occurrence over its triangles and their corners.
void neighbours_of(int32_t v, const std::vector<Triangle>& triangles,
                   const std::vector<std::vector<int32_t>>& of_vertex, std::vector<int32_t>& out) {
  out.clear();
  for (int32_t t : of_vertex[size_t(v)])
    for (int32_t x : triangles[size_t(t)])
      if (x != v && std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
}

// The triangles of a, in its order, that also have b.
void edge_triangles(int32_t a, int32_t b, const std::vector<Triangle>& triangles,
                    const std::vector<std::vector<int32_t>>& of_vertex, std::vector<int32_t>& out) {
  out.clear();
  for (int32_t t : of_vertex[size_t(a)]) {
    const Triangle& tri = triangles[size_t(t)];
    if (tri[0] == b || tri[1] == b || tri[2] == b) out.push_back(t);
  }
}

// One mesh (positions or texture coordinates) through the iterations.
template <size_t D>
class Subdivider {
 public:
  Subdivider(std::vector<Vec<D>>& points, std::vector<Triangle>& triangles,
             std::vector<Edge>& parents)
      : points_(points), triangles_(triangles), parents_(parents) {}

  std::vector<uint32_t> valences;  // of the base vertices

  // The edge-length adaptive variant: `threshold` > 0. Positions keep, per iteration, their
  // reference geometry (the base positions and pure mid-points, not moved by the method) and
  // triangles as the iteration starts in `levels`; the texture coordinates take them from there,
  // with the subdivided positions.
  struct Adaptive {
    int64_t threshold = 0;
    int32_t shift = 0;
    std::vector<std::vector<Vec<3>>>* reference = nullptr;  // by iteration
    std::vector<std::vector<Triangle>>* triangles = nullptr;
    const std::vector<Vec<3>>* positions = nullptr;  // texture coordinates: the subdivided ones
  };
  Adaptive adaptive;

  Status run(std::span<const uint32_t> methods, std::vector<Vec<3>>* normals,
             std::vector<size_t>& point_counts, std::vector<size_t>& triangle_counts) {
    const size_t base = points_.size();
    for (const Triangle& t : triangles_)
      for (int32_t v : t)
        if (v < 0 || size_t(v) >= base)
          return failure(stage::subdivision, "a triangle names no vertex");
    parents_.assign(base, {-1, -1});
    const bool adapt = adaptive.threshold > 0;
    const size_t count = methods.size();
    if (!adapt) first_edges({});
    if constexpr (D == 3)
      if (adapt) reference_ = points_;
    point_counts = {points_.size()};
    triangle_counts = {triangles_.size()};
    for (size_t it = 0; it < methods.size(); ++it) {
      const uint32_t method = methods[it] <= SUBDIVISION_PYTHAGOREAN ? methods[it] : 0;
      // As the model: the length test decides the edges of the last iteration only (it is made
      // in the one before), every earlier edge is split.
      const LengthTest test{it + 2 < count ? 0 : adaptive.threshold, adaptive.shift};
      if (adapt) {
        level_ = it;
        if constexpr (D == 3) {
          adaptive.reference->push_back(reference_);
          adaptive.triangles->push_back(triangles_);
        } else {
          TRY(map_to_positions(it));
        }
        if (it == 0) {
          parents_.resize(points_.size(), {-1, -1});
          first_edges({count > 1 ? 0 : test.threshold, test.shift});
        }
      }
      const size_t p = points_.size();
      points_.resize(p + edges_.size());
      parents_.insert(parents_.end(), edges_.begin(), edges_.end());
      if constexpr (D == 3) {
        if (method == SUBDIVISION_LOOP) {
          loop(p);
        } else if (method == SUBDIVISION_NORMAL) {
          normal_based(p, it, *normals);
        } else if (method == SUBDIVISION_PYTHAGOREAN) {
          pythagorean(p);
        } else {
          mid_point(p);
        }
      } else {
        if (method == SUBDIVISION_LOOP) {
          loop(p);
        } else {
          mid_point(p);
        }
      }
      if (adapt) {
        TRY(adaptive_split(p, it + 1 < methods.size(), test));
      } else {
        TRY(split(p, it + 1 < methods.size()));
      }
      point_counts.push_back(points_.size());
      triangle_counts.push_back(triangles_.size());
    }
    return {};
  }

 private:
  // The edges of the base mesh, numbered from its vertex count: by vertex, then its neighbours
  // of a larger index in order of first occurrence (those the length test splits).
  void first_edges(const LengthTest& test) {
    const auto of_vertex = vertex_triangles(triangles_, points_.size());
    std::vector<int32_t> around;
    edges_.clear();
    valences.assign(points_.size(), 0);
    for (size_t v = 0; v < points_.size(); ++v) {
      neighbours_of(int32_t(v), triangles_, of_vertex, around);
      if (test.threshold > 0)
        std::erase_if(around, [&](int32_t x) {
          return !test.splits(reference_point(int32_t(v), 0), reference_point(x, 0));
        });
      valences[v] = uint32_t(around.size());
      for (int32_t x : around)
        if (x > int32_t(v)) edges_.push_back({int32_t(v), x});
    }
    index_edges(points_.size());
  }

  // Of the adaptive variant: a vertex's reference point in iteration level_, `p` the level's
  // first new vertex (0: every vertex is old). An old vertex's is its reference geometry (a
  // texture coordinate's: its position's), a new one's the mid-point of its edge's.
  Vec<3> reference_point(int32_t v, size_t p) const {
    if (p == 0 || size_t(v) < p) {
      if constexpr (D == 3) {
        return reference_[size_t(v)];
      } else {
        return (*adaptive.reference)[level_][size_t(position_of_[size_t(v)])];
      }
    }
    const Edge& e = edges_[size_t(v) - p];
    return (reference_point(e[0], p) + reference_point(e[1], p)) * 0.5;
  }

  // Each texture coordinate's position in iteration `it`: the position at the same corner of the
  // same triangle. In the first iteration a texture coordinate used at two corners whose
  // positions differ is duplicated for the later corner (as the model).
  Status map_to_positions(size_t it) {
    const std::vector<Triangle>& by_position = (*adaptive.triangles)[it];
    if (by_position.size() != triangles_.size())
      return failure(stage::subdivision,
                     "the texture-coordinate triangles are not the position triangles");
    const std::vector<Vec<3>>& positions = *adaptive.positions;
    position_of_.assign(points_.size(), -1);
    for (size_t t = 0; t < triangles_.size(); ++t)
      for (size_t i = 0; i < 3; ++i) {
        const int32_t uv = triangles_[t][i], position = by_position[t][i];
        if (position < 0 || size_t(position) >= (*adaptive.reference)[it].size() ||
            size_t(position) >= positions.size())
          return failure(stage::subdivision, "a triangle names no vertex");
        int32_t& mapped = position_of_[size_t(uv)];
        if (it > 0 || mapped == -1) {
          mapped = position;
        } else if (positions[size_t(mapped)] != positions[size_t(position)]) {
          triangles_[t][i] = int32_t(points_.size());
          points_.push_back(points_[size_t(uv)]);
          position_of_.push_back(position);
        }
      }
    return {};
  }

  void index_edges(size_t first) {
    vertex_of_edge_.clear();
    vertex_of_edge_.reserve(edges_.size());
    for (size_t i = 0; i < edges_.size(); ++i)
      vertex_of_edge_.emplace(key(edges_[i][0], edges_[i][1]), int32_t(first + i));
  }

  void mid_point(size_t p) {
    for (size_t v = p; v < points_.size(); ++v) {
      const auto [a, b] = edges_[v - p];
      points_[v] = (points_[size_t(a)] + points_[size_t(b)]) * 0.5;
    }
  }

  // New vertices from the old positions, then every old vertex moved, from a copy.
  void loop(size_t p) {
    const auto of_vertex = vertex_triangles(triangles_, p);
    std::vector<int32_t> adjacent;
    for (size_t v = p; v < points_.size(); ++v) {
      const auto [a, b] = edges_[v - p];
      edge_triangles(a, b, triangles_, of_vertex, adjacent);
      int32_t c = -1, d = -1;
      if (adjacent.size() == 2) {
        // The two triangles scanned corner by corner together, as the model scans them.
        const Triangle& t0 = triangles_[size_t(adjacent[0])];
        const Triangle& t1 = triangles_[size_t(adjacent[1])];
        for (size_t k = 0; k < 3; ++k) {
          if (t0[k] != a && t0[k] != b) c = t0[k];
          if (t1[k] != a && t1[k] != b && t1[k] != c) d = t1[k];
        }
      }
      const auto& pa = points_[size_t(a)];
      const auto& pb = points_[size_t(b)];
      if (c >= 0 && d >= 0) {
        points_[v] =
            ((pa * 0.375 + pb * 0.375) + points_[size_t(c)] * 0.125) + points_[size_t(d)] * 0.125;
      } else {
        points_[v] = pa * 0.5 + pb * 0.5;
      }
    }
    const std::vector<Vec<D>> old(points_.begin(), points_.begin() + std::ptrdiff_t(p));
    std::vector<int32_t> around, boundary;
    for (size_t v = 0; v < p; ++v) {
      neighbours_of(int32_t(v), triangles_, of_vertex, around);
      const size_t n = around.size();
      if (n < 2) continue;
      boundary.clear();
      for (int32_t x : around) {
        edge_triangles(int32_t(v), x, triangles_, of_vertex, adjacent);
        if (adjacent.size() == 1) boundary.push_back(x);
      }
      if (boundary.size() == 2) {
        points_[v] =
            (old[v] * 0.75 + old[size_t(boundary[0])] * 0.125) + old[size_t(boundary[1])] * 0.125;
        continue;
      }
      if (n > kLoopBeta.size()) continue;  // beta 0: unchanged
      const double beta = kLoopBeta[n - 1];
      Vec<D> q = old[v] * (1.0 - double(n) * beta);
      for (int32_t x : around) q = q + old[size_t(x)] * beta;
      points_[v] = q;
    }
  }

  void normal_based(size_t p, size_t it, std::vector<Vec<3>>& normals) {
    normals.assign(points_.size(), Vec<3>{0, 0, 0});
    for (const Triangle& t : triangles_) {
      const auto& p0 = points_[size_t(t[0])];
      const Vec<3> n = cross(points_[size_t(t[1])] - p0, points_[size_t(t[2])] - p0);
      for (int32_t v : t) normals[size_t(v)] = normals[size_t(v)] + n;
    }
    for (auto& n : normals) n = normalized(n);
    const bool move_old = it == 0;  // only the first iteration pulls the old vertices
    std::vector<double> offset(move_old ? p : 0, 0.0);
    std::vector<int> count(move_old ? p : 0, 0);
    const double weight = std::min(std::pow(2.0, double(it) - 4), 0.25);
    for (size_t v = p; v < points_.size(); ++v) {
      const auto [a, b] = edges_[v - p];
      const auto& pa = points_[size_t(a)];
      const auto& pb = points_[size_t(b)];
      const auto& na = normals[size_t(a)];
      const auto& nb = normals[size_t(b)];
      const double d0 = dot(pa - pb, na) * 0.5;
      const double d1 = dot(pb - pa, nb) * 0.5;
      const int aligned = dot(na, nb) > 0 ? 1 : 0;
      const Vec<3> nv = normalized((na + nb) * 0.5);
      const double s = dot(na * d0 + nb * d1, nv);
      const Vec<3> refine = (nv * s) * weight;
      points_[v] = (pa + pb) * 0.5 + refine * double(aligned);
      if (move_old) {
        offset[size_t(a)] += d0 * aligned;
        count[size_t(a)] += aligned;
        offset[size_t(b)] += d1 * aligned;
        count[size_t(b)] += aligned;
      }
    }
    if (!move_old) return;
    const double pull = std::pow(2.0, -5);
    for (size_t v = 0; v < p; ++v) {
      if (count[v] == 0) continue;
      points_[v] = points_[v] - (normals[v] * (offset[v] / count[v])) * pull;
    }
  }

  void pythagorean(size_t p) {
    const auto of_vertex = vertex_triangles(triangles_, p);
    std::vector<int32_t> adjacent;
    for (size_t v = p; v < points_.size(); ++v) {
      const auto [a, b] = edges_[v - p];
      const auto& pa = points_[size_t(a)];
      const auto& pb = points_[size_t(b)];
      Vec<D> q = (pa + pb) * 0.5;
      const bool same_signs = pa[0] * pb[0] > 0.0 && pa[1] * pb[1] > 0.0 && pa[2] * pb[2] > 0.0;
      if (same_signs) {
        edge_triangles(a, b, triangles_, of_vertex, adjacent);
        if (adjacent.size() == 2) {
          auto face_normal = [&](int32_t t) {
            const Triangle& tri = triangles_[size_t(t)];
            const auto& p0 = points_[size_t(tri[0])];
            return normalized(cross(points_[size_t(tri[1])] - p0, points_[size_t(tri[2])] - p0));
          };
          const double agreement =
              std::abs(dot(face_normal(adjacent[0]), face_normal(adjacent[1])));
          for (size_t k = 0; k < 3; ++k) {
            if (agreement < 0.4) {
              q[k] = 2.0 / (1.0 / pa[k] + 1.0 / pb[k]);  // harmonic mean
            } else if (agreement < 0.99) {
              q[k] = std::sqrt(pa[k] * pb[k]);  // geometric mean
              if (pa[k] < 0.0 && pb[k] < 0.0) q[k] = -1.0 * q[k];
            }
          }
        }
      }
      points_[v] = q;
    }
  }

  // Each triangle becomes its centre triangle, in place, and its three corner triangles follow
  // all the centres; then, unless this was the last iteration, the next level's edges are
  // numbered: each edge's two halves, then the three inner edges of each centre triangle.
  Status split(size_t p, bool another) {
    const size_t count = triangles_.size();
    triangles_.resize(4 * count);
    for (size_t t = 0; t < count; ++t) {
      const auto [x, y, z] = triangles_[t];
      std::array<int32_t, 3> m{};
      const std::array<std::array<int32_t, 2>, 3> sides = {{{x, y}, {y, z}, {z, x}}};
      for (size_t k = 0; k < 3; ++k) {
        const auto it = vertex_of_edge_.find(key(sides[k][0], sides[k][1]));
        if (it == vertex_of_edge_.end())
          return failure(stage::subdivision, "a triangle has a degenerate side");
        m[k] = it->second;
      }
      triangles_[t] = {m[0], m[1], m[2]};
      triangles_[count + 3 * t] = {x, m[0], m[2]};
      triangles_[count + 3 * t + 1] = {m[0], y, m[1]};
      triangles_[count + 3 * t + 2] = {m[2], m[1], z};
    }
    if (!another) return {};
    std::vector<Edge> next;
    next.reserve(2 * edges_.size() + 3 * count);
    for (size_t i = 0; i < edges_.size(); ++i) {
      const auto v = int32_t(p + i);
      next.push_back({edges_[i][0], v});
      next.push_back({edges_[i][1], v});
    }
    for (size_t t = 0; t < count; ++t)
      for (size_t k = 0; k < 3; ++k) {
        const int32_t a = triangles_[t][k], b = triangles_[t][(k + 1) % 3];
        next.push_back({std::min(a, b), std::max(a, b)});
      }
    edges_ = std::move(next);
    index_edges(points_.size());
    return {};
  }

  // The adaptive split: each triangle by the number of its sides that have a new vertex (none:
  // kept; one: halved; two: into three, the diagonal the shorter one on the grid; three: into
  // four), in place and the new triangles after all old ones; then, unless this was the last
  // iteration, the next level's edges numbered as split() numbers them, only those the length
  // test splits.
  Status adaptive_split(size_t p, bool another, const LengthTest& test) {
    if constexpr (D == 3) {
      reference_.resize(points_.size());
      for (size_t v = p; v < points_.size(); ++v)
        reference_[v] =
            (reference_[size_t(edges_[v - p][0])] + reference_[size_t(edges_[v - p][1])]) * 0.5;
    }
    const size_t count = triangles_.size();
    std::vector<uint8_t> pattern(count, 1);
    std::vector<Triangle> mids(count, {-1, -1, -1});
    size_t total = 0;
    for (size_t t = 0; t < count; ++t) {
      for (size_t k = 0; k < 3; ++k) {
        const auto it = vertex_of_edge_.find(key(triangles_[t][k], triangles_[t][(k + 1) % 3]));
        if (it == vertex_of_edge_.end()) continue;
        mids[t][k] = it->second;
        ++pattern[t];
      }
      total += pattern[t];
    }
    triangles_.resize(total);
    size_t next = count;
    for (size_t t = 0; t < count; ++t) {
      const Triangle tri = triangles_[t];
      const Triangle& m = mids[t];
      if (pattern[t] == 2) {
        for (size_t k = 0; k < 3; ++k) {
          if (m[k] < 0) continue;
          triangles_[t] = {m[k], tri[(k + 2) % 3], tri[k]};
          triangles_[next++] = {m[k], tri[(k + 1) % 3], tri[(k + 2) % 3]};
          break;
        }
      } else if (pattern[t] == 3) {
        for (size_t k = 0; k < 3; ++k) {
          if (m[k] < 0 || m[(k + 1) % 3] < 0) continue;
          const Vec<3> a = reference_point(tri[k], p), b = reference_point(tri[(k + 1) % 3], p),
                       c = reference_point(tri[(k + 2) % 3], p);
          const int64_t d0 = grid_distance_square((a + b) * 0.5, c, test.shift);
          const int64_t d1 = grid_distance_square((b + c) * 0.5, a, test.shift);
          if (d0 <= d1) {
            triangles_[t] = {tri[(k + 2) % 3], m[k], m[(k + 1) % 3]};
            triangles_[next++] = {tri[k], m[k], tri[(k + 2) % 3]};
          } else {
            triangles_[t] = {m[k], m[(k + 1) % 3], tri[k]};
            triangles_[next++] = {tri[k], m[(k + 1) % 3], tri[(k + 2) % 3]};
          }
          triangles_[next++] = {m[k], tri[(k + 1) % 3], m[(k + 1) % 3]};
          break;
        }
      } else if (pattern[t] == 4) {
        triangles_[t] = m;
        triangles_[next++] = {tri[0], m[0], m[2]};
        triangles_[next++] = {m[0], tri[1], m[1]};
        triangles_[next++] = {m[2], m[1], tri[2]};
      }
    }
    if (!another) return {};
    std::vector<Edge> edges;
    for (size_t i = 0; i < edges_.size(); ++i) {
      const auto v = int32_t(p + i);
      const Vec<3> mid = reference_point(v, p);
      for (int32_t end : edges_[i])
        if (test.splits(reference_point(end, p), mid)) edges.push_back({end, v});
    }
    for (size_t t = 0; t < count; ++t)
      for (size_t k = 0; k + 1 < pattern[t]; ++k) {
        const int32_t a = triangles_[t][k], b = triangles_[t][(k + 1) % 3];
        if (test.splits(reference_point(a, p), reference_point(b, p)))
          edges.push_back({std::min(a, b), std::max(a, b)});
      }
    edges_ = std::move(edges);
    index_edges(points_.size());
    return {};
  }

  std::vector<Vec<D>>& points_;
  std::vector<Triangle>& triangles_;
  std::vector<Edge>& parents_;
  // The adaptive variant's state: the iteration, the reference geometry of positions, the
  // position of each texture coordinate.
  size_t level_ = 0;
  std::vector<Vec<3>> reference_;
  std::vector<int32_t> position_of_;
  std::vector<Edge> edges_;  // of the level being made: new vertex p + i splits edges_[i]
  std::unordered_map<uint64_t, int32_t> vertex_of_edge_;
};

}  // namespace

Status subdivide(const Mesh& base, std::span<const uint32_t> methods, uint64_t max_bytes,
                 SubdividedMesh& out, const EdgeLengthLimit& edge_length) {
  out = SubdividedMesh{};
  // Triangles quadruple each iteration; a vertex, a triangle and their tables take some 100 bytes.
  const double triangles = double(base.triangles.size() + base.texcoord_triangles.size()) *
                           std::pow(4.0, double(methods.size()));
  if (triangles * 100 > double(max_bytes))
    return failure(stage::subdivision,
                   fmt::format("{} iterations of {} triangles need more than the {} bytes allowed",
                               methods.size(), base.triangles.size(), max_bytes));
  out.mesh = base;
  // Normals and generic values decoded with the base mesh do not go on into the reconstruction
  // (no stream here has them to check it against: docs/architecture.md).
  out.mesh.normals.clear();
  out.mesh.normal_triangles.clear();
  out.mesh.generic.clear();
  std::vector<size_t> points, tris, uvs, uv_tris;
  std::vector<std::vector<Vec<3>>> reference;
  std::vector<std::vector<Triangle>> reference_triangles;
  Subdivider<3> positions(out.mesh.positions, out.mesh.triangles, out.parents);
  positions.adaptive = {edge_length.min_edge_length, edge_length.shift, &reference,
                        &reference_triangles, nullptr};
  TRY(positions.run(methods, &out.normals, points, tris));
  out.base_valences = std::move(positions.valences);
  if (!out.mesh.texcoords.empty() && !out.mesh.texcoord_triangles.empty()) {
    Subdivider<2> texcoords(out.mesh.texcoords, out.mesh.texcoord_triangles, out.texcoord_parents);
    texcoords.adaptive = {edge_length.min_edge_length, edge_length.shift, &reference,
                          &reference_triangles, &out.mesh.positions};
    TRY(texcoords.run(methods, nullptr, uvs, uv_tris));
  }
  out.mesh.face_ids.clear();  // not carried over to the subdivided triangles yet
  for (size_t l = 0; l < points.size(); ++l)
    out.levels.push_back({points[l], tris[l], l < uvs.size() ? uvs[l] : out.mesh.texcoords.size(),
                          l < uv_tris.size() ? uv_tris[l] : out.mesh.texcoord_triangles.size()});
  return {};
}

}  // namespace v3c::decoder
