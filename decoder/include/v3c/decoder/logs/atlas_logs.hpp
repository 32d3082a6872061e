// The reference decoder's conformance logs of the atlas (V-DMC test model v14,
// *_conformance_dec_tile_log.txt and *_atlas_log.txt): per atlas frame, per tile its type, area,
// patch count and the MD5 of its decoded patches in the model's byte layout (docs/hashes.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "v3c/decoder/atlas/atlas_decoder.hpp"

namespace v3c::decoder {

// The bytes the model hashes for one patch of a geometry tile, or (attribute >= 0) of an
// attribute tile of that attribute (its atlasMeshpatchCommonByteString).
void append_patch_bytes(std::vector<uint8_t>& out, const MeshPatch& patch, int attribute,
                        const AtlasSequenceParameterSet& asps, const AtlasFrameParameterSet& afps);

// The model's byte strings of a frame's patches, in tile layer order (its ATLASMD5), and of one
// tile's patches, each after the tile type (its TILEMD5). Skip tiles, whose patches the model
// does not decode, add nothing.
std::vector<uint8_t> atlas_patch_bytes(const DecodedAtlasFrame& frame);
std::vector<uint8_t> tile_patch_bytes(const DecodedAtlasFrame& frame, const DecodedTile& tile);

// The lines of the tile log for one frame: "AtlasFrameIndex = N", then one line per tile with
// patches, by tile index.
std::vector<std::string> tile_log_lines(const DecodedAtlasFrame& frame);

// The lines of the atlas log for one frame: "AtlasFrameIndex = N", then the frame's sizes and
// counts (from its ASPS, AFPS and the VPS) and the MD5 of all its patches in tile layer order.
std::vector<std::string> atlas_log_lines(const DecodedAtlasFrame& frame,
                                         const V3cParameterSet& vps);

}  // namespace v3c::decoder
