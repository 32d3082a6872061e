#include "v3c/decoder/basemesh/edgebreaker/symbols.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "../../entropy/arithmetic_decoder.hpp"
#include "../../failure.hpp"

namespace v3c::decoder::edgebreaker {
namespace {

// The context sets of one entropy packet. The residual sets are shared by every residual kind.
struct Contexts {
  std::array<Context, 3> trunc;
  std::array<Context, 12> prefix;
  std::array<Context, 12> suffix;
  std::array<Context, 4> handle_first_length;
  std::array<Context, 4> handle_second_length;
  // mesh_attribute_seam, mesh_texcoord_stretch_orientation, mesh_handle_first_sign,
  // mesh_handle_second_shift, mesh_position_is_duplicate_flag, mesh_attribute_is_duplicate_flag,
  // and the four mesh_materialid_default_*_flag.
  std::array<Context, 10> flags;
  void reset() {
    trunc.fill(kContextStart);
    prefix.fill(kContextStart);
    suffix.fill(kContextStart);
    handle_first_length.fill(kContextStart);
    handle_second_length.fill(kContextStart);
    flags.fill(kContextStart);
  }
};

enum Flag : size_t {
  kSeam = 0,
  kStretchOrientation = 1,
  kHandleFirstSign = 2,
  kHandleSecondShift = 3,
  kPositionIsDuplicate = 4,
  kAttributeIsDuplicate = 5,
  kMaterialNotEqual = 6,
  kMaterialLeft = 7,
  kMaterialRight = 8,
  kMaterialFacing = 9,
};

// The binarisation of a residual: a truncated unary part of up to max_offset bins, then past it
// an exp-Golomb escape of order k (unary prefix, then k + prefix suffix bits, low bit first),
// then a bypass sign.
struct Residual {
  unsigned max_offset, k, prefix_bins, suffix_bins, max_trunc, max_prefix, max_suffix;
};
constexpr Residual kPositionFine{7, 2, 6, 6, 1, 4, 4};
constexpr Residual kPositionCoarse{7, 2, 6, 6, 2, 4, 4};
constexpr Residual kTexcoordFine{10, 1, 6, 6, 1, 3, 3};
constexpr Residual kTexcoordCoarse{7, 2, 6, 6, 2, 3, 3};
constexpr Residual kGenericFine{7, 2, 12, 12, 1, 11, 11};
constexpr Residual kGenericCoarse{7, 2, 12, 12, 2, 11, 11};
constexpr Residual kNormalFine{7, 5, 10, 1, 1, 9, 0};
constexpr Residual kNormalCoarse{7, 1, 5, 1, 0, 0, 0};
constexpr Residual kOctahedralSecond{7, 1, 1, 1, 1, 0, 0};

// Escape prefixes longer than this cannot be a 32-bit value.
constexpr unsigned kMaxPrefix = 30;

class SymbolReader {
 public:
  explicit SymbolReader(uint64_t max_values) : max_values_(max_values) {}

  void start(std::span<const uint8_t> packet, bool reset) {
    ad_.start(packet);
    if (reset) ctx_.reset();
  }

  Status count(uint64_t n, const char* what) const {
    if (n > max_values_)
      return failure(stage::edgebreaker, fmt::format("{} of {} is more than the {} values allowed",
                                                     what, n, max_values_));
    return {};
  }

  // (Templates on the binarisation: its bounds are constants in the decoder's inner loop.)
  template <Residual r>
  Status residual(int32_t& out) {
    unsigned offset = 0;
    while (offset < r.max_offset && ad_.decode(ctx_.trunc[std::min(r.max_trunc, offset)])) ++offset;
    if (offset == 0) {
      out = 0;
      return {};
    }
    unsigned prefix = 0;
    uint64_t suffix = 0;
    if (offset == r.max_offset) {
      for (;;) {
        const unsigned j = prefix;
        const unsigned bin = j < r.prefix_bins ? ad_.decode(ctx_.prefix[std::min(r.max_prefix, j)])
                                               : ad_.decode_bypass();
        if (!bin) break;
        if (++prefix > kMaxPrefix)
          return failure(stage::edgebreaker, "a residual's exp-Golomb prefix runs on");
      }
      for (unsigned b = 0; b < r.k + prefix; ++b) {
        const unsigned bin = b < r.suffix_bins ? ad_.decode(ctx_.suffix[std::min(r.max_suffix, b)])
                                               : ad_.decode_bypass();
        suffix |= uint64_t{bin} << b;
      }
    }
    const bool negative = ad_.decode_bypass();
    const uint64_t magnitude = offset + (((uint64_t{1} << prefix) - 1) << r.k) + suffix;
    if (magnitude > uint64_t{INT32_MAX})
      return failure(stage::edgebreaker, "a residual beyond 32 bits");
    out = negative ? -static_cast<int32_t>(magnitude) : static_cast<int32_t>(magnitude);
    return {};
  }

