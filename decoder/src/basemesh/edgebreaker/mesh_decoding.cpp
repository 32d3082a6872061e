#include "v3c/decoder/basemesh/edgebreaker/mesh_decoding.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "../../failure.hpp"
#include "../../mesh/first_index.hpp"
#include "integer_sqrt.hpp"
#include "normal_arithmetic.hpp"

namespace v3c::decoder::edgebreaker {
namespace {

// A corner table: triangle t has the corners 3t, 3t+1, 3t+2; V the vertex (or attribute index)
// of each corner, O its opposite corner, negative where there is none (-1 unknown, -2 a seam of
// an attribute table, -3 a boundary). Every accessor gives -1 outside the table.
struct Corners {
  std::vector<int32_t> V, O;
  // (Unsigned arithmetic: one compare for both bounds, a cheaper remainder; these are most of
  // the time of the swings round a vertex.)
  int size() const { return static_cast<int>(V.size()); }
  static int n(int c) { return c < 0 ? -1 : (unsigned(c) % 3u == 2 ? c - 2 : c + 1); }
  static int p(int c) { return c < 0 ? -1 : (unsigned(c) % 3u == 0 ? c + 2 : c - 1); }
  static int t(int c) { return c < 0 ? -1 : int(unsigned(c) / 3u); }
  int v(int c) const { return size_t(unsigned(c)) < V.size() ? V[size_t(c)] : -1; }
  int o(int c) const { return size_t(unsigned(c)) < V.size() ? O[size_t(c)] : -1; }
  int r(int c) const { return o(n(c)); }
  int l(int c) const { return o(p(c)); }
  void set_v(int c, int x) {
    if (c >= 0 && c < size()) V[static_cast<size_t>(c)] = x;
  }
  void set_o(int c, int x) {
    if (c >= 0 && c < size()) O[static_cast<size_t>(c)] = x;
  }
  void match(int a, int b) {
    set_o(a, b);
    set_o(b, a);
  }
};

using Vec3 = std::array<int64_t, 3>;
using Vec2 = std::array<int64_t, 2>;
using Generic4 = std::array<float, 4>;  // a generic attribute's value (its first components)

// Weights of 1, 2, 3 and 4 parallelogram predictions in 1/32 (thirds approximated): positions and
// generic attributes.
constexpr int64_t kWeights[4][4] = {{32, 0, 0, 0}, {16, 16, 0, 0}, {11, 10, 11, 0}, {8, 8, 8, 8}};

// The prediction-degree traversal (as Draco's): from each start corner, faces by the stacks of
// three priorities, a vertex's priority rising with each face that reaches it; one corner a
// vertex, in visit order, into `out`. Degrees are not reset between start corners.
struct TraversalBuffers {
  std::vector<uint8_t> face, seen;
  std::vector<int> degree;
  std::array<std::vector<int>, 3> stacks;
};
void degree_traversal(const Corners& ct, int vertices, int triangles,
                      const std::vector<int>& starts, TraversalBuffers& b, std::vector<int>& out) {
  std::vector<uint8_t>& face = b.face;
  std::vector<uint8_t>& seen = b.seen;
  std::vector<int>& degree = b.degree;
  std::array<std::vector<int>, 3>& stacks = b.stacks;
  face.assign(static_cast<size_t>(triangles), 0);
  seen.assign(static_cast<size_t>(std::max(vertices, 0)), 0);
  degree.assign(seen.size(), 0);
  for (auto& stack : stacks) stack.clear();
  out.clear();
  int best = 0;
  auto face_visited = [&](int f) { return f < 0 || f >= triangles || face[size_t(f)]; };
  auto visit_face = [&](int f) {
    if (f >= 0 && f < triangles) face[size_t(f)] = 1;
  };
  auto vertex_visited = [&](int v) { return v < 0 || v >= vertices || seen[size_t(v)]; };
  auto visit = [&](int v, int c) {
    if (vertex_visited(v)) return;
    seen[size_t(v)] = 1;
    out.push_back(c);
  };
  auto priority = [&](int c) {
    const int v = ct.v(c);
    if (vertex_visited(v)) return 0;
    return ++degree[size_t(v)] > 1 ? 1 : 2;
  };
  auto pop = [&]() {
    for (int i = best; i < 3; ++i) {
      if (stacks[size_t(i)].empty()) continue;
      const int c = stacks[size_t(i)].back();
      stacks[size_t(i)].pop_back();
      best = i;
      return c;
    }
    return -1;
  };
  for (int s : starts) {
    if (face_visited(Corners::t(s))) continue;
    stacks[0].push_back(s);
    best = 0;
    const int next = ct.v(Corners::n(s)), prev = ct.v(Corners::p(s));
    if (next < 0 || prev < 0) continue;
    visit(ct.v(s), s);
    visit(next, Corners::n(s));
    visit(prev, Corners::p(s));
    for (int c; (c = pop()) != -1;) {
      if (face_visited(Corners::t(c))) continue;
      for (;;) {
        visit_face(Corners::t(c));
        visit(ct.v(c), c);
        const int right = ct.r(c), left = ct.l(c);
        const bool right_done = face_visited(Corners::t(right));
        if (!face_visited(Corners::t(left))) {
          const int pr = priority(left);
          if (right_done && pr <= best) {
            c = left;
            continue;
          }
          stacks[size_t(pr)].push_back(left);
          best = std::min(best, pr);
        }
        if (!right_done) {
          const int pr = priority(right);
          if (pr <= best) {
            c = right;
            continue;
          }
          stacks[size_t(pr)].push_back(right);
          best = std::min(best, pr);
        }
        break;
      }
    }
  }
}

// Reads one list entry after another; running out is an error.
template <class T>
struct Cursor {
  const std::vector<T>* list = nullptr;
  size_t step = 1;  // entries an item takes
  size_t at = 0;
  bool overrun = false;
  const T* next() {
    if (!list || at + step > list->size()) {
      overrun = true;
      return nullptr;
    }
    const T* p = list->data() + at;
    at += step;
    return p;
  }
};

// Signalled duplicates of one index table (mesh_deduplicate_method 1): a flag an entry in its
// decoding order; a flagged entry names its split vertex, whose first entry is decoded and whose
// later ones copy it (their corners then take the first's index, fan by fan).
struct Duplicates {
  const std::vector<uint8_t>* flags = nullptr;
  const std::vector<uint32_t>* split = nullptr;
  size_t next_flag = 0, next_split = 0;
  std::vector<int32_t> first;                    // [split vertex]: its first index, -1 before
  std::vector<std::pair<int, int32_t>> corners;  // (corner, the index it copies)
  bool overrun = false;

  void start(const std::vector<uint8_t>& f, const std::vector<uint32_t>& idx) {
    flags = &f;
    split = &idx;
    next_flag = next_split = 0;
    overrun = false;
    corners.clear();
    first.assign(idx.empty() ? 0 : size_t(*std::max_element(idx.begin(), idx.end())) + 1, -1);
  }
  bool active() const { return flags && !flags->empty(); }
  // The entries beyond the table's own values: duplicates listed past their split vertices.
  uint64_t added() const { return active() ? split->size() - first.size() : 0; }
  // The entry of index v at corner c: the index it copies, or -1 to decode it.
  int32_t copies(int c, int32_t v) {
    if (!active()) return -1;
    if (next_flag >= flags->size()) {
      overrun = true;
      return -1;
    }
    if (!(*flags)[next_flag++]) return -1;
    if (next_split >= split->size()) {
      overrun = true;
      return -1;
    }
    const uint32_t s = (*split)[next_split++];
    if (first[s] < 0) {
      first[s] = v;
      return -1;
    }
    corners.emplace_back(c, first[s]);
    return first[s];
  }
};

// One decoder decodes mesh after mesh, its tables kept from one to the next for their memory.
class Decoder {
 public:
  Status run(const MeshCoding& coding, const Symbols& s, Mesh& out);

