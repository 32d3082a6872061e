// The entropy decoding of a displacement data unit (ISO/IEC 23090-29 Annex J), as the V-DMC test
// model v14 decodes it.
#include <fmt/format.h>

#include <algorithm>
#include <bit>

#include "../entropy/arithmetic_decoder.hpp"
#include "../failure.hpp"
#include "v3c/decoder/displacement/displacement_decoder.hpp"

namespace v3c::decoder {
namespace {

struct LodContexts {
  std::array<Context, 3> coded_subblock;          // by dimension
  std::array<std::array<Context, 3>, 4> greater;  // |level| > n, n = 0..3, by dimension
  LodContexts() {
    coded_subblock.fill(kContextStart);
    for (auto& g : greater) g.fill(kContextStart);
  }
};

// The vertices of a sub-block: the smallest power of two that covers the level's vertices in
// `subblocks` runs (the model's 1 << ceil(log2(count / subblocks)), at least 1).
uint64_t subblock_size(uint64_t count, uint64_t subblocks) {
  return std::bit_ceil(std::max<uint64_t>(1, (count + subblocks - 1) / subblocks));
}

}  // namespace

Status decode_displacement_levels(std::span<const uint8_t> payload,
                                  const DisplacementHeader& header, unsigned components,
                                  uint64_t max_vertices, DisplacementLevels& out) {
  out.clear();
  const std::vector<uint32_t>& counts = header.dh_vertex_count_lod;
  uint64_t total = 0;
  for (uint32_t c : counts) total += c;
  if (total > max_vertices)
    return failure(fmt::format("dh_vertex_count_lod gives {} vertices, more than the {} allowed",
                               total, max_vertices));
  components = std::min(components, 3u);
  out.assign(static_cast<size_t>(total), {0, 0, 0});
  ArithmeticDecoder ad;
  ad.start(payload);
  // Every context starts afresh in each data unit; the remainder's prefix contexts are one set
  // for all levels of detail and dimensions.
  std::vector<LodContexts> lod(counts.size());
  std::array<Context, 3> remainder_prefix;
  remainder_prefix.fill(kContextStart);
  for (unsigned dim = 0; dim < components; ++dim) {
    uint64_t start = 0;
    for (size_t l = 0; l < counts.size(); ++l) {
      const uint64_t end = start + counts[l];
      const uint64_t subblocks = l < header.dh_num_subblock_lod_minus1.size()
                                     ? header.dh_num_subblock_lod_minus1[l] + 1u
                                     : 1u;
      const uint64_t size = subblock_size(counts[l], subblocks);
      LodContexts& ctx = lod[l];
      for (uint64_t b = 0; b < subblocks; ++b) {
        // A flag for every sub-block, also for those past the level's last vertex.
        if (!ad.decode(ctx.coded_subblock[dim])) continue;
        const uint64_t first = std::min(end, start + b * size);
        const uint64_t last = std::min(end, first + size);
        for (uint64_t v = first; v < last; ++v) {
          if (!ad.decode(ctx.greater[0][dim])) continue;
          const bool negative = ad.decode_bypass();
          int64_t level = 1;
          while (level < 4 && ad.decode(ctx.greater[size_t(level)][dim])) ++level;
          if (level == 4) {
            uint64_t remainder = 0;
            TRY(exp_golomb0(
                ad,
                [&](unsigned j) {
                  return j < 3 ? ad.decode(remainder_prefix[j]) : ad.decode_bypass();
                },
                "a displacement level's remainder", remainder));
            level += static_cast<int64_t>(remainder);
          }
          out[size_t(v)][dim] =
              (negative ? -level : level) * (int64_t{1} << kDisplacementFractionBits);
        }
      }
      start = end;
    }
  }
  if (ad.overrun())
    return failure(
        fmt::format("the arithmetic-coded data needs {} bytes more than the {} of its payload",
                    ad.overrun(), payload.size()));
  return {};
}

}  // namespace v3c::decoder
