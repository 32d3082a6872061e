// The conformance logs of the V-PCC reference decoder (TMC2 release-v24.0), written as it writes
// them for V-PCC streams: the high-level-syntax, atlas, tile and picture logs (docs/hashes.md,
// "V-PCC logs"). What they hash follows TMC2, quirks included (docs/deviations.md).
//
// Written for what the shared streams exercise and was checked on them: one tile, intra, raw and
// EOM patches outside auxiliary video, no point local reconstruction. A frame with anything else
// gets no atlas, tile or HLS lines, and names what it lacks (`tmc2_unsupported`).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "v3c/decoder/atlas/atlas_decoder.hpp"
#include "v3c/decoder/video/picture.hpp"
#include "v3c/syntax/v3c/v3c_parameter_set.hpp"

namespace v3c::decoder {

// Why TMC2's logs of this frame are not written, or "" when they are.
std::string tmc2_unsupported(const DecodedAtlasFrame& frame);

// TMC2's byte strings, which its logs hash and the decoded atlas information hash SEI message
// hashes (PCCCodec's aspsCommonByteString and the rest; frames tmc2_unsupported accepts): of the
// frame's ASPS and AFPS tile layout, of a tile's patches, and of its block-to-patch map.
std::vector<uint8_t> tmc2_high_level_bytes(const DecodedAtlasFrame& frame);
std::vector<uint8_t> tmc2_patch_bytes(const DecodedTile& tile, const DecodedAtlasFrame& frame);
std::vector<uint8_t> tmc2_block_to_patch_bytes(const DecodedTile& tile,
                                               const DecodedAtlasFrame& frame);

// "AtlasFrameIndex = N\nHLSMD5 = <md5>\n": the MD5 of TMC2's byte string of the frame's ASPS and
// AFPS tile layout.
std::string tmc2_hls_lines(const DecodedAtlasFrame& frame);
// "AtlasFrameIndex = N\n" and the frame's line: sizes, counts, the MD5 of its patches and of its
// block-to-patch map.
std::string tmc2_atlas_lines(const DecodedAtlasFrame& frame, const V3cParameterSet& vps);
// "AtlasFrameIndex = N\n" and a line a tile.
std::string tmc2_tile_lines(const DecodedAtlasFrame& frame);

// One block of the picture log: a decoded video sub-bitstream's pictures.
struct Tmc2PictureSection {
  enum class Kind { occupancy, geometry, attribute } kind = Kind::occupancy;
  uint32_t map_index = 0;
  bool auxiliary = false;
  uint32_t attribute_index = 0, attribute_type = 0;
  // vps_multiple_map_streams_present_flag: a section a map (else the maps share one, and TMC2
  // prints attribute index 0 for every attribute).
  bool multiple_map_streams = false;
  std::vector<std::array<std::string, 3>> pictures;  // plane MD5s, in output order
  uint32_t width = 0, height = 0;
};
// The plane MD5s of a picture as TMC2 hashes them: occupancy samples as bytes, geometry and
// attribute samples as 16-bit little-endian words, reduced to `bit_depth` bits as TMC2 reduces
// them where the video has more.
std::array<std::string, 3> tmc2_picture_md5s(const video::Picture& picture,
                                             Tmc2PictureSection::Kind kind, unsigned bit_depth);
// The whole log (without a header line: TMC2 writes none), sections in TMC2's order.
std::string tmc2_picture_log(std::vector<Tmc2PictureSection> sections);

}  // namespace v3c::decoder
