// Derived displacement parameters of the V-DMC atlas decoding process: the quantization
// parameters per level of detail with their inverse scales, and the lifting weights, as the test
// model v14's atlas decoder derives them (decodeQuantizationParameters and
// decodeLiftingTransformParameters there).
#pragma once

#include "v3c/decoder/atlas/mesh_patch.hpp"
#include "v3c/syntax/atlas/afps.hpp"
#include "v3c/syntax/atlas/asps.hpp"

namespace v3c::decoder {

// QuantizationParameter[qp_index][lod][component] for lod_count levels. `reference` is the
// level above (the ASPS's for an AFPS, the AFPS's for a patch; nullptr for the ASPS) and
// `reference_lods` its level count; deltas apply only where `coded` (the set's own parameters,
// not ones it inherits).
DisplacementQuantization derive_quantization(const VdmcQuantizationParameters& q, int qp_index,
                                             unsigned lod_count, bool coded,
                                             const AtlasSequenceParameterSet& asps,
                                             const DisplacementQuantization* reference,
                                             unsigned reference_lods);

// The update and prediction weights of `iterations` subdivision iterations into `out` (its
// lifting offsets and directional lifting are left as they are).
void derive_lifting_weights(const VdmcLiftingTransformParameters& l, unsigned iterations,
                            LiftingParameters& out);

// The AFPS's effective subdivision method of iteration `it`, minimum edge length, quantization
// parameters and lifting transform parameters: its own where it codes them, else the ASPS's.
uint8_t afps_subdivision_method(const AtlasFrameParameterSet& afps,
                                const AtlasSequenceParameterSet& asps, unsigned it);
uint16_t afps_subdivision_min_edge_length(const AtlasFrameParameterSet& afps,
                                          const AtlasSequenceParameterSet& asps);
const VdmcQuantizationParameters& afps_quantization(const AtlasFrameParameterSet& afps,
                                                    const AtlasSequenceParameterSet& asps);
const VdmcLiftingTransformParameters& afps_lifting(const AtlasFrameParameterSet& afps,
                                                   const AtlasSequenceParameterSet& asps);

}  // namespace v3c::decoder