  // `count` values of `components` each; component-major (all first components, then all
  // second ones...) or value-major, into [i * components + k].
  template <Residual r>
  Status residuals(uint64_t count, uint32_t components, bool component_major,
                   std::vector<int32_t>& out, const char* what) {
    TRY(this->count(count * components, what));
    out.assign(count * components, 0);
    for (uint64_t a = 0; a < (component_major ? components : count); ++a)
      for (uint64_t b = 0; b < (component_major ? count : components); ++b) {
        const uint64_t i = component_major ? b : a, k = component_major ? a : b;
        TRY(residual<r>(out[i * components + k]));
      }
    return {};
  }

  Status flags(size_t context, uint64_t count, std::vector<uint8_t>& out, const char* what) {
    TRY(this->count(count, what));
    out.resize(count);
    for (auto& f : out) f = static_cast<uint8_t>(ad_.decode(ctx_.flags[context]));
    return {};
  }

  // A handle delta: its length in groups of 3 bits (unary), the bits (bypass, high first), the
  // offset of the shorter lengths, then zig-zag to a signed delta.
  Status handle_delta(std::array<Context, 4>& length, int64_t& out) {
    unsigned groups = 1;
    for (unsigned j = 0; ad_.decode(length[std::min(j, 3u)]); ++j)
      if (++groups > 10) return failure(stage::edgebreaker, "a handle delta longer than 30 bits");
    uint64_t value = 0;
    for (unsigned b = 0; b < 3 * groups; ++b) value = (value << 1) | ad_.decode_bypass();
    uint64_t offset = 0;
    for (unsigned n = 1; n < groups; ++n) offset = offset * 8 + 8;
    value += offset;
    const bool negative = value & 1;
    const auto magnitude = static_cast<int64_t>((value + (negative ? 1 : 0)) >> 1);
    out = negative ? -magnitude : magnitude;
    return {};
  }

  Status handles(uint64_t count, std::vector<int32_t>& out) {
    TRY(this->count(2 * count, "mesh_handles_count"));
    out.assign(2 * count, 0);
    int64_t first = 0, second = 0;
    for (uint64_t i = 0; i < count; ++i) {
      const bool positive = ad_.decode(ctx_.flags[kHandleFirstSign]);
      const unsigned shift = ad_.decode(ctx_.flags[kHandleSecondShift]);
      int64_t d = 0;
      TRY(handle_delta(ctx_.handle_first_length, d));
      first += d;
      TRY(handle_delta(ctx_.handle_second_length, d));
      second += d;
      const int64_t h1 = (3 * first + 2) * (positive ? 1 : -1), h2 = 3 * second + 1 + shift;
      if (h1 < INT32_MIN || h1 > INT32_MAX || h2 < INT32_MIN || h2 > INT32_MAX)
        return failure(stage::edgebreaker, "a handle corner beyond 32 bits");
      out[2 * i] = static_cast<int32_t>(h1);
      out[2 * i + 1] = static_cast<int32_t>(h2);
    }
    return {};
  }

  // The CLERS symbols: a unary code of up to 4 bins (2 after a C), its contexts and the symbol
  // each code means chosen by the previous two symbols and the run of Cs.
  Status clers(uint64_t count, std::string& out) {
    TRY(this->count(count, "mesh_clers_count"));
    static constexpr std::array<const char*, 9> kSymbols = {
        "RCSLE", "RCSLE", "RCSLE", "ERLCS", "CRELS", "CRSLE", "CRLSE", "CELRS", "CRESL"};
    std::array<Context, 30> ctx;
    ctx.fill(kContextStart);
    out.clear();
    out.reserve(count);
    char s0 = 'R', s1 = 'E';
    uint64_t c_run = 0;
    for (uint64_t i = 0; i < count; ++i) {
      unsigned base = 0;
      switch (s0) {
        case 'C':
          base = count <= 3000 ? 0 : c_run < 2 ? 0 : c_run < 7 ? 1 : 2;
          break;
        case 'S':
          base = 3;
          break;
        case 'L':
          base = 4;
          break;
        case 'R':
          base = s1 == 'C' ? 5 : s1 == 'R' ? 6 : 7;
          break;
        default:  // 'E'
          base = 8;
      }
      const unsigned bins = s0 == 'C' ? 2 : 4;
      unsigned value = 0;
      while (value < bins) {
        const unsigned at = base + 9 * value - (value > 1 ? 3 * (value - 1) : 0);
        if (!ad_.decode(ctx[at])) break;
        ++value;
      }
      const char symbol = kSymbols[base][value];
      out.push_back(symbol);
      s1 = s0;
      s0 = symbol;
      c_run = symbol == 'C' ? c_run + 1 : 0;
    }
    return {};
  }

