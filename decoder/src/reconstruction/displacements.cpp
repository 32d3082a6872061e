#include "v3c/decoder/reconstruction/displacements.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "../failure.hpp"

namespace v3c::decoder {
namespace {

// The in-block position of Morton index k: its even bits make y, its odd bits x.
std::array<uint32_t, 2> morton_xy(uint64_t k) {
  uint32_t x = 0, y = 0;
  for (unsigned bit = 0; bit < 32 && (k >> (2 * bit)) != 0; ++bit) {
    y |= uint32_t((k >> (2 * bit)) & 1) << bit;
    x |= uint32_t((k >> (2 * bit + 1)) & 1) << bit;
  }
  return {x, y};
}

// A patch's samples as both layouts read them: the checks they share, and a vertex's components
// at a block (in raster order) and a Morton index in it.
class PatchSamples {
 public:
  PatchSamples(const video::Picture& picture, const DisplacementPacking& packing)
      : picture_(picture),
        packing_(packing),
        stacked_(picture.chroma_format == video::ChromaFormat::yuv420 ||
                 picture.chroma_format == video::ChromaFormat::yuv422),
        centre_(double((1u << packing.bit_depth) >> 1)) {}

  Status check() const {
    if (packing_.block_size == 0 || packing_.width == 0 || packing_.components == 0 ||
        packing_.components > 3)
      return failure(stage::displacements, "the packing has no block size, width or components");
    if (picture_.planes.empty() || (!stacked_ && picture_.planes.size() < packing_.components))
      return failure(stage::displacements,
                     fmt::format("the picture has {} planes for {} components",
                                 picture_.planes.size(), packing_.components));
    return {};
  }
  bool stacked() const { return stacked_; }
  uint64_t per_block() const { return uint64_t{packing_.block_size} * packing_.block_size; }
  uint64_t blocks_per_row() const {
    return (packing_.width + packing_.block_size - 1) / packing_.block_size;
  }

  // In 4:2:0 and 4:2:2 pictures component c is in luma `stack_height` rows below component 0 (0:
  // all at the same sample); otherwise it is plane c.
  Status read(uint64_t block, uint64_t k, uint64_t stack_height, Displacement& d) const {
    const uint64_t b = packing_.block_size;
    const auto [dx, dy] = morton_xy(k);
    const uint64_t x = packing_.x + (block % blocks_per_row()) * b + dx;
    const uint64_t y = packing_.y + (block / blocks_per_row()) * b + dy;
    for (unsigned c = 0; c < packing_.components; ++c) {
      const video::Plane& plane = picture_.planes[stacked_ ? 0 : c];
      const uint64_t row = stacked_ ? c * stack_height + y : y;
      if (x >= plane.width || row >= plane.height)
        return failure(stage::displacements, "a vertex's sample is outside the picture");
      d[c] = double(plane.sample(uint32_t(x), uint32_t(row))) - centre_;
    }
    return {};
  }