 private:
  Status connectivity();
  void close_star(int c, int n);
  void read_boundary(int b, int& n);
  void decode_position(int c);
  void attribute_connectivity(Corners& aux, std::vector<int>& starts);
  template <class Value, class Decode>
  Status traverse_attribute(bool own_index, std::vector<Value>& values, Corners& aux,
                            Duplicates& duplicates, Decode decode);
  void apply_duplicates(Corners& table, const Duplicates& duplicates) const;
  Status decode_texcoords(const MeshAttributeHeader& a, size_t i, Corners& aux);
  // The fan of corner c's vertex for an attribute's prediction: the right-most corner sharing
  // it (swinging up to a seam or a boundary) and whether a boundary ended the swing.
  struct Fan {
    int start = -1;
    bool boundary = false;
  };
  Fan fan_of(int c, const Corners* aux) const;
  // The index whose value a coarse residual predicts from: the decoded one of c's previous
  // corner, its next corner, or on a boundary the fan's last; -1 for none.
  int coarse_source(int c, const std::vector<int32_t>& index, const Fan& fan) const;
  // Calls visit(corner) for the corners of the fan from its start, swinging left up to a seam, a
  // boundary or the start again; visit returns false to stop.
  template <class Visit>
  void swing_fan(const Fan& fan, const Corners* aux, Visit visit) const;
  // The indices of a parallelogram at corner a, true where all three are decoded: the opposite
  // corner's (none across a seam), the previous and the next corner's.
  bool parallelogram(int a, const std::vector<int32_t>& index, const Corners* aux, int& opposite,
                     int& previous, int& next) const;
  void decode_texcoord(int c, const std::vector<int32_t>& tc, const Corners* aux);
  void predict_texcoord(int c, const std::vector<int32_t>& tc, const Corners* aux, Vec2& acc);
  Status decode_normals(const MeshAttributeHeader& a, size_t i, Corners& aux);
  void decode_normal(int c, const std::vector<int32_t>& ni, const Corners* aux);
  void reconstruct_normal(int t, const Normal& prediction, Cursor<int32_t>& residuals);
  Status decode_generic(const MeshAttributeHeader& a, size_t i);
  void decode_generic_value(int c, const std::vector<int32_t>& gi, const Corners* aux);
  Status decode_material_ids(const AttributeSymbols& a, std::vector<int32_t>& ids) const;
  Status reverse_unification(std::vector<int32_t>& triangles, const std::vector<int32_t>& uv,
                             bool with_normals);
  bool vertex_ok(int v) const { return v >= 0 && v < nv_; }
  // Decoded values are kept within 20 bits (signed), so that the prediction's products fit in 64
  // bits; a value beyond (or a float NaN) ends the decoding (out_of_range_).
  template <class V>
  void check_range(const V& value) {
    for (auto x : value)
      if (!(x > -kMaxValue && x < kMaxValue)) out_of_range_ = true;
  }
  static constexpr int64_t kMaxValue = int64_t{1} << 20;