  // A material id not predicted: exp-Golomb of order 2, every bin context coded, suffix high
  // bit first.
  Status material_value(uint32_t& out) {
    unsigned k = 2;
    uint64_t value = 0;
    while (ad_.decode(ctx_.prefix[std::min(7u, k - 2)])) {
      value += uint64_t{1} << k;
      if (++k > 31) return failure(stage::edgebreaker, "a material id's exp-Golomb prefix runs on");
    }
    for (unsigned b = k; b-- > 0;) value += uint64_t{ad_.decode(ctx_.suffix[std::min(7u, b)])} << b;
    if (value > UINT32_MAX) return failure(stage::edgebreaker, "a material id beyond 32 bits");
    out = static_cast<uint32_t>(value);
    return {};
  }

  const ArithmeticDecoder& decoder() const { return ad_; }

 private:
  uint64_t max_values_;
  ArithmeticDecoder ad_;
  Contexts ctx_;
};

// The duplicate flags of positions or an attribute: one for each vertex the list's values make
// (start values, fine and coarse residuals) and each added duplicate; none without
// deduplication (mesh_deduplicate_method 1 and a deduplicate count).
Status duplicate_flags(uint32_t method, uint32_t count, const std::vector<uint32_t>& idx,
                       uint64_t values, uint64_t& out) {
  out = 0;
  if (method != MEB_DEDUP_DEFAULT || count == 0) return {};
  const uint64_t split = idx.empty() ? 0 : uint64_t{*std::max_element(idx.begin(), idx.end())} + 1;
  if (split > count)
    return failure(
        stage::edgebreaker,
        fmt::format("deduplicate indices name {} split vertices, more than the {} listed", split,
                    count));
  out = values + (count - split);
  return {};
}

Status attribute(SymbolReader& r, const MeshCodingHeader& header, const MeshAttributeHeader& a,
                 const MeshAttributePayload& p, AttributeSymbols& out) {
  const MeshAttributesEncodingParameters& e = a.encoding;
  const bool separate = e.mesh_attribute_separate_index_flag;
  const bool seams = !e.mesh_attribute_per_face_flag && separate;
  const uint64_t fine = p.mesh_attribute_fine_residuals_count;
  const uint64_t coarse = p.mesh_attribute_coarse_residuals_count;
  uint64_t duplicates = 0;
  TRY(duplicate_flags(header.mesh_deduplicate_method,
                      p.deduplicate.mesh_attribute_deduplicate_count,
                      p.deduplicate.mesh_attribute_deduplicate_idx,
                      fine + coarse + p.mesh_attribute_start_count, duplicates));
  auto seams_and_duplicates = [&]() -> Status {
    if (seams)
      TRY(r.flags(kSeam, p.mesh_attribute_seams_count, out.seams, "mesh_attribute_seams_count"));
    if (separate)
      TRY(r.flags(kAttributeIsDuplicate, duplicates, out.is_duplicate,
                  "the attribute's duplicates"));
    return {};
  };
  switch (a.mesh_attribute_type) {
    case MEB_ATTR_TEXCOORD:
      out.components = 2;
      TRY(r.residuals<kTexcoordFine>(fine, 2, false, out.fine, "the texcoord fine residuals"));
      TRY(r.residuals<kTexcoordCoarse>(coarse, 2, false, out.coarse,
                                       "the texcoord coarse residuals"));
      if (e.mesh_attribute_prediction_method == 0)
        TRY(r.flags(kStretchOrientation, p.extra.mesh_texcoord_stretch_orientations_count,
                    out.stretch_orientations, "mesh_texcoord_stretch_orientations_count"));
      return seams_and_duplicates();
    case MEB_ATTR_GENERIC:
      out.components = meb_num_components(a);
      TRY(r.residuals<kGenericFine>(fine, out.components, false, out.fine,
                                    "the generic fine residuals"));
      TRY(r.residuals<kGenericCoarse>(coarse, out.components, false, out.coarse,
                                      "the generic coarse residuals"));
      return seams_and_duplicates();
    case MEB_ATTR_NORMAL: {
      out.components = a.mesh_normal_octahedral_flag ? 2 : 3;
      TRY(r.residuals<kNormalFine>(fine, out.components, true, out.fine,
                                   "the normal fine residuals"));
      TRY(r.residuals<kNormalCoarse>(coarse, out.components, true, out.coarse,
                                     "the normal coarse residuals"));
      const MeshNormalOctahedralExtraData& o = p.extra.normal_octahedral;
      if (a.mesh_normal_octahedral_flag && o.mesh_normal_octahedral_second_residual_flag)
        TRY(r.residuals<kOctahedralSecond>(o.mesh_normal_octahedral_second_residual_count, 3, true,
                                           out.octahedral_second,
                                           "mesh_normal_octahedral_second_residual_count"));
      return seams_and_duplicates();
    }
    case MEB_ATTR_MATERIAL_ID: {
      out.components = 1;
      if (e.mesh_attribute_prediction_method != 0) return {};
      TRY(r.count(fine, "the material ids not predicted"));
      out.material_values.resize(fine);
      for (auto& v : out.material_values) TRY(r.material_value(v));
      const MeshMaterialIdExtraData& m = p.extra.material_id;
      TRY(r.flags(kMaterialNotEqual, m.mesh_materialid_d_count, out.material_not_equal,
                  "mesh_materialid_d_count"));
      TRY(r.flags(kMaterialLeft, m.mesh_materialid_l_count, out.material_left,
                  "mesh_materialid_l_count"));
      TRY(r.flags(kMaterialRight, m.mesh_materialid_r_count, out.material_right,
                  "mesh_materialid_r_count"));
      return r.flags(kMaterialFacing, m.mesh_materialid_f_count, out.material_facing,
                     "mesh_materialid_f_count");
    }
    default:  // colour and reserved types code nothing here
      return {};
  }
}

// Empties every list, keeping its memory for the next mesh.
template <class... Lists>
void clear(Lists&... lists) {
  (lists.clear(), ...);
}

}  // namespace

Status decode_symbols(const MeshCoding& coding, uint64_t max_values, Symbols& out) {
  clear(out.handles, out.clers, out.position_fine, out.position_coarse, out.position_is_duplicate);
  for (AttributeSymbols& a : out.attributes) {
    a.components = 0;
    clear(a.fine, a.coarse, a.octahedral_second, a.stretch_orientations, a.seams, a.is_duplicate,
          a.material_values, a.material_not_equal, a.material_left, a.material_right,
          a.material_facing);
  }
  const MeshCodingHeader& h = coding.header;
  const MeshPositionCodingPayload& p = coding.position;
  if (coding.attributes.size() != h.attributes.size())
    return failure(stage::edgebreaker,
                   "the attribute payloads do not match the header's attributes");
  SymbolReader r(max_values);
  r.start(p.mesh_geo_entropy_packet.view(), true);
  TRY(r.handles(p.mesh_handles_count, out.handles));
  TRY(r.clers(p.mesh_clers_count, out.clers));
  TRY(r.residuals<kPositionFine>(p.mesh_position_fine_residuals_count, 3, true, out.position_fine,
                                 "mesh_position_fine_residuals_count"));
  TRY(r.residuals<kPositionCoarse>(p.mesh_position_coarse_residuals_count, 3, true,
                                   out.position_coarse, "mesh_position_coarse_residuals_count"));
  uint64_t duplicates = 0;
  TRY(duplicate_flags(h.mesh_deduplicate_method, p.deduplicate.mesh_position_deduplicate_count,
                      p.deduplicate.mesh_position_deduplicate_idx,
                      uint64_t{p.mesh_position_start_count} + p.mesh_position_fine_residuals_count +
                          p.mesh_position_coarse_residuals_count,
                      duplicates));
  TRY(r.flags(kPositionIsDuplicate, duplicates, out.position_is_duplicate,
              "the position duplicates"));
  out.attributes.resize(h.attributes.size());
  for (size_t i = 0; i < h.attributes.size(); ++i) {
    // With separate packets each attribute starts its own, with fresh contexts; without, the
    // attributes go on in the position packet, contexts and all.
    if (h.mesh_entropy_packet_flag)
      r.start(coding.attributes[i].mesh_attribute_entropy_packet.view(), true);
    TRY(attribute(r, h, h.attributes[i], coding.attributes[i], out.attributes[i]));
  }
  return {};
}

}  // namespace v3c::decoder::edgebreaker