 private:
  const video::Picture& picture_;
  const DisplacementPacking& packing_;
  bool stacked_;
  double centre_;
};

}  // namespace

std::vector<size_t> packed_vertex_counts(const MeshPatch& patch, uint32_t block_size) {
  const size_t per_block = size_t{block_size} * block_size;
  std::vector<size_t> counts;
  for (size_t l = 0; l < patch.block_count.size(); ++l) {
    const size_t blocks = patch.block_count[l];
    const size_t last = l < patch.last_pos_in_block.size() ? patch.last_pos_in_block[l] : 0;
    counts.push_back(blocks == 0 || last == 0 ? blocks * per_block
                                              : (blocks - 1) * per_block + last);
  }
  return counts;
}

Status unpack_displacements(const video::Picture& picture, const DisplacementPacking& packing,
                            std::span<const size_t> lod_vertices, std::vector<Displacement>& out) {
  out.clear();
  const PatchSamples samples(picture, packing);
  TRY(samples.check());
  const uint64_t b = packing.block_size, per_block = samples.per_block();
  std::vector<uint64_t> first_block;
  uint64_t blocks = 0, vertices = 0;
  for (size_t n : lod_vertices) {
    first_block.push_back(blocks);
    blocks += (n + per_block - 1) / per_block;  // each level starts on a block of its own
    vertices += n;
  }
  const uint64_t blocks_per_row = samples.blocks_per_row();
  // The height of one component's area; the model's block count of the reversal.
  const uint64_t area_height = (blocks + blocks_per_row - 1) / blocks_per_row * b;
  const uint64_t area_blocks = packing.width * area_height / per_block;
  const video::Plane& luma = picture.planes[0];
  if (uint64_t{packing.x} + blocks_per_row * b > luma.width ||
      uint64_t{packing.y} + area_height * (samples.stacked() ? packing.components : 1) >
          luma.height)
    return failure(stage::displacements,
                   fmt::format("the patch's {} blocks at ({}, {}) reach past the {}x{} picture",
                               blocks, packing.x, packing.y, luma.width, luma.height));
  out.assign(vertices, {0, 0, 0});
  size_t v = 0;
  for (size_t l = 0; l < lod_vertices.size(); ++l) {
    for (uint64_t i = 0; i < lod_vertices[l]; ++i, ++v) {
      uint64_t block = i / per_block + first_block[l], k = i % per_block;
      if (packing.reverse) {
        if (block >= area_blocks)
          return failure(stage::displacements, "a vertex beyond the patch's blocks");
        block = area_blocks - 1 - block;
        k = per_block - 1 - k;
      }
      TRY(samples.read(block, k, area_height, out[v]));
    }
  }
  return {};
}

Status unpack_lod_patch(const video::Picture& picture, const DisplacementPacking& packing,
                        uint32_t height, size_t vertices, std::vector<Displacement>& out) {
  const PatchSamples samples(picture, packing);
  TRY(samples.check());
  if (height == 0) return failure(stage::displacements, "the LoD patch has no height");
  const uint64_t b = packing.block_size, per_block = samples.per_block();
  const uint64_t area_blocks = samples.blocks_per_row() * ((height + b - 1) / b);
  if ((vertices + per_block - 1) / per_block > area_blocks)
    return failure(
        stage::displacements,
        fmt::format("{} vertices do not fit the LoD patch's {} blocks", vertices, area_blocks));
  for (uint64_t i = 0; i < vertices; ++i) {
    uint64_t block = i / per_block, k = i % per_block;
    if (packing.reverse) {
      block = area_blocks - 1 - block;
      k = per_block - 1 - k;
    }
    Displacement d{0, 0, 0};
    // As the model reads LoD patches: no stacking, every component at the luma sample.
    TRY(samples.read(block, k, 0, d));
    out.push_back(d);
  }
  return {};
}

Status inverse_quantize(std::vector<Displacement>& d, std::span<const size_t> lod_end,
                        const MeshPatch& patch, unsigned components) {
  if (patch.inverse_quantization_skip) return {};
  const auto& scale = patch.quantization.inverse_scale;
  if (lod_end.size() > scale.size())
    return failure(stage::displacements, fmt::format("{} levels of detail and a scale table of {}",
                                                     lod_end.size(), scale.size()));
  if (!lod_end.empty() && lod_end.back() > d.size())
    return failure(stage::displacements, "fewer displacements than subdivided vertices");
  components = std::min(components, 3u);
  size_t begin = 0;
  for (size_t l = 0; l < lod_end.size(); ++l) {
    for (size_t v = begin; v < lod_end[l]; ++v)
      for (unsigned k = 0; k < components; ++k) d[v][k] = d[v][k] * scale[l][k];
    begin = lod_end[l];
  }
  if (!patch.inverse_quantization_offset || patch.transform_method != 1) return {};
  const auto& offsets = patch.inverse_quantization_offsets;
  if (lod_end.size() > offsets.size())
    return failure(stage::displacements,
                   "fewer inverse-quantisation offsets than levels of detail");
  // The precisions are predicted level to level (the sign is not), in 8 bits as in the model.
  auto predicted = offsets;
  for (size_t l = 1; l < predicted.size(); ++l)
    for (size_t k = 0; k < 3; ++k)
      for (size_t z = 0; z < 3; ++z)
        for (size_t m = 1; m < 3; ++m)
          predicted[l][k][z][m] = int8_t(predicted[l][k][z][m] + predicted[l - 1][k][z][m]);
  begin = 0;
  for (size_t l = 0; l < lod_end.size(); ++l) {
    for (size_t v = begin; v < lod_end[l]; ++v)
      for (unsigned k = 0; k < components; ++k) {
        const double x = d[v][k];
        const auto& o = predicted[l][k][x == 0 ? 0 : x > 0 ? 1 : 2];
        const double sign = o[0] == 0 ? 1.0 : -1.0;
        d[v][k] = x + sign * (std::pow(2.0, -double(o[1])) + std::pow(2.0, -double(o[2])));
      }
    begin = lod_end[l];
  }
  return {};
}

}  // namespace v3c::decoder
