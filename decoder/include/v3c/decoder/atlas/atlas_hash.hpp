// The decoded atlas information hash SEI message (ISO/IEC 23090-5 F.2.12, F.3.12): the hashes
// of a decoded atlas frame's high-level syntax, patches and block-to-patch map, of the whole
// frame and per tile, recomputed to check the message a stream carries, or to make one.
//
// The byte strings hashed are those of the reference decoders' conformance logs: TMC2's for V-PCC
// atlases (its decoder checks the message over the same strings), the V-DMC test model's for
// V-DMC atlases (docs/hashes.md). The CRC and the checksum are the standard's (docs/deviations.md
// has where TMC2's CRC departs from it).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "v3c/decoder/atlas/atlas_decoder.hpp"
#include "v3c/syntax/sei/decoded_atlas_information_hash.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

// The 16-bit CRC of the standard (polynomial 0x1021, initial value 0xFFFF, over the bytes and
// then 16 zero bits, most significant bit first).
uint16_t atlas_hash_crc(std::span<const uint8_t> bytes);
// The 32-bit checksum of the standard: the sum of each byte XOR-ed with its position's mask.
uint32_t atlas_hash_checksum(std::span<const uint8_t> bytes);

// One hash unit of a message, its signalled value against the one computed from the frame.
struct AtlasHashCheck {
  std::string unit;                 // "high_level", "atlas", "atlas_b2p", "tile", "tile_b2p"
  std::optional<uint64_t> tile_id;  // of the tile units
  std::string type;                 // "MD5", "CRC" or "checksum"
  std::string signalled, computed;  // lowercase hex (MD5: 32 digits, CRC 4, checksum 8)
  std::string not_supported;        // why v3c does not compute it (then `computed` is "")
  bool ok() const { return not_supported.empty() && signalled == computed; }
};

// The hash units of a message of the frame (none for a cancel message or a reserved hash type,
// see `hash_type_reserved`), each recomputed from the frame.
std::vector<AtlasHashCheck> check_atlas_hash(const DecodedAtlasFrame& frame,
                                             const DecodedAtlasInformationHash& message);
inline bool hash_type_reserved(const DecodedAtlasInformationHash& m) {
  return !m.daih_cancel_flag && m.daih_hash_type > 2;
}

// A message with every hash unit v3c computes for the frame, of hash type `hash_type` (0 MD5,
// 1 CRC, 2 checksum). Fails, saying why, when it computes none.
[[nodiscard]] Status make_atlas_hash(const DecodedAtlasFrame& frame, uint8_t hash_type,
                                     DecodedAtlasInformationHash& out);

}  // namespace v3c::decoder
