#include "v3c/decoder/basemesh/motion_decoding.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <span>

#include "../entropy/arithmetic_decoder.hpp"
#include "../failure.hpp"
#include "../mesh/first_index.hpp"

namespace v3c::decoder {
namespace {

struct Contexts {
  Context duplicates = kContextStart, signalled = kContextStart, trailing_zeros = kContextStart,
          skip = kContextStart;
  std::array<Context, 2> mode{kContextStart, kContextStart};
  std::array<std::array<Context, 3>, 2> greater{};  // [0]: |r| > 0, [1]: |r| > 1, by component
  std::array<Context, 3> sign{kContextStart, kContextStart, kContextStart};
  std::array<Context, 2> remainder{kContextStart, kContextStart};
  Contexts() {
    for (auto& g : greater) g.fill(kContextStart);
  }
};

}  // namespace

MotionTables motion_tables(const Mesh& intra, unsigned max_neighbours, bool representatives) {
  MotionTables t;
  const size_t n = intra.positions.size();
  if (representatives) {
    t.representative = first_indices(std::span<const std::array<double, 3>>(intra.positions));
  } else {
    t.representative.resize(n);
    for (size_t v = 0; v < n; ++v) t.representative[v] = static_cast<int32_t>(v);
  }
  t.neighbours.assign(n, {});
  auto add = [&](int32_t vertex, int32_t neighbour) {
    if (vertex <= neighbour || size_t(vertex) >= n || max_neighbours == 0) return;
    auto& list = t.neighbours[size_t(vertex)];
    if (std::find(list.begin(), list.end(), neighbour) != list.end()) return;
    if (list.size() < max_neighbours) {
      list.push_back(neighbour);
    } else {
      list.back() = neighbour;
    }
  };
  for (const auto& tri : intra.triangles)
    for (const auto& [a, b] : {std::pair{tri[0], tri[1]}, {tri[0], tri[2]}, {tri[1], tri[2]}}) {
      add(a, b);
      add(b, a);
    }
  return t;
}

Status decode_motion(std::span<const uint8_t> payload, const Mesh& reference,
                     const MotionTables& tables, unsigned bit_depth, Mesh& out) {
  const size_t n = reference.positions.size();
  if (tables.representative.size() != n || tables.neighbours.size() != n)
    return failure(stage::motion, "the reference submesh has no motion tables of its size");
  if (payload.empty()) return failure(stage::motion, "the payload has no header");
  // The header byte: mch_max_num_mvp_cand_minus1 u(2), mch_log2_motion_group_size u(3), a one
  // bit, zero bits; then mcp_vertex_count in 7-bit chunks, low first, each byte's low bit set
  // where another follows.
  const unsigned max_mode = payload[0] >> 6;
  const uint64_t group = uint64_t{1} << ((payload[0] >> 3) & 7);
  size_t at = 1;
  uint64_t count = 0;
  for (unsigned shift = 0;; shift += 7) {
    if (at >= payload.size() || shift > 56)
      return failure(stage::motion, "mcp_vertex_count runs past the payload");
    const uint8_t b = payload[at++];
    count |= static_cast<uint64_t>(b >> 1) << shift;
    if (!(b & 1)) break;
  }
  if (count != n)
    return failure(stage::motion,
                   fmt::format("mcp_vertex_count {} is not the reference's {} vertices", count, n));
  ArithmeticDecoder ad;
  ad.start(payload.subspan(at));
  Contexts ctx;
  uint64_t duplicates = 0, trailing = 0;
  TRY(exp_golomb0(
      ad, [&](unsigned) { return ad.decode(ctx.duplicates); }, "motion", duplicates));
  if (duplicates > n) return failure(stage::motion, "more signalled flags than vertices");
  std::vector<uint8_t> flags(duplicates);
  for (auto& f : flags) f = static_cast<uint8_t>(ad.decode(ctx.signalled));
  TRY(exp_golomb0(
      ad, [&](unsigned) { return ad.decode(ctx.trailing_zeros); }, "motion", trailing));
  if (duplicates + trailing > n)
    return failure(stage::motion, "more signalled flags than vertices");
  const uint64_t not_signalled =
      uint64_t(std::count(flags.begin(), flags.end(), uint8_t{0})) + trailing;
  flags.resize(duplicates + trailing, 0);
  if (not_signalled >= count) return failure(stage::motion, "no vertex has its own motion vector");
  const uint64_t signalled = count - not_signalled;
  const uint64_t groups = (signalled - 1) / group + 1;
  const uint64_t last = signalled - group * (groups - 1);

  struct Group {
    bool skip = false;
    std::array<bool, 3> skip_component{};
    std::array<unsigned, 3> mode{};
    std::vector<std::array<int64_t, 3>> residuals;
  };
  std::vector<Group> g(groups);
  for (uint64_t i = 0; i < groups; ++i) {
    Group& gr = g[i];
    gr.skip = ad.decode(ctx.skip);
    if (!gr.skip) {
      for (size_t k = 0; k < 3; ++k) {
        if (k != 2 || !gr.skip_component[0] || !gr.skip_component[1])
          gr.skip_component[k] = ad.decode(ctx.skip);
        if (gr.skip_component[k]) continue;
        unsigned mode = 0;
        while (mode < max_mode && ad.decode(ctx.mode[mode == 0 ? 0 : 1])) ++mode;
        gr.mode[k] = mode;
      }
    }
    gr.residuals.assign(i + 1 == groups ? last : group, {0, 0, 0});
    if (gr.skip) continue;
    for (auto& r : gr.residuals)
      for (size_t k = 0; k < 3; ++k) {
        if (gr.skip_component[k] || !ad.decode(ctx.greater[0][k])) continue;
        const bool negative = ad.decode(ctx.sign[k]);
        int64_t a = 1;
        if (ad.decode(ctx.greater[1][k])) {
          uint64_t rest = 0;
          TRY(exp_golomb0(
              ad,
              [&](unsigned j) { return j < 2 ? ad.decode(ctx.remainder[j]) : ad.decode_bypass(); },
              "motion", rest));
          a += 1 + static_cast<int64_t>(rest);
        }
        r[k] = negative ? -a : a;
      }
  }

  // Which vertices have their own vector: all but the duplicates the flags say take their
  // representative's, flags read in vertex order.
  std::vector<uint8_t> own(n, 1);
  size_t d = 0;
  for (size_t v = 0; v < n && d < flags.size(); ++v)
    if (tables.representative[v] != static_cast<int32_t>(v)) own[v] = flags[d++] == 1;
  std::vector<std::array<int64_t, 3>> mv(n, {0, 0, 0});
  uint64_t coded = 0;
  for (size_t v = 0; v < n; ++v) {
    if (!own[v]) {
      mv[v] = mv[size_t(tables.representative[v])];
      continue;
    }
    // The flags may leave more vertices with their own vector than the groups code.
    if (coded >= signalled)
      return failure(stage::motion, "more vertices with a motion vector than coded");
    const uint64_t gi = coded / group, j = coded % group;
    ++coded;
    const Group& gr = g[gi];
    for (size_t k = 0; k < 3; ++k) {
      if (gr.skip || gr.skip_component[k]) continue;
      int64_t pred = 0;
      if (gr.mode[k] == 3) return failure(stage::motion, "prediction mode 3 has no definition");
      if (gr.mode[k] != 0) {
        const auto& nb = tables.neighbours[v];
        int64_t sum = 0;
        for (int32_t x : nb) sum += mv[size_t(x)][k];
        const auto m = static_cast<int64_t>(nb.size());
        if (m == 1) {
          pred = sum;
        } else if (m > 1) {
          const int64_t off = gr.mode[k] == 1 ? 0 : m >> 1;  // truncated, or rounded half away
          pred = sum > 0 ? (sum + off) / m : sum < 0 ? -((-sum + off) / m) : 0;
        }
      }
      mv[v][k] = pred + gr.residuals[j][k];
      if (mv[v][k] > INT32_MAX || mv[v][k] < INT32_MIN)
        return failure(stage::motion, "a motion vector beyond 32 bits");
    }
  }
  out = reference;
  const double top = double((uint64_t{1} << bit_depth) - 1);
  for (size_t v = 0; v < n; ++v)
    for (size_t k = 0; k < 3; ++k)
      out.positions[v][k] =
          std::min(std::max(0.0, reference.positions[v][k] + double(mv[v][k])), top);
  return {};
}

}  // namespace v3c::decoder
