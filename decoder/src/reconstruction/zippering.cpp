#include "v3c/decoder/reconstruction/zippering.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "../failure.hpp"
#include "vec3.hpp"

namespace v3c::decoder {
namespace {

// The model's distance: the squared distance, summed left to right, rounded up.
double distance(const Vec3& a, const Vec3& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::ceil((dx * dx + dy * dy) + dz * dz);
}

// The vertices of a mesh on an edge that exactly one triangle has, in increasing index.
std::vector<int32_t> border_vertices(const Mesh& m) {
  std::map<std::pair<int32_t, int32_t>, uint32_t> triangles_of_edge;
  for (const auto& t : m.triangles) {
    std::array<std::pair<int32_t, int32_t>, 3> edges;
    size_t n = 0;
    for (size_t k = 0; k < 3; ++k) {
      const int32_t a = t[k], b = t[(k + 1) % 3];
      if (a == b) continue;
      const std::pair<int32_t, int32_t> e{std::min(a, b), std::max(a, b)};
      if (std::find(edges.begin(), edges.begin() + std::ptrdiff_t(n), e) ==
          edges.begin() + std::ptrdiff_t(n))
        edges[n++] = e;
    }
    for (size_t k = 0; k < n; ++k) ++triangles_of_edge[edges[k]];
  }
  std::vector<uint8_t> border(m.positions.size(), 0);
  for (const auto& [e, count] : triangles_of_edge)
    if (count == 1)
      for (int32_t v : {e.first, e.second})
        if (v >= 0 && size_t(v) < border.size()) border[size_t(v)] = 1;
  std::vector<int32_t> out;
  for (size_t v = 0; v < border.size(); ++v)
    if (border[v]) out.push_back(int32_t(v));
  return out;
}

// A border point: its submesh and its rank among the submesh's border vertices.
struct Match {
  uint32_t submesh = 0;
  uint32_t point = 0;
};

// What one instance of the message asks for.
struct Instance {
  const ZipperingInstance* sei = nullptr;
  int code = 0;  // the model's: 1 frame distance, 2 per submesh, 3 per border point, 4 per pair,
                 // 5 signalled matches, 6 cracks; 0 nothing
};

Instance instance_in_force(const Zippering& z) {
  Instance in;
  for (const ZipperingInstance& n : z.instances) {
    if (n.zp_instance_cancel_flag) continue;
    if (n.zp_method_type == 1) {
      bool per_point = false;
      for (const ZipperingSubmesh& m : n.submeshes)
        per_point = per_point || m.zp_send_distance_per_border_point;
      in = {&n, n.zp_max_match_distance != 0 && n.zp_send_distance_per_submesh ? (per_point ? 3 : 2)
                : n.zp_max_match_distance != 0 && n.zp_send_distance_per_submesh_pair ? 4
                                                                                      : 1};
    } else if (n.zp_method_type == 2) {
      in = {&n, 5};
    } else if (n.zp_method_type == 3) {
      in = {&n, 6};
    }
  }
  return in;
}

}  // namespace

std::string zippering_missing_tool(const Zippering& sei, bool persisted) {
  const Instance in = instance_in_force(sei);
  if (in.code == 6) return "zippering by cracks (method type 3) is not applied yet";
  if (in.code == 5 && !persisted && in.sei->zp_method_for_unmatched_lods != 0)
    return "zippering of unmatched levels of detail is not applied yet";
  return {};
}

Status zipper(const Zippering& sei, bool persisted, std::vector<Mesh>& submeshes) {
  const auto count = static_cast<uint32_t>(submeshes.size());
  if (count < 2) return {};
  const Instance in = instance_in_force(sei);
  if (in.code == 0) return {};
  if (const std::string missing = zippering_missing_tool(sei, persisted); !missing.empty())
    return failure(stage::zippering, missing);
  const ZipperingInstance& n = *in.sei;

  // The border points, submesh 0's first: their vertices and positions before any is moved.
  std::vector<std::vector<int32_t>> borders(count);
  std::vector<Vec3> points;
  std::vector<Match> of_point;
  std::vector<size_t> first(count + 1, 0);
  for (uint32_t s = 0; s < count; ++s) {
    borders[s] = border_vertices(submeshes[s]);
    first[s] = points.size();
    for (size_t b = 0; b < borders[s].size(); ++b) {
      points.push_back(submeshes[s].positions[size_t(borders[s][b])]);
      of_point.push_back({s, uint32_t(b)});
    }
  }
  first[count] = points.size();
  if (double(points.size()) * double(points.size()) > double(kMaxZipperingPairs))
    return failure(stage::zippering,
                   fmt::format("{} border points are more than it matches", points.size()));

  // matches[s][b]: the point a border point is fused with ({count, 0}: none).
  std::vector<std::vector<Match>> matches(count);
  for (uint32_t s = 0; s < count; ++s) matches[s].assign(borders[s].size(), {count, 0});
  auto submesh_at = [&](uint32_t s) -> const ZipperingSubmesh* {
    return s < n.submeshes.size() ? &n.submeshes[s] : nullptr;
  };
  if (in.code <= 4) {
    // The distance a point matches within (strictly).
    auto threshold = [&](uint32_t s, uint32_t b) -> double {
      const ZipperingSubmesh* m = submesh_at(s);
      if (in.code == 1) return double(n.zp_max_match_distance);
      if (in.code == 2) return m ? double(m->zp_max_match_distance_per_submesh) : 0.0;
      // Per border point: 0 (no match) where a point or a submesh has no distance of its own.
      if (!m || !m->zp_send_distance_per_border_point ||
          b >= m->zp_distance_per_border_point.size())
        return 0.0;
      return double(m->zp_distance_per_border_point[b]);
    };
    // The pair distance of submeshes s and t, as the model indexes it.
    auto pair_distance = [&](uint32_t s, uint32_t t) -> double {
      const uint32_t lo = std::min(s, t), hi = std::max(s, t);
      const ZipperingSubmesh* m = submesh_at(lo);
      const size_t k = n.zp_linear_segmentation_flag ? 0 : hi - lo - 1;
      return m && k < m->zp_max_match_distance_per_submesh_pair.size()
                 ? double(m->zp_max_match_distance_per_submesh_pair[k])
                 : 0.0;
    };
    std::vector<uint8_t> matched(points.size(), 0);
    for (size_t i = 0; i < points.size(); ++i) {
      if (matched[i]) continue;  // a partner took it
      const auto [s, b] = of_point[i];
      Match& m = matches[s][b];
      m = {count, 0};
      size_t partner = points.size();
      // Every other submesh's points are candidates, matched ones too; the first nearest wins.
      auto scan = [&](uint32_t t, double& best) {
        for (size_t j = first[t]; j < first[t + 1]; ++j) {
          const double d = distance(points[i], points[j]);
          if (d < best) {
            best = d;
            m = of_point[j];
            partner = j;
          }
        }
      };
      if (in.code != 4) {
        double best = threshold(s, b);
        for (uint32_t t = 0; t < count; ++t)
          if (t != s) scan(t, best);
      } else {
        // As the model: the best over the submeshes kept only where it is not 0, the match not
        // reset from one submesh to the next.
        double best_of_all = distance(points.front(), points.back());
        Match kept{count, 0};
        size_t kept_partner = points.size();
        for (uint32_t t = 0; t < count; ++t) {
          if (n.zp_linear_segmentation_flag ? (s > t ? s - t : t - s) != 1 : t == s) continue;
          double best = pair_distance(s, t);
          scan(t, best);
          if (best < best_of_all && best != 0) {
            best_of_all = best;
            kept = m;
            kept_partner = partner;
          }
        }
        m = kept;
        partner = kept.submesh == count ? points.size() : kept_partner;
      }
      if (m.submesh == count) continue;
      matched[i] = 1;
      if (partner < points.size() && !matched[partner]) {
        matches[m.submesh][m.point] = {s, b};
        matched[partner] = 1;
      }
    }
  } else {
    // Signalled: a point matched from an earlier submesh keeps (0, 0), as in the model.
    for (uint32_t s = 0; s < count; ++s) {
      const ZipperingSubmesh* m = submesh_at(s);
      if (!m) continue;
      matches[s].assign(m->border_points.size(), {0, 0});
      for (size_t b = 0; b < m->border_points.size(); ++b)
        matches[s][b] = {m->border_points[b].zp_border_point_match_submesh_index,
                         m->border_points[b].zp_border_point_match_border_index};
    }
    // The model's "no match" is the message's submesh count.
    const uint32_t none = n.zp_number_of_submeshes_minus1 + 1u;
    for (auto& list : matches)
      for (Match& m : list)
        if (m.submesh == none) m.submesh = count;
  }

  // Fusing, submesh by submesh: a pair to its mid-point, a point whose partner was fused before
  // to the partner's position.
  std::vector<std::vector<uint8_t>> fused(count);
  for (uint32_t s = 0; s < count; ++s) fused[s].assign(borders[s].size(), 0);
  for (uint32_t s = 0; s < count; ++s)
    for (size_t b = 0; b < matches[s].size(); ++b) {
      if (b >= borders[s].size() || fused[s][b]) continue;
      const Match m = matches[s][b];
      if (m.submesh >= count) continue;
      if (m.point >= borders[m.submesh].size())
        return failure(stage::zippering,
                       fmt::format("submesh {} has no border point {}", m.submesh, m.point));
      Vec3& p = submeshes[s].positions[size_t(borders[s][b])];
      Vec3& q = submeshes[m.submesh].positions[size_t(borders[m.submesh][m.point])];
      if (fused[m.submesh][m.point]) {
        p = q;
        continue;
      }
      fused[s][b] = fused[m.submesh][m.point] = 1;
      const Vec3 mid = {(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2};
      p = mid;
      q = mid;
    }
  return {};
}

}  // namespace v3c::decoder
