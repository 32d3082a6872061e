#include "v3c/decoder/reconstruction/lifting.hpp"

#include <cmath>
#include <string>

#include "../failure.hpp"
#include "vec3.hpp"

namespace v3c::decoder {
namespace {

using Row = std::array<double, 3>;

double at_or_zero(const std::vector<double>& v, size_t i) { return i < v.size() ? v[i] : 0.0; }

// The directional weight of a reconstructed value: by how far its first component lies from the
// patch's mean, in standard deviations.
double directional_weight(const Row& r, const LiftingParameters& l) {
  const double z = std::abs(r[0] - l.mean);
  return z < l.std_deviation       ? l.directional_scale[0]
         : z < 2 * l.std_deviation ? l.directional_scale[1]
                                   : l.directional_scale[2];
}

}  // namespace

Status inverse_lifting(std::vector<Row>& s, const SubdividedMesh& mesh,
                       const LiftingParameters& lifting, LiftingFlags flags) {
  const auto& levels = mesh.levels;
  if (levels.empty()) return {};
  if (s.size() < levels.back().points || mesh.parents.size() < levels.back().points)
    return failure(stage::lifting, "fewer displacements than subdivided vertices");
  const size_t base = levels[0].points;
  if (mesh.base_valences.size() < base)
    return failure(stage::lifting, "the base mesh has no valences");
  // The weight of a parent that is not a base vertex: the model's float constant.
  const double non_base_weight = double(1.0f / 6.0f);
  for (size_t it = 0; it + 1 < levels.size(); ++it) {
    const size_t begin = levels[it].points, end = levels[it + 1].points;
    const double uw = at_or_zero(lifting.update_weight, it);
    const double pw = at_or_zero(lifting.prediction_weight, it);
    if (flags.offsets) {
      const double offset = at_or_zero(lifting.offset, it);  // none sent: 0
      for (size_t v = begin; v < end; ++v) s[v][0] = s[v][0] + offset;
    }
    auto parents = [&](size_t v) {
      // The larger parent first, as the model unpacks its edges.
      return std::array<size_t, 2>{size_t(mesh.parents[v][1]), size_t(mesh.parents[v][0])};
    };
    if (!lifting.skip_update) {
      for (size_t v = begin; v < end; ++v) {
        const auto [v1, v2] = parents(v);
        double a1 = uw, a2 = uw;
        if (lifting.valence_update_weight) {
          const double w1 = v1 < base ? 1.0 / double(mesh.base_valences[v1]) : non_base_weight;
          const double w2 = v2 < base ? 1.0 / double(mesh.base_valences[v2]) : non_base_weight;
          a1 = uw * w1;
          a2 = uw * w2;
        }
        Row d1{}, d2{};
        for (size_t k = 0; k < 3; ++k) {
          d1[k] = a1 * s[v][k];
          d2[k] = a2 * s[v][k];
        }
        for (size_t k = 0; k < 3; ++k) s[v1][k] = s[v1][k] - d1[k];
        for (size_t k = 0; k < 3; ++k) s[v2][k] = s[v2][k] - d2[k];
        if (!flags.directional) continue;
        Row r{};
        for (size_t k = 0; k < 3; ++k) r[k] = s[v][k] + pw * (s[v1][k] + s[v2][k]);
        const double w = directional_weight(r, lifting);
        const double wn = w * w - 1.0;  // the model's pow(w, 2), which GCC makes w * w
        const bool first = !(dot(r, s[v1]) > dot(r, s[v2]));  // the parent of the smaller dot
        const size_t t = first ? v1 : v2;
        const Row& d = first ? d1 : d2;
        for (size_t k = 0; k < 3; ++k) s[t][k] = s[t][k] - wn * d[k];
      }
    }
    for (size_t v = begin; v < end; ++v) {
      const auto [v1, v2] = parents(v);
      for (size_t k = 0; k < 3; ++k) s[v][k] = s[v][k] + pw * (s[v1][k] + s[v2][k]);
      if (!flags.directional) continue;
      const Row& r = s[v];
      const double wn = directional_weight(r, lifting) - 1.0;
      // The parents are final for this level: pw * s[t] is the prediction's share of parent t.
      const size_t t = !(dot(r, s[v1]) > dot(r, s[v2])) ? v1 : v2;
      for (size_t k = 0; k < 3; ++k) s[v][k] = s[v][k] + wn * (pw * s[t][k]);
    }
  }
  return {};
}

}  // namespace v3c::decoder
