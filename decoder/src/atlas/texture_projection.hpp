// The projected texture-coordinate parameters of a mesh patch (ISO/IEC 23090-29 texture
// projection information; the test model v14's decodeTextureProjection*Information): intra
// sub-patches with sizes coded as differences to the previous projected sub-patch, raw
// sub-patches, and the inter and merge forms that update a reference patch's.
#pragma once

#include <cstdint>

#include "v3c/decoder/atlas/mesh_patch.hpp"
#include "v3c/syntax/atlas/asps.hpp"
#include "v3c/syntax/atlas/mesh_texture_projection.hpp"

namespace v3c::decoder {

void decode_texture_projection(const TextureProjectionInformation& tpi,
                               const AtlasSequenceParameterSet& asps, TextureProjection& out);
void decode_texture_projection_inter(const TextureProjectionInterInformation& tpii,
                                     const AtlasSequenceParameterSet& asps,
                                     const TextureProjection& reference, TextureProjection& out);
void decode_texture_projection_merge(const TextureProjectionMergeInformation& tpmi,
                                     TextureProjection& out);

// The value the test model reads from a u(40) element. Its writer codes the low 20 bits first,
// then the high 20 (docs/deviations.md): streams made by it carry the halves in that order.
constexpr uint64_t model_u40(uint64_t coded) {
  return ((coded & 0xFFFFF) << 20) | ((coded >> 20) & 0xFFFFF);
}

// The projection id the model gives raw sub-patches.
inline uint32_t raw_projection_id(const AtlasSequenceParameterSet& asps) {
  return asps.asps_extended_projection_enabled_flag ? 18 : 6;
}

}  // namespace v3c::decoder