  const MeshCoding* coding_ = nullptr;
  const Symbols* s_ = nullptr;
  int nt_ = 0, nv_ = 0, nb_ = 0, components_ = 0;
  Corners ct_;
  std::vector<int8_t> mv_;
  std::vector<int> fc_, starts_, read_corners_, processed_;
  std::string symbols_;
  std::vector<Vec3> g_;
  Cursor<int32_t> fine_{}, coarse_{};
  Cursor<uint32_t> start_{};
  // Texture coordinates.
  std::vector<Vec2> uv_;
  Cursor<int32_t> uv_fine_{}, uv_coarse_{};
  Cursor<uint32_t> uv_start_{};
  Cursor<uint8_t> orientations_{}, seams_{};
  // Normals (the first NORMAL attribute): how they are coded, their values.
  struct NormalCoding {
    uint32_t method = 0;  // mesh_attribute_prediction_method: 0 delta, 1 parallelogram, 2 cross
    int qn = 1;           // bit depth
    bool octahedral = false;
    int qp_octa = 1;  // octahedral bit depth
    bool second_residual = false;
  };
  NormalCoding nc_;
  std::vector<Normal> normals_;
  Cursor<int32_t> n_fine_{}, n_coarse_{}, n_second_{};
  Cursor<uint32_t> n_start_{};
  // Generic attributes, in the order coded (generic_count_ of generic_ in use; the one being
  // decoded: its components, method and cursors).
  struct GenericValues {
    int components = 1;
    bool own_index = false;
    std::vector<Generic4> values;
    Corners aux;
    Duplicates duplicates;
  };
  std::vector<GenericValues> generic_;
  size_t generic_count_ = 0;
  GenericValues* gen_ = nullptr;
  uint32_t gen_method_ = 0;
  Cursor<int32_t> gen_fine_{}, gen_coarse_{};
  Cursor<uint32_t> gen_start_{};
  bool broken_ = false;  // an index out of its table: the stream is corrupt
  bool out_of_range_ = false;
  // The traversals and the texture coordinates' own index table.
  TraversalBuffers traversal_;
  std::vector<int> visited_, order_, aux_starts_, aux_order_;
  std::vector<uint8_t> done_;
  Corners aux_, normal_aux_;
  Duplicates position_duplicates_, uv_duplicates_, normal_duplicates_;
  std::vector<int32_t> skipped_;  // [corner]: the vertex a duplicate position copies, or -1
};

Status Decoder::connectivity() {
  ct_.V.assign(size_t(nt_) * 3, -1);
  ct_.O.assign(size_t(nt_) * 3, -1);
  mv_.assign(size_t(nv_), 0);
  fc_.assign(size_t(std::max(nb_, 1)), 0);
  for (size_t i = 0; i + 1 < s_->handles.size(); i += 2) {
    const int b = s_->handles[i], c = s_->handles[i + 1];
    const int at = b > 0 ? b : -b;
    if (at >= ct_.size() || c < 0 || c >= ct_.size())
      return failure(stage::edgebreaker, "a handle names no corner");
    ct_.O[size_t(at)] = b > 0 ? c : -c;
    ct_.O[size_t(c)] = b;
  }
  // Forward: the symbol of every triangle, the P triangles that start the components without a
  // boundary included, and each component's start corner.
  size_t next_symbol = 0;
  int t = 0, open = 0;
  if (nt_ > 0) {
    if (nb_ == 0) {
      starts_.push_back(Corners::p(0));
      symbols_.push_back('P');
      t = 1;
    } else {
      starts_.push_back(0);
    }
  }
  while (t < nt_) {
    if (next_symbol >= s_->clers.size())
      return failure(stage::edgebreaker, "the CLERS symbols end before the triangles");
    const char s = s_->clers[next_symbol++];
    const int c = 3 * t;
    symbols_.push_back(s);
    ++t;
    if (s == 'S' && ct_.l(c) == -1) ++open;
    if (s != 'E') continue;
    if (open > 0) {
      --open;
      continue;
    }
    ++components_;
    if (t < nt_) starts_.push_back(components_ >= nb_ ? Corners::p(3 * t) : 3 * t);
    if (components_ < nb_) fc_[size_t(components_)] = t;
    if (components_ >= nb_ && t < nt_) {
      symbols_.push_back('P');
      ++t;
    }
  }
  // Backward: the corner table and the vertices, numbered down from the last.
  int n = nv_ - 1;
  t = static_cast<int>(symbols_.size()) - 1;
  std::vector<int> stack;
  int components = components_;
  while (components > 0 && !broken_) {
    int c = -1;
    // (The model reads FC[-1] here when a P triangle ends the last component before triangle 0.)
    while (t >= 0 && (components > nb_ || (components > 0 && t >= fc_[size_t(components - 1)]))) {
      const int c0 = 3 * t;
      bool p_triangle = false;
      switch (symbols_[size_t(t)]) {
        case 'C':
          ct_.match(c, c0 + 1);
          close_star(c0 + 2, n);
          read_corners_.push_back(c0);
          --n;
          break;
        case 'L':
          ct_.match(c, c0 + 1);
          break;
        case 'R':
          ct_.match(c, c0 + 2);
          break;
        case 'S': {
          ct_.match(c, c0 + 1);
          const int g = c0 + 2;
          if (ct_.o(g) == -1) {
            if (stack.empty())
              return failure(stage::edgebreaker, "an S symbol finds no E before it");
            ct_.match(g, stack.back());
            stack.pop_back();
          } else if (ct_.o(g) < 0) {  // an interior boundary
            ct_.match(g, -ct_.o(g));
            int x = Corners::p(g);
            for (int guard = 0; ct_.r(x) >= 0 && guard <= ct_.size(); ++guard) x = ct_.r(x);
            read_boundary(Corners::p(x), n);
          }
          break;
        }
        case 'E':
          if (c > 0) stack.push_back(c);
          break;
        case 'P':
          p_triangle = true;
          ct_.match(c, c0);
          close_star(c0 + 1, n - 2);
          close_star(c0 + 2, n - 1);
          close_star(c0, n);
          read_corners_.insert(read_corners_.end(), {c0 + 1, c0, c0 + 2});
          n -= 3;
          --components;
          break;
        default:
          return failure(stage::edgebreaker,
                         fmt::format("'{}' is no CLERS symbol", symbols_[size_t(t)]));
      }
      c = c0;
      processed_.push_back(p_triangle ? Corners::p(c0) : c0);
      --t;
      if (broken_) break;
    }
    if (nb_ != 0) {
      --components;
      if (components < 0 || components >= nb_) {
        broken_ = true;
        break;
      }
      read_boundary(3 * fc_[size_t(components)] + 1, n);
    }
  }
  if (broken_)
    return failure(stage::edgebreaker, "the connectivity names more vertices than the mesh has");
  for (int32_t v : ct_.V)
    if (!vertex_ok(v))
      return failure(stage::edgebreaker, "a corner has no vertex after the connectivity");
  return {};
}

void Decoder::close_star(int c, int n) {
  if (!vertex_ok(n)) {
    broken_ = true;
    return;
  }
  mv_[size_t(n)] = 1;
  int b = c;
  for (int guard = 0; ct_.l(b) >= 0 && ct_.l(b) != c && guard <= ct_.size(); ++guard) {
    ct_.set_v(Corners::n(b), n);
    b = ct_.l(b);
  }
  ct_.set_v(Corners::n(b), n);
  ct_.match(Corners::p(b), c);
}

void Decoder::read_boundary(int b, int& n) {
  for (int guard = 0; ct_.l(b) >= 0 && guard <= ct_.size(); ++guard) b = ct_.l(b);
  int rounds = 0;
  do {
    if (!vertex_ok(n) || b < 0 || ++rounds > ct_.size()) {
      broken_ = true;
      return;
    }
    read_corners_.push_back(b);
    mv_[size_t(n)] = 1;
    ct_.set_v(b, n);
    b = Corners::p(b);
    ct_.set_o(b, -3);
    for (int guard = 0; ct_.l(b) >= 0 && guard <= ct_.size(); ++guard) {
      b = ct_.l(b);
      ct_.set_v(Corners::n(b), n);
    }
    --n;
  } while (ct_.v(b) < 0);
}

Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 operator*(int64_t k, const Vec3& a) { return {k * a[0], k * a[1], k * a[2]}; }
Vec3 residual3(const int32_t* r) { return {r ? r[0] : 0, r ? r[1] : 0, r ? r[2] : 0}; }

void Decoder::decode_position(int c) {
  const int v = ct_.v(c);
  if (out_of_range_ || !vertex_ok(v) || mv_[size_t(v)] > 0) return;
  auto marked = [&](int x) { return x > -1 && mv_[size_t(x)] > 0; };
  std::array<Vec3, 4> para{}, trap{};
  int count = 0, count_trap = 0;
  int a = c;
  int next = Corners::n(ct_.o(Corners::n(a)));
  while (next >= 0 && next != c) {
    a = next;
    next = Corners::n(ct_.o(Corners::n(a)));
  }
  const bool boundary = next != c;
  const int start = a;
  do {
    const int opp = ct_.v(ct_.o(a)), prev = ct_.v(Corners::p(a)), nxt = ct_.v(Corners::n(a));
    if (count < 4 && marked(opp) && marked(prev) && marked(nxt))
      para[size_t(count++)] = g_[size_t(prev)] + g_[size_t(nxt)] - g_[size_t(opp)];
    if (count_trap < 4 && marked(opp)) {
      if (marked(prev)) {
        const int tn = ct_.v(ct_.o(Corners::p(a)));
        if (marked(tn)) {
          trap[size_t(count_trap++)] =
              4 * g_[size_t(prev)] + 2 * (g_[size_t(tn)] - g_[size_t(opp)]);
        } else if (tn > -1 && marked(nxt)) {
          const int e = ct_.o(Corners::p(ct_.o(Corners::p(a))));
          if (Corners::n(e) > -1 && Corners::p(e) > -1) {
            const int en = ct_.v(ct_.o(Corners::n(e))), ep = ct_.v(ct_.o(Corners::p(e)));
            if (marked(en) && marked(ep))
              trap[size_t(count_trap++)] = 4 * g_[size_t(prev)] +
                                           (2 * g_[size_t(nxt)] + g_[size_t(en)] - g_[size_t(ep)]) -
                                           2 * g_[size_t(opp)];
          }
        }
      } else if (prev > -1 && marked(nxt)) {
        const int tn = ct_.v(ct_.o(Corners::p(a)));
        const int oa = ct_.o(a);
        if (marked(tn) && Corners::n(oa) > -1 && Corners::p(oa) > -1) {
          const int en = ct_.v(ct_.o(Corners::n(oa))), ep = ct_.v(ct_.o(Corners::p(oa)));
          if (marked(en) && marked(ep))
            trap[size_t(count_trap++)] =
                2 * (2 * g_[size_t(nxt)] + g_[size_t(ep)] - g_[size_t(en)]) +
                2 * (g_[size_t(tn)] - g_[size_t(opp)]);
        }
      }
    }
    a = Corners::p(ct_.o(Corners::p(a)));
  } while (a >= 0 && a != start);
  mv_[size_t(v)] = 1;
  auto weighted = [&](const std::array<Vec3, 4>& preds, int k, int shift) {
    Vec3 sum{0, 0, 0};
    for (int i = 0; i < k; ++i) sum = sum + kWeights[k - 1][i] * preds[size_t(i)];
    const int64_t round = int64_t{1} << (shift - 1);
    return Vec3{(sum[0] + round) >> shift, (sum[1] + round) >> shift, (sum[2] + round) >> shift};
  };
  if (count > 0 && count > count_trap * 2 - 1) {
    g_[size_t(v)] = residual3(fine_.next()) + weighted(para, count, 5);
    return;
  }
  if (count_trap > 0) {
    g_[size_t(v)] = residual3(fine_.next()) + weighted(trap, count_trap, 7);
    return;
  }
  auto decoded = [&](int x) { return x > -1 && mv_[size_t(x)] > -1; };
  const int pv = ct_.v(Corners::p(c)), nv = ct_.v(Corners::n(c));
  int from = -1;
  if (decoded(pv)) {
    from = pv;
  } else if (decoded(nv)) {
    from = nv;
  } else if (boundary && decoded(ct_.v(Corners::p(start)))) {
    from = ct_.v(Corners::p(start));
  }
  if (from >= 0) {
    g_[size_t(v)] = residual3(coarse_.next()) + g_[size_t(from)];
    return;
  }
  const uint32_t* s = start_.next();
  g_[size_t(v)] = s ? Vec3{s[0], s[1], s[2]} : Vec3{0, 0, 0};
}

// Seams and an attribute's own index table (texture coordinates or normals with
// mesh_attribute_separate_index_flag, seams_ its seam bits): one seam bit an interior edge, from
// the side of the lower triangle, triangles in order; indices numbered by first reach, each
// swinging round its vertex up to a seam or a boundary. With the degree traversal the table keeps
// the real opposites and every seam's two corners start the traversal too.
void Decoder::attribute_connectivity(Corners& aux, std::vector<int>& starts) {
  const bool degree = coding_->header.mesh_vertex_traversal_method != 0;
  aux.V.assign(ct_.V.size(), -1);
  aux.O.assign(ct_.V.size(), -3);
  starts.clear();
  if (degree) {
    aux.O = ct_.O;
    starts = starts_;
  }
  std::vector<uint8_t>& done = done_;
  done.assign(ct_.V.size(), 0);
  for (size_t i = processed_.size(); i-- > 0;) {
    const int corner = processed_[i];
    const int src = Corners::t(corner);
    for (const int cur : {corner, Corners::n(corner), Corners::p(corner)}) {
      const int opp = ct_.o(cur);
      if (opp < 0 || done[size_t(opp)] || Corners::t(opp) < src) continue;
      done[size_t(cur)] = 1;
      const uint8_t* seam = seams_.next();
      if (seam && *seam) {
        aux.set_o(cur, -2);
        aux.set_o(opp, -2);
        if (degree) starts.insert(starts.end(), {cur, opp});
      } else if (!degree) {
        aux.set_o(cur, -1);
        aux.set_o(opp, -1);
      }
    }
  }
  int index = 0;
  for (size_t i = processed_.size(); i-- > 0;) {
    const int corner = processed_[i];
    for (const int cur : {corner, Corners::n(corner), Corners::p(corner)}) {
      if (aux.v(cur) >= 0) continue;
      const int k = index++;
      aux.set_v(cur, k);
      int m = cur;
      for (int guard = 0;
           ct_.o(Corners::n(m)) >= 0 && aux.o(Corners::n(m)) >= -1 && guard <= ct_.size();
           ++guard) {
        m = Corners::n(ct_.o(Corners::n(m)));
        aux.set_v(m, k);
        if (m == cur) break;
      }
      m = cur;
      for (int guard = 0;
           ct_.o(Corners::p(m)) >= 0 && aux.o(Corners::p(m)) >= -1 && guard <= ct_.size();
           ++guard) {
        m = Corners::p(ct_.o(Corners::p(m)));
        aux.set_v(m, k);
        if (m == cur) break;
      }
    }
  }
}

// Whether |a| < |b|: exactly in 64 bits where the squares fit (every stream a coder makes), else
// in long double (only a corrupt stream gets there).
bool shorter(const Vec2& a, const Vec2& b) {
  constexpr int64_t kExact = int64_t{1} << 30;
  auto small = [&](const Vec2& v) {
    return v[0] > -kExact && v[0] < kExact && v[1] > -kExact && v[1] < kExact;
  };
  if (small(a) && small(b)) return a[0] * a[0] + a[1] * a[1] < b[0] * b[0] + b[1] * b[1];
  auto norm = [](const Vec2& v) {
    const auto x = static_cast<long double>(v[0]), y = static_cast<long double>(v[1]);
    return x * x + y * y;
  };
  return norm(a) < norm(b);
}

// One min-stretch prediction of the texture coordinate of corner c, in 1/256 (its triangle's
// other two corners decoded): the projection of c onto the opposite edge carried into the
// texture plane, and the perpendicular offset, on the side away from the opposite corner's
// coordinate or the side a signalled bit gives.
void Decoder::predict_texcoord(int c, const std::vector<int32_t>& tc, const Corners* aux,
                               Vec2& acc) {
  constexpr int kFrac = 8;
  auto uv_of = [&](int corner) { return uv_[size_t(tc[size_t(corner)])]; };
  const Vec2 uv_p = uv_of(Corners::p(c)), uv_n = uv_of(Corners::n(c));
  const Vec3 g_p = g_[size_t(ct_.v(Corners::p(c)))], g_n = g_[size_t(ct_.v(Corners::n(c)))],
             g_c = g_[size_t(ct_.v(c))];
  const Vec3 np = g_p - g_n, nc = g_c - g_n;
  const Vec2 uv_np{uv_p[0] - uv_n[0], uv_p[1] - uv_n[1]};
  const int64_t dot = np[0] * nc[0] + np[1] * nc[1] + np[2] * nc[2];
  const int64_t d2 = np[0] * np[0] + np[1] * np[1] + np[2] * np[2];
  if (d2 <= 0) {
    acc[0] += ((uv_n[0] << kFrac) + (uv_p[0] << kFrac)) >> 1;
    acc[1] += ((uv_n[1] << kFrac) + (uv_p[1] << kFrac)) >> 1;
    return;
  }
  const int64_t q = (dot << kFrac) / d2;
  const Vec2 uv_proj{(uv_n[0] << kFrac) + uv_np[0] * q, (uv_n[1] << kFrac) + uv_np[1] * q};
  const Vec3 g_proj{(g_n[0] << kFrac) + np[0] * q, (g_n[1] << kFrac) + np[1] * q,
                    (g_n[2] << kFrac) + np[2] * q};
  const Vec3 d{(g_c[0] << kFrac) - g_proj[0], (g_c[1] << kFrac) - g_proj[1],
               (g_c[2] << kFrac) - g_proj[2]};
  const int64_t d2_d = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const auto s = static_cast<int64_t>(integer_sqrt(static_cast<uint64_t>((d2_d / d2) << 2)) >> 1);
  const Vec2 perp{uv_np[1] * s, -uv_np[0] * s};
  const Vec2 cand0{uv_proj[0] + perp[0], uv_proj[1] + perp[1]};
  const Vec2 cand1{uv_proj[0] - perp[0], uv_proj[1] - perp[1]};
  const bool on_seam = aux && aux->o(c) == -2;
  const int oc = ct_.o(c);
  bool use_opposite = false;
  Vec2 uv_o{0, 0};
  if (!on_seam && oc >= 0 && tc[size_t(oc)] >= 0 && mv_[size_t(tc[size_t(oc)])] > 0) {
    uv_o = uv_of(oc);
    const Vec2 no{uv_o[0] - uv_n[0], uv_o[1] - uv_n[1]};
    use_opposite = uv_np[0] * no[1] - uv_np[1] * no[0] != 0;
  }
  Vec2 chosen{};
  if (use_opposite) {
    const Vec2 e0{(uv_o[0] << kFrac) - cand0[0], (uv_o[1] << kFrac) - cand0[1]};
    const Vec2 e1{(uv_o[0] << kFrac) - cand1[0], (uv_o[1] << kFrac) - cand1[1]};
    chosen = shorter(e0, e1) ? cand1 : cand0;
  } else {
    const uint8_t* bit = orientations_.next();
    chosen = bit && *bit ? cand0 : cand1;
  }
  acc[0] += chosen[0];
  acc[1] += chosen[1];
}

void Decoder::decode_texcoord(int c, const std::vector<int32_t>& tc, const Corners* aux) {
  const int t = tc[size_t(c)];
  if (out_of_range_ || t < 0 || size_t(t) >= uv_.size() || mv_[size_t(t)] > 0) return;
  mv_[size_t(t)] = 1;
  const Fan fan = fan_of(c, aux);
  auto decoded_at = [&](int corner) {
    const int x = corner < 0 ? -1 : tc[size_t(corner)];
    return x > -1 && mv_[size_t(x)] > 0;
  };
  int count = 0;
  Vec2 acc{0, 0};
  swing_fan(fan, aux, [&](int a) {
    if (decoded_at(a) && decoded_at(Corners::p(a)) && decoded_at(Corners::n(a))) {
      predict_texcoord(a, tc, aux, acc);
      ++count;
    }
    return count < 8;
  });
  if (count > 0) {
    const int32_t* r = uv_fine_.next();
    for (size_t k = 0; k < 2; ++k) {
      const int64_t round = acc[k] >= 0 ? 128 : -128;
      uv_[size_t(t)][k] = ((acc[k] / count + round) >> 8) + (r ? r[k] : 0);
    }
    check_range(uv_[size_t(t)]);
    return;
  }
  if (const int from = coarse_source(c, tc, fan); from >= 0) {
    const int32_t* r = uv_coarse_.next();
    uv_[size_t(t)] = {uv_[size_t(from)][0] + (r ? r[0] : 0), uv_[size_t(from)][1] + (r ? r[1] : 0)};
    check_range(uv_[size_t(t)]);
    return;
  }
  const uint32_t* st = uv_start_.next();
  uv_[size_t(t)] = st ? Vec2{st[0], st[1]} : Vec2{0, 0};
  check_range(uv_[size_t(t)]);
}

Decoder::Fan Decoder::fan_of(int c, const Corners* aux) const {
  auto seam_at = [&](int corner) { return aux && aux->o(corner) == -2; };
  int a = c;
  bool on_seam = seam_at(Corners::n(a));
  int next = Corners::n(ct_.o(Corners::n(a)));
  for (int guard = 0; next >= 0 && next != c && !on_seam && guard <= ct_.size(); ++guard) {
    a = next;
    on_seam = seam_at(Corners::n(a));
    next = Corners::n(ct_.o(Corners::n(a)));
  }
  return {a, !on_seam && next != c};
}

int Decoder::coarse_source(int c, const std::vector<int32_t>& index, const Fan& fan) const {
  auto usable = [&](int corner) {
    const int x = corner < 0 ? -1 : index[size_t(corner)];
    return x > -1 && mv_[size_t(x)] > -1 ? x : -1;
  };
  int from = usable(Corners::p(c));
  if (from < 0) from = usable(Corners::n(c));
  if (from < 0 && fan.boundary) from = usable(Corners::p(fan.start));
  return from;
}

template <class Visit>
void Decoder::swing_fan(const Fan& fan, const Corners* aux, Visit visit) const {
  int a = fan.start;
  for (int guard = 0; guard <= ct_.size(); ++guard) {
    if (!visit(a)) return;
    const bool on_seam = aux && aux->o(Corners::p(a)) == -2;
    a = Corners::p(ct_.o(Corners::p(a)));
    if (a < 0 || a == fan.start || on_seam) return;
  }
}

bool Decoder::parallelogram(int a, const std::vector<int32_t>& index, const Corners* aux,
                            int& opposite, int& previous, int& next) const {
  auto index_at = [&](int corner) { return corner < 0 ? -1 : index[size_t(corner)]; };
  auto decoded = [&](int x) { return x > -1 && mv_[size_t(x)] > 0; };
  opposite = aux && aux->o(a) == -2 ? -1 : index_at(ct_.o(a));
  previous = index_at(Corners::p(a));
  next = index_at(Corners::n(a));
  return decoded(opposite) && decoded(previous) && decoded(next);
}

// Visits the corners of an attribute in its decoding order, decode(corner, index table, own table
// or null): with the positions' index, the positions' order (a duplicate position's entry copies
// the value of the vertex it repeats); with its own index table (made here from its seams),
// that table's degree traversal, or the Edgebreaker order's corners, its own signalled
// duplicates copying values and then joining their fans.
template <class Value, class Decode>
Status Decoder::traverse_attribute(bool own_index, std::vector<Value>& values, Corners& aux,
                                   Duplicates& duplicates, Decode decode) {
  mv_.assign(std::max(size_t(nv_), values.size()), -1);
  auto copy = [&](int32_t to, int32_t from) {
    if (size_t(to) < values.size() && size_t(from) < values.size())
      values[size_t(to)] = values[size_t(from)];
  };
  if (!own_index) {
    for (int c : order_) {
      const int32_t from = skipped_.empty() ? -1 : skipped_[size_t(c)];
      if (from < 0)
        decode(c, ct_.V, nullptr);
      else
        copy(ct_.v(c), from);
    }
    return {};
  }
  attribute_connectivity(aux, aux_starts_);
  for (int32_t x : aux.V)
    if (x < 0 || size_t(x) >= values.size())
      return failure(stage::edgebreaker, "an attribute's index table names more values than coded");
  auto visit = [&](int c) {
    const int32_t from = duplicates.copies(c, aux.v(c));
    if (from < 0)
      decode(c, aux.V, &aux);
    else
      copy(aux.v(c), from);
  };
  if (coding_->header.mesh_vertex_traversal_method != 0) {
    degree_traversal(aux, int(values.size()), nt_, aux_starts_, traversal_, aux_order_);
    for (int c : aux_order_) visit(c);
  } else {
    for (size_t k = processed_.size(); k-- > 0;) {
      const int corner = processed_[k];
      for (const int cur : {corner, Corners::n(corner), Corners::p(corner)})
        if (mv_[size_t(aux.v(cur))] <= 0) visit(cur);
    }
  }
  if (duplicates.overrun)
    return failure(stage::edgebreaker, "an attribute's duplicate flags end before its values");
  if (duplicates.active()) {
    // The model joins the fans across every edge but the seams.
    for (size_t c = 0; c < aux.O.size(); ++c)
      if (aux.O[c] != -2 && ct_.O[c] >= 0) aux.O[c] = ct_.O[c];
    apply_duplicates(aux, duplicates);
  }
  return {};
}

// Each duplicate's corner, and the corners of its fan (swinging one way, and the other from a
// boundary), take the index of the vertex it repeats.
void Decoder::apply_duplicates(Corners& table, const Duplicates& duplicates) const {
  for (const auto& [corner, index] : duplicates.corners) {
    table.set_v(corner, index);
    int c = corner;
    for (int guard = 0; guard <= table.size(); ++guard) {
      c = Corners::n(table.o(Corners::n(c)));
      if (c == corner || c < 0) break;
      table.set_v(c, index);
    }
    if (c >= 0) continue;
    c = corner;
    for (int guard = 0; guard <= table.size(); ++guard) {
      c = Corners::p(table.o(Corners::p(c)));
      if (c == corner || c < 0) break;
      table.set_v(c, index);
    }
  }
}

// The number of values of an attribute: with its own index, all it codes and the duplicates it
// signals beyond its split vertices; else one a vertex (if it codes any).
uint64_t attribute_values(const MeshAttributePayload& p, bool own_index, int vertices,
                          const Duplicates& duplicates) {
  const uint64_t coded = uint64_t{p.mesh_attribute_fine_residuals_count} +
                         p.mesh_attribute_coarse_residuals_count + p.mesh_attribute_start_count;
  return own_index ? coded + duplicates.added() : (coded ? uint64_t(vertices) : 0);
}

// An attribute's signalled duplicates, where it has its own index and the header deduplicates.
void start_duplicates(Duplicates& d, const MeshCodingHeader& h, const MeshAttributePayload& p,
                      const AttributeSymbols& s, bool own_index) {
  static const std::vector<uint8_t> kNone;
  const bool signalled = own_index && h.mesh_deduplicate_method == MEB_DEDUP_DEFAULT;
  d.start(signalled ? s.is_duplicate : kNone, p.deduplicate.mesh_attribute_deduplicate_idx);
}

Status Decoder::decode_texcoords(const MeshAttributeHeader& a, size_t i, Corners& aux) {
  const MeshAttributePayload& ap = coding_->attributes[i];
  const AttributeSymbols& as = s_->attributes[i];
  const bool own_index = a.encoding.mesh_attribute_separate_index_flag;
  start_duplicates(uv_duplicates_, coding_->header, ap, as, own_index);
  const uint64_t count = attribute_values(ap, own_index, nv_, uv_duplicates_);
  if (count > (uint64_t{1} << 26))
    return failure(stage::edgebreaker, "more texture coordinates than decoded here");
  uv_.assign(count, Vec2{0, 0});
  uv_fine_ = {&as.fine, 2};
  uv_coarse_ = {&as.coarse, 2};
  uv_start_ = {&ap.mesh_attribute_start, 2};
  orientations_ = {&as.stretch_orientations, 1};
  seams_ = {&as.seams, 1};
  TRY(traverse_attribute(own_index, uv_, aux, uv_duplicates_,
                         [&](int c, const std::vector<int32_t>& tc, const Corners* table) {
                           decode_texcoord(c, tc, table);
                         }));
  if (out_of_range_)
    return failure(stage::edgebreaker, "a decoded texture coordinate beyond 20 bits");
  if (uv_fine_.overrun || uv_coarse_.overrun || uv_start_.overrun)
    return failure(stage::edgebreaker, "the texture coordinate residuals end before the values");
  return {};
}

Status Decoder::decode_normals(const MeshAttributeHeader& a, size_t i, Corners& aux) {
  const MeshAttributePayload& ap = coding_->attributes[i];
  const AttributeSymbols& as = s_->attributes[i];
  const bool own_index = a.encoding.mesh_attribute_separate_index_flag;
  const MeshNormalOctahedralExtraData& o = ap.extra.normal_octahedral;
  nc_ = {a.encoding.mesh_attribute_prediction_method,
         a.encoding.mesh_attribute_bit_depth_minus1 + 1, a.mesh_normal_octahedral_flag,
         o.mesh_normal_octahedral_bit_depth_minus1 + 1,
         a.mesh_normal_octahedral_flag && o.mesh_normal_octahedral_second_residual_flag};
  if (nc_.method > 2)
    return failure(stage::edgebreaker,
                   fmt::format("normal prediction method {} is reserved", nc_.method));
  if (nc_.qn > kMaxNormalBitDepth || (nc_.octahedral && nc_.qp_octa > kMaxNormalBitDepth))
    return failure(stage::edgebreaker,
                   fmt::format("normals of {} bits (octahedral {}) are beyond the {} decoded here",
                               nc_.qn, nc_.qp_octa, kMaxNormalBitDepth));
  start_duplicates(normal_duplicates_, coding_->header, ap, as, own_index);
  const uint64_t count = attribute_values(ap, own_index, nv_, normal_duplicates_);
  if (count > (uint64_t{1} << 26))
    return failure(stage::edgebreaker, "more normals than decoded here");
  normals_.assign(count, Normal{0, 0, 0});
  const size_t components = nc_.octahedral ? 2 : 3;
  n_fine_ = {&as.fine, components};
  n_coarse_ = {&as.coarse, components};
  n_second_ = {&as.octahedral_second, 3};
  n_start_ = {&ap.mesh_attribute_start, 3};
  seams_ = {&as.seams, 1};
  TRY(traverse_attribute(own_index, normals_, aux, normal_duplicates_,
                         [&](int c, const std::vector<int32_t>& ni, const Corners* table) {
                           decode_normal(c, ni, table);
                         }));
  if (out_of_range_) return failure(stage::edgebreaker, "a decoded normal beyond 20 bits");
  if (n_fine_.overrun || n_coarse_.overrun || n_start_.overrun || n_second_.overrun)
    return failure(stage::edgebreaker, "the normal residuals end before the values");
  return {};
}

// A normal from its prediction: the residual added, or in octahedral coordinates (then the
// second residual, where coded, added in 3-D); floats, as the model.
void Decoder::reconstruct_normal(int t, const Normal& prediction, Cursor<int32_t>& residuals) {
  const int32_t* r = residuals.next();
  Normal& n = normals_[size_t(t)];
  if (nc_.octahedral) {
    n = octahedral_reconstruction(prediction, r, nc_.qn, nc_.qp_octa);
    if (nc_.second_residual) {
      const int32_t* s = n_second_.next();
      for (size_t k = 0; k < 3; ++k) n[k] = n[k] + static_cast<float>(s ? s[k] : 0);
    }
  } else {
    for (size_t k = 0; k < 3; ++k) n[k] = prediction[k] + static_cast<float>(r ? r[k] : 0);
  }
  check_range(n);
}

// The normal of corner c's vertex (ISO/IEC 23090-29 I.9.7, the test model's order): the sum of
// the parallelogram estimates of up to four triangles of its fan whose corners are decoded, or of
// the cross products of the positions round the fan, made a unit vector (fine residual); else
// the normal of a decoded neighbour (coarse residual), else a start value.
void Decoder::decode_normal(int c, const std::vector<int32_t>& ni, const Corners* aux) {
  const int t = ni[size_t(c)];
  if (out_of_range_ || t < 0 || size_t(t) >= normals_.size() || mv_[size_t(t)] > 0) return;
  mv_[size_t(t)] = 1;
  auto index_at = [&](int corner) { return corner < 0 ? -1 : ni[size_t(corner)]; };
  const Fan fan = fan_of(c, aux);
  const int32_t center = int32_t{1} << (nc_.qn - 1);
  int count = 0;
  Normal sum{0, 0, 0};
  if (nc_.method == 1) {
    swing_fan(fan, aux, [&](int a) {
      int o = -1, pv = -1, nv = -1;
      if (parallelogram(a, ni, aux, o, pv, nv)) {
        const Normal &no = normals_[size_t(o)], &np = normals_[size_t(pv)],
                     &nn = normals_[size_t(nv)];
        for (size_t k = 0; k < 3; ++k) {
          // The model: a float sum truncated to int32, centred, added as a float.
          const float estimate = np[k] + nn[k] - no[k];
          const int32_t e = static_cast<int32_t>(estimate) - center;
          sum[k] = sum[k] + static_cast<float>(e);
        }
        ++count;
      }
      return count < 4;
    });
  } else if (nc_.method == 2) {
    swing_fan(fan, aux, [&](int a) {
      if (index_at(Corners::p(a)) > -1 && index_at(Corners::n(a)) > -1) {
        const Vec3& gc = g_[size_t(ct_.v(a))];
        const Vec3 p = g_[size_t(ct_.v(Corners::p(a)))] - gc,
                   n = g_[size_t(ct_.v(Corners::n(a)))] - gc;
        const int64_t cross[3] = {n[1] * p[2] - p[1] * n[2], n[2] * p[0] - p[2] * n[0],
                                  n[0] * p[1] - p[0] * n[1]};
        for (size_t k = 0; k < 3; ++k) sum[k] = sum[k] + static_cast<float>(cross[k]);
        ++count;
      }
      return true;
    });
  }
  if (count > 0 && !(sum[0] == 0 && sum[1] == 0 && sum[2] == 0)) {
    reconstruct_normal(t, scale_prediction(sum, nc_.qn), n_fine_);
    return;
  }
  const int from = coarse_source(c, ni, fan);
  if (from >= 0) {
    reconstruct_normal(t, normals_[size_t(from)], n_coarse_);
    return;
  }
  const uint32_t* s = n_start_.next();
  normals_[size_t(t)] =
      s ? Normal{static_cast<float>(s[0]), static_cast<float>(s[1]), static_cast<float>(s[2])}
        : Normal{0, 0, 0};
}

Status Decoder::decode_generic(const MeshAttributeHeader& a, size_t i) {
  const MeshAttributePayload& ap = coding_->attributes[i];
  const AttributeSymbols& as = s_->attributes[i];
  const int components = a.mesh_attribute_num_components_minus1 + 1;
  if (components > 4)
    return failure(stage::edgebreaker,
                   fmt::format("a generic attribute of {} components (at most 4 are decoded, as "
                               "the model decodes)",
                               components));
  gen_method_ = a.encoding.mesh_attribute_prediction_method;
  if (gen_method_ > 1)
    return failure(stage::edgebreaker,
                   fmt::format("generic prediction method {} is reserved", gen_method_));
  if (a.encoding.mesh_attribute_bit_depth_minus1 + 1 > kMaxNormalBitDepth)
    return failure(stage::edgebreaker,
                   fmt::format("generic values of {} bits are beyond the {} decoded here",
                               a.encoding.mesh_attribute_bit_depth_minus1 + 1, kMaxNormalBitDepth));
  if (generic_count_ == generic_.size()) generic_.emplace_back();
  GenericValues& g = generic_[generic_count_++];
  gen_ = &g;
  g.components = components;
  g.own_index = a.encoding.mesh_attribute_separate_index_flag;
  g.aux.V.clear();
  start_duplicates(g.duplicates, coding_->header, ap, as, g.own_index);
  const uint64_t count = attribute_values(ap, g.own_index, nv_, g.duplicates);
  if (count > (uint64_t{1} << 26))
    return failure(stage::edgebreaker, "more generic values than decoded here");
  g.values.assign(count, Generic4{0, 0, 0, 0});
  gen_fine_ = {&as.fine, size_t(components)};
  gen_coarse_ = {&as.coarse, size_t(components)};
  gen_start_ = {&ap.mesh_attribute_start, size_t(components)};
  seams_ = {&as.seams, 1};
  TRY(traverse_attribute(g.own_index, g.values, g.aux, g.duplicates,
                         [&](int c, const std::vector<int32_t>& gi, const Corners* table) {
                           decode_generic_value(c, gi, table);
                         }));
  if (out_of_range_) return failure(stage::edgebreaker, "a decoded generic value beyond 20 bits");
  if (gen_fine_.overrun || gen_coarse_.overrun || gen_start_.overrun)
    return failure(stage::edgebreaker, "the generic residuals end before the values");
  return {};
}

// The generic value of corner c's vertex (the test model's order, as normals): the weighted
// parallelogram estimates of up to four triangles of its fan whose corners are decoded, in 1/32
// (fine residual); else a decoded neighbour's value (coarse residual); else a start value. The
// values are floats, the estimates truncated to int64, as the model.
void Decoder::decode_generic_value(int c, const std::vector<int32_t>& gi, const Corners* aux) {
  std::vector<Generic4>& values = gen_->values;
  const int t = gi[size_t(c)];
  if (out_of_range_ || t < 0 || size_t(t) >= values.size() || mv_[size_t(t)] > 0) return;
  mv_[size_t(t)] = 1;
  const size_t dim = size_t(gen_->components);
  const Fan fan = fan_of(c, aux);
  Generic4& out = values[size_t(t)];  // its components past dim stay 0
  int count = 0;
  std::array<std::array<int64_t, 4>, 4> estimates{};
  if (gen_method_ == 1) {
    swing_fan(fan, aux, [&](int a) {
      int o = -1, pv = -1, nv = -1;
      if (parallelogram(a, gi, aux, o, pv, nv)) {
        for (size_t k = 0; k < dim; ++k)
          estimates[size_t(count)][k] = static_cast<int64_t>(
              values[size_t(pv)][k] + values[size_t(nv)][k] - values[size_t(o)][k]);
        ++count;
      }
      return count < 4;
    });
  }
  if (count > 0) {
    const int32_t* r = gen_fine_.next();
    for (size_t k = 0; k < dim; ++k) {
      int64_t sum = 0;
      for (int e = 0; e < count; ++e) sum += kWeights[count - 1][e] * estimates[size_t(e)][k];
      out[k] = static_cast<float>(((sum + 16) >> 5) + (r ? r[k] : 0));
    }
    check_range(out);
    return;
  }
  const int from = coarse_source(c, gi, fan);
  if (from >= 0) {
    const int32_t* r = gen_coarse_.next();
    const Generic4 base = values[size_t(from)];
    for (size_t k = 0; k < dim; ++k) out[k] = static_cast<float>(r ? r[k] : 0) + base[k];
    check_range(out);
    return;
  }
  const uint32_t* st = gen_start_.next();
  for (size_t k = 0; k < dim; ++k) out[k] = st ? static_cast<float>(st[k]) : 0.f;
}

// Material ids, a triangle each in order: the previous triangle's unless flagged different,
// else the id of the right, left or facing neighbour (the first decoded one found across each
// edge or around its corners) as flags say, else a value coded as it is.
Status Decoder::decode_material_ids(const AttributeSymbols& a, std::vector<int32_t>& ids) const {
  ids.assign(size_t(nt_), -1);
  std::vector<uint8_t> done(size_t(nt_), 0);
  Cursor<uint8_t> different{&a.material_not_equal, 1}, right{&a.material_right, 1},
      left{&a.material_left, 1}, facing{&a.material_facing, 1};
  Cursor<uint32_t> values{&a.material_values, 1};
  auto flag = [](Cursor<uint8_t>& c) {
    const uint8_t* f = c.next();
    return f && *f;
  };
  auto decoded = [&](int tri) { return tri >= 0 && tri < nt_ && done[size_t(tri)]; };
  int previous_id = -1, previous = -1;
  for (size_t i = processed_.size(); i-- > 0;) {
    const int corner = processed_[i];
    const std::array<int, 3> k = {corner, Corners::n(corner), Corners::p(corner)};
    const int tri = Corners::t(corner);
    if (tri < 0 || tri >= nt_) return failure(stage::edgebreaker, "a corner outside the triangles");
    if (!flag(different)) {
      ids[size_t(tri)] = previous_id;
      done[size_t(tri)] = 1;
      previous = tri;
      continue;
    }
    // By side: 0 right (across k[1]), 1 left (across k[2]), 2 facing (across k[0]).
    std::array<bool, 3> known{};
    std::array<int, 3> id{-1, -1, -1};
    for (int side = 0; side < 3; ++side) {
      const int across = Corners::t(ct_.o(k[size_t((side + 1) % 3)]));
      known[size_t(side)] = decoded(across) && across != previous;
      if (known[size_t(side)]) id[size_t(side)] = ids[size_t(across)];
    }
    for (size_t side = 0; side < 3; ++side) {
      if (known[side]) continue;
      // k is the corner of the side's edge: right k[1], left k[2], facing k[0].
      const int kc = k[side], k1 = k[(side + 1) % 3], k2 = k[(side + 2) % 3];
      int rc = ct_.o(Corners::n(ct_.o(k1)));
      for (int guard = 0; rc >= 0 && rc != Corners::p(ct_.o(kc)) && !decoded(Corners::t(rc)) &&
                          guard <= ct_.size();
           ++guard)
        rc = ct_.o(Corners::n(rc));
      if (rc < 0 || !decoded(Corners::t(rc))) {
        rc = ct_.o(Corners::p(ct_.o(k1)));
        for (int guard = 0; rc >= 0 && rc != Corners::n(ct_.o(k2)) && !decoded(Corners::t(rc)) &&
                            guard <= ct_.size();
             ++guard)
          rc = ct_.o(Corners::p(rc));
      }
      if (rc >= 0 && decoded(Corners::t(rc)) && Corners::t(rc) != previous &&
          ids[size_t(Corners::t(rc))] >= 0) {
        known[side] = true;
        id[side] = ids[size_t(Corners::t(rc))];
      }
    }
    done[size_t(tri)] = 1;
    int fid = -1;
    if (known[0] && flag(right)) fid = id[0];
    if (fid < 0 && known[1] && id[1] != id[0] && flag(left)) fid = id[1];
    if (fid < 0 && known[2] && id[2] != id[0] && id[2] != id[1] && flag(facing)) fid = id[2];
    if (fid < 0) {
      const uint32_t* v = values.next();
      fid = v ? static_cast<int32_t>(*v) : -1;
    }
    ids[size_t(tri)] = previous_id = fid;
    previous = tri;
  }
  if (different.overrun || values.overrun || right.overrun || left.overrun || facing.overrun)
    return failure(stage::edgebreaker, "the material id flags or values end before the triangles");
  return {};
}

// Reverse unification (mesh_position_reverse_unification_flag): a position used with more than
// one texture coordinate is split, one copy a coordinate, unless a copy with that coordinate
// (and the same normal, where normals share the positions' index) exists; then the difference
// information adds copies of listed vertices, points the corners of each deleted vertex at the
// first vertex of its coordinates, sets listed corners, and deletes the listed vertices; the
// normals that share the index go with their positions.
Status Decoder::reverse_unification(std::vector<int32_t>& triangles, const std::vector<int32_t>& uv,
                                    bool with_normals) {
  // The split needs texture coordinates with their own index; the difference information
  // applies either way.
  std::vector<int32_t> to_uv(uv.empty() ? 0 : g_.size(), -1),
      to_position(uv.empty() ? 0 : uv_.size(), -1);
  for (size_t i = 0; i < uv.size() && i < triangles.size(); ++i) {
    const int32_t pos = triangles[i], u = uv[i];
    if (to_uv[size_t(pos)] == -1) {
      to_uv[size_t(pos)] = u;
      to_position[size_t(u)] = pos;
    } else if (to_uv[size_t(pos)] != u) {
      if (to_position[size_t(u)] == -1) {
        g_.push_back(g_[size_t(pos)]);
        if (with_normals) normals_.push_back(normals_[size_t(pos)]);
        to_uv.push_back(u);
        to_position[size_t(u)] = static_cast<int32_t>(to_uv.size() - 1);
        triangles[i] = to_position[size_t(u)];
      } else if (const auto other = size_t(to_position[size_t(u)]);
                 g_[size_t(pos)] == g_[other] &&
                 (!with_normals || normals_[size_t(pos)] == normals_[other])) {
        triangles[i] = to_position[size_t(u)];
      }
    }
  }
  const MeshDifferenceInformation& d = coding_->position.difference;
  auto prefix_sums = [](const std::vector<int32_t>& deltas, uint32_t count) {
    std::vector<int64_t> out;
    int64_t sum = 0;
    for (uint32_t i = 0; i < count && i < deltas.size(); ++i) out.push_back(sum += deltas[i]);
    return out;
  };
  const auto added = prefix_sums(d.mesh_add_point_idx_delta, d.mesh_add_point_count);
  const auto deleted = prefix_sums(d.mesh_delete_point_idx_delta, d.mesh_delete_point_count);
  const auto modified_triangles =
      prefix_sums(d.mesh_modify_triangle_idx_delta, d.mesh_modify_point_count);
  const auto modified_points =
      prefix_sums(d.mesh_modify_point_idx_delta, d.mesh_modify_point_count);
  const auto size = static_cast<int64_t>(g_.size());
  auto in_range = [](const std::vector<int64_t>& v, int64_t n) {
    return std::all_of(v.begin(), v.end(), [&](int64_t x) { return x >= 0 && x < n; });
  };
  if (!in_range(added, size) || !in_range(deleted, size) ||
      !in_range(modified_triangles, int64_t(triangles.size() / 3)) ||
      !in_range(modified_points, size) || d.mesh_modify_idx.size() < modified_points.size())
    return failure(stage::edgebreaker,
                   "the difference information names vertices or triangles the mesh has not");
  for (int64_t a : added) {
    g_.push_back(g_[size_t(a)]);
    if (with_normals) normals_.push_back(normals_[size_t(a)]);
  }
  if (!deleted.empty()) {
    // Each corner of a deleted vertex goes to the first vertex of its position (the positions
    // before the added copies, as the model), and of its normal where normals share the index
    // (the model compares both truncated to integers).
    const size_t before = g_.size() - added.size();
    std::vector<int32_t> first_of;
    if (with_normals) {
      std::vector<std::array<int64_t, 6>> keys(before);
      for (size_t i = 0; i < before; ++i)
        keys[i] = {g_[i][0],
                   g_[i][1],
                   g_[i][2],
                   static_cast<int64_t>(normals_[i][0]),
                   static_cast<int64_t>(normals_[i][1]),
                   static_cast<int64_t>(normals_[i][2])};
      first_of = first_indices(std::span<const std::array<int64_t, 6>>(keys));
    } else {
      first_of = first_indices(std::span<const Vec3>(g_.data(), before));
    }
    std::vector<uint8_t> is_deleted(before, 0);
    for (int64_t x : deleted) is_deleted[size_t(x)] = 1;
    for (int32_t& v : triangles)
      if (size_t(v) < before && is_deleted[size_t(v)]) v = first_of[size_t(v)];
  }
  for (size_t i = 0; i < modified_points.size(); ++i) {
    if (d.mesh_modify_idx[i] > 2)
      return failure(stage::edgebreaker, "mesh_modify_idx names no corner");
    triangles[3 * size_t(modified_triangles[i]) + d.mesh_modify_idx[i]] =
        static_cast<int32_t>(modified_points[i]);
  }
  if (deleted.empty()) return {};
  std::vector<int64_t> gone = deleted;
  std::sort(gone.begin(), gone.end());
  std::vector<int32_t> to(g_.size(), -1);
  size_t kept = 0, next = 0;
  for (size_t i = 0; i < g_.size(); ++i) {
    if (next < gone.size() && int64_t(i) == gone[next]) {
      while (next < gone.size() && gone[next] == int64_t(i)) ++next;
      continue;
    }
    to[i] = static_cast<int32_t>(kept);
    if (with_normals) normals_[kept] = normals_[i];
    g_[kept++] = g_[i];
  }
  g_.resize(kept);
  if (with_normals) normals_.resize(kept);
  for (int32_t& v : triangles) {
    v = to[size_t(v)];
    if (v < 0)
      return failure(stage::edgebreaker,
                     "reverse unification deletes a vertex a triangle still uses");
  }
  return {};
}

Status Decoder::run(const MeshCoding& coding, const Symbols& symbols, Mesh& out) {
  coding_ = &coding;
  s_ = &symbols;
  nt_ = nv_ = nb_ = components_ = 0;
  broken_ = out_of_range_ = false;
  for (auto* list : {&starts_, &read_corners_, &processed_, &visited_}) list->clear();
  symbols_.clear();
  uv_.clear();
  fine_ = coarse_ = uv_fine_ = uv_coarse_ = {};
  start_ = uv_start_ = {};
  orientations_ = seams_ = {};
  const MeshCodingHeader& h = coding_->header;
  const MeshPositionCodingPayload& p = coding_->position;
  if (p.mesh_cc_with_boundary_count > p.mesh_triangle_count)
    return failure(stage::edgebreaker, "more components with a boundary than triangles");
  // Each triangle is a CLERS symbol or the P triangle of a component, which an E ends.
  if (p.mesh_triangle_count > 2 * uint64_t{s_->clers.size()} + 1)
    return failure(stage::edgebreaker, fmt::format("{} triangles from {} CLERS symbols",
                                                   p.mesh_triangle_count, s_->clers.size()));
  nt_ = static_cast<int>(p.mesh_triangle_count);
  nb_ = static_cast<int>(p.mesh_cc_with_boundary_count);
  static const std::vector<uint8_t> kNone;
  position_duplicates_.start(
      h.mesh_deduplicate_method == MEB_DEDUP_DEFAULT ? s_->position_is_duplicate : kNone,
      p.deduplicate.mesh_position_deduplicate_idx);
  const uint64_t vertices = uint64_t{p.mesh_position_fine_residuals_count} +
                            p.mesh_position_coarse_residuals_count + p.mesh_position_start_count +
                            position_duplicates_.added();
  if (vertices > (uint64_t{1} << 26) || p.mesh_triangle_count > (uint32_t{1} << 26))
    return failure(stage::edgebreaker, "more vertices or triangles than decoded here");
  nv_ = static_cast<int>(vertices);
  TRY(connectivity());

  const bool degree = h.mesh_vertex_traversal_method != 0;
  std::vector<int>& visited = visited_;
  if (degree) degree_traversal(ct_, nv_, nt_, starts_, traversal_, visited);
  std::vector<int>& order = order_;
  if (degree)
    order = visited;
  else
    order.assign(read_corners_.rbegin(), read_corners_.rend());
  g_.assign(size_t(nv_), Vec3{0, 0, 0});
  mv_.assign(size_t(nv_), -1);
  fine_ = {&s_->position_fine, 3};
  coarse_ = {&s_->position_coarse, 3};
  start_ = {&p.mesh_position_start, 3};
  skipped_.assign(position_duplicates_.active() ? ct_.V.size() : 0, -1);
  for (int c : order) {
    const int v = ct_.v(c);
    // A duplicate takes the position of the vertex it repeats, unmarked (as the model).
    if (const int32_t from = position_duplicates_.copies(c, v); from >= 0) {
      if (vertex_ok(v) && vertex_ok(from)) g_[size_t(v)] = g_[size_t(from)];
      skipped_[size_t(c)] = from;
      continue;
    }
    decode_position(c);
    if (vertex_ok(v)) check_range(g_[size_t(v)]);
  }
  if (position_duplicates_.overrun)
    return failure(stage::edgebreaker, "the position duplicate flags end before the vertices");
  if (out_of_range_) return failure(stage::edgebreaker, "a decoded position beyond 20 bits");
  if (fine_.overrun || coarse_.overrun || start_.overrun)
    return failure(stage::edgebreaker, "the position residuals end before the vertices");

  // Texture coordinates and normals (the first attribute of each type), generic attributes,
  // material ids; colours are not decoded (nothing the model outputs depends on them), the rest
  // (a second texture coordinate or normal attribute, predicted material ids) not yet.
  Corners& aux = aux_;
  aux.V.clear();
  normal_aux_.V.clear();
  normals_.clear();
  generic_count_ = 0;
  std::vector<int32_t> face_ids;
  bool own_index = false, own_normal_index = false;
  for (size_t i = 0; i < h.attributes.size(); ++i) {
    const MeshAttributeHeader& a = h.attributes[i];
    if (a.mesh_attribute_type == MEB_ATTR_COLOR) continue;
    if (a.mesh_attribute_type == MEB_ATTR_MATERIAL_ID && face_ids.empty() &&
        a.encoding.mesh_attribute_prediction_method == 0) {
      TRY(decode_material_ids(s_->attributes[i], face_ids));
      continue;
    }
    const bool texcoord = a.mesh_attribute_type == MEB_ATTR_TEXCOORD && uv_.empty();
    const bool normal = a.mesh_attribute_type == MEB_ATTR_NORMAL && normals_.empty();
    const bool generic = a.mesh_attribute_type == MEB_ATTR_GENERIC;
    if (!texcoord && !normal && !generic)
      return failure(stage::edgebreaker, fmt::format("attribute {} (type {}) is not decoded yet", i,
                                                     a.mesh_attribute_type));
    if (a.encoding.mesh_attribute_per_face_flag || a.encoding.mesh_attribute_reference_index_plus1)
      return failure(
          stage::edgebreaker,
          fmt::format("per-face or referenced {} are not decoded",
                      texcoord ? "texture coordinates" : (normal ? "normals" : "generic values")));
    if (generic) {
      TRY(decode_generic(a, i));
    } else if (texcoord) {
      own_index = a.encoding.mesh_attribute_separate_index_flag;
      TRY(decode_texcoords(a, i, aux));
    } else {
      own_normal_index = a.encoding.mesh_attribute_separate_index_flag;
      TRY(decode_normals(a, i, normal_aux_));
    }
  }

  // The positions' duplicates join their fans once every attribute is decoded.
  apply_duplicates(ct_, position_duplicates_);

  // The output order: with mesh_reindex_output 1, vertices in prediction-degree order (texture
  // coordinates and normals with their own index keep theirs).
  const bool shared_uv = !own_index && !uv_.empty();
  const bool shared_normals = !own_normal_index && !normals_.empty();
  if (h.mesh_reindex_output == 1) {
    if (!degree) degree_traversal(ct_, nv_, nt_, starts_, traversal_, visited);
    std::vector<int32_t> index(size_t(nv_), 0);
    std::vector<Vec3> g(size_t(nv_), Vec3{0, 0, 0});
    std::vector<Vec2> uv(shared_uv ? uv_.size() : 0, Vec2{0, 0});
    std::vector<Normal> normals(shared_normals ? normals_.size() : 0, Normal{0, 0, 0});
    for (size_t i = 0; i < visited.size(); ++i) {
      const int v = ct_.v(visited[i]);
      index[size_t(v)] = static_cast<int32_t>(i);
      g[i] = g_[size_t(v)];
      if (shared_uv) uv[i] = uv_[size_t(v)];
      if (shared_normals) normals[i] = normals_[size_t(v)];
    }
    g_.swap(g);
    if (shared_uv) uv_.swap(uv);
    if (shared_normals) normals_.swap(normals);
    for (size_t k = 0; k < generic_count_; ++k) {
      GenericValues& gv = generic_[k];
      if (gv.own_index || gv.values.empty()) continue;
      std::vector<Generic4> values(gv.values.size(), Generic4{0, 0, 0, 0});
      for (size_t i = 0; i < visited.size(); ++i) values[i] = gv.values[size_t(ct_.v(visited[i]))];
      gv.values.swap(values);
    }
    for (int32_t& v : ct_.V) v = index[size_t(v)];
  }
  // With deduplication the model renumbers by first use in the triangles, the values that share
  // the positions' index with them.
  if (h.mesh_deduplicate_method != 0) {
    auto first_use = [](std::vector<int32_t>& corners, size_t count) {
      std::vector<int32_t> to(count, -1), from;
      for (int32_t& c : corners) {
        if (to[size_t(c)] < 0) {
          to[size_t(c)] = static_cast<int32_t>(from.size());
          from.push_back(c);
        }
        c = to[size_t(c)];
      }
      return from;
    };
    auto gather = [](auto& values, const std::vector<int32_t>& from) {
      std::decay_t<decltype(values)> kept;
      kept.reserve(from.size());
      for (int32_t i : from) kept.push_back(values[size_t(i)]);
      values.swap(kept);
    };
    const std::vector<int32_t> from = first_use(ct_.V, g_.size());
    gather(g_, from);
    if (shared_uv) gather(uv_, from);
    if (shared_normals) gather(normals_, from);
    if (own_index) gather(uv_, first_use(aux.V, uv_.size()));
    if (own_normal_index) gather(normals_, first_use(normal_aux_.V, normals_.size()));
    for (size_t k = 0; k < generic_count_; ++k) {
      GenericValues& gv = generic_[k];
      if (gv.own_index)
        gather(gv.values, first_use(gv.aux.V, gv.values.size()));
      else if (!gv.values.empty())
        gather(gv.values, from);
    }
  }
  if (h.position_encoding.mesh_position_reverse_unification_flag)
    TRY(reverse_unification(ct_.V, own_index ? aux.V : std::vector<int32_t>{}, shared_normals));

  out = Mesh{};
  out.face_ids = std::move(face_ids);
  out.positions.reserve(g_.size());
  for (const Vec3& v : g_) out.positions.push_back({double(v[0]), double(v[1]), double(v[2])});
  out.triangles.reserve(size_t(nt_));
  for (int t = 0; t < nt_; ++t)
    out.triangles.push_back(
        {ct_.V[size_t(3 * t)], ct_.V[size_t(3 * t + 1)], ct_.V[size_t(3 * t + 2)]});
  if (!uv_.empty()) {
    out.texcoords.reserve(uv_.size());
    for (const Vec2& v : uv_) out.texcoords.push_back({double(v[0]), double(v[1])});
    const std::vector<int32_t>& tv = own_index ? aux.V : ct_.V;
    out.texcoord_triangles.reserve(size_t(nt_));
    for (int t = 0; t < nt_; ++t)
      out.texcoord_triangles.push_back(
          {tv[size_t(3 * t)], tv[size_t(3 * t + 1)], tv[size_t(3 * t + 2)]});
  }
  out.normals.reserve(normals_.size());
  for (const Normal& n : normals_)
    out.normals.push_back({double(n[0]), double(n[1]), double(n[2])});
  for (size_t k = 0; k < generic_count_; ++k) {
    const GenericValues& gv = generic_[k];
    GenericAttribute& o = out.generic.emplace_back();
    o.components = gv.components;
    o.values.reserve(gv.values.size() * size_t(gv.components));
    for (const Generic4& v : gv.values)
      for (size_t c = 0; c < size_t(gv.components); ++c) o.values.push_back(double(v[c]));
    if (gv.own_index)
      for (int t = 0; t < nt_; ++t)
        o.triangles.push_back(
            {gv.aux.V[size_t(3 * t)], gv.aux.V[size_t(3 * t + 1)], gv.aux.V[size_t(3 * t + 2)]});
  }
  if (own_normal_index) {
    const std::vector<int32_t>& nv = normal_aux_.V;
    out.normal_triangles.reserve(size_t(nt_));
    for (int t = 0; t < nt_; ++t)
      out.normal_triangles.push_back(
          {nv[size_t(3 * t)], nv[size_t(3 * t + 1)], nv[size_t(3 * t + 2)]});
  }
  return {};
}

}  // namespace

struct MeshDecoder::Impl {
  Decoder decoder;
};

MeshDecoder::MeshDecoder() : impl_(std::make_unique<Impl>()) {}
MeshDecoder::~MeshDecoder() = default;
MeshDecoder::MeshDecoder(MeshDecoder&&) noexcept = default;
MeshDecoder& MeshDecoder::operator=(MeshDecoder&&) noexcept = default;

Status MeshDecoder::decode(const MeshCoding& coding, const Symbols& symbols, Mesh& out) {
  if (!impl_) impl_ = std::make_unique<Impl>();  // moved from
  return impl_->decoder.run(coding, symbols, out);
}

}  // namespace v3c::decoder::edgebreaker
