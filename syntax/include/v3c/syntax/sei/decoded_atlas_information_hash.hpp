// The decoded atlas information hash SEI message (ISO/IEC 23090-5 F.2.12) and its hash units
// (F.2.12.1 to F.2.12.5). daih_hash_type: 0 MD5 (16 bytes), 1 CRC (u(16)), 2 checksum (u(32)),
// 3..255 reserved (no hash value is read).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct DecodedHighLevelHash {
  std::array<uint8_t, 16> daih_high_level_md5{};
  uint16_t daih_high_level_crc = 0;
  uint32_t daih_high_level_checksum = 0;
  bool operator==(const DecodedHighLevelHash&) const = default;
};

struct DecodedAtlasHash {
  std::array<uint8_t, 16> daih_atlas_md5{};
  uint16_t daih_atlas_crc = 0;
  uint32_t daih_atlas_checksum = 0;
  bool operator==(const DecodedAtlasHash&) const = default;
};

struct DecodedAtlasB2pHash {
  std::array<uint8_t, 16> daih_atlas_b2p_md5{};
  uint16_t daih_atlas_b2p_crc = 0;
  uint32_t daih_atlas_b2p_checksum = 0;
  bool operator==(const DecodedAtlasB2pHash&) const = default;
};

struct DecodedAtlasTileHash {
  std::array<uint8_t, 16> daih_atlas_tile_md5{};
  uint16_t daih_atlas_tile_crc = 0;
  uint32_t daih_atlas_tile_checksum = 0;
  bool operator==(const DecodedAtlasTileHash&) const = default;
};

struct DecodedAtlasTileB2pHash {
  std::array<uint8_t, 16> daih_atlas_tile_b2p_md5{};
  uint16_t daih_atlas_tile_b2p_crc = 0;
  uint32_t daih_atlas_tile_b2p_checksum = 0;
  bool operator==(const DecodedAtlasTileB2pHash&) const = default;
};

struct DecodedAtlasInformationHash {
  bool daih_cancel_flag = false;
  bool daih_persistence_flag = false;
  uint8_t daih_hash_type = 0;
  bool daih_decoded_high_level_hash_present_flag = false;
  bool daih_decoded_atlas_hash_present_flag = false;
  bool daih_decoded_atlas_b2p_hash_present_flag = false;
  bool daih_decoded_atlas_tiles_hash_present_flag = false;
  bool daih_decoded_atlas_tiles_b2p_hash_present_flag = false;
  uint8_t daih_reserved_zero_1bit = 0;
  DecodedHighLevelHash high_level;
  DecodedAtlasHash atlas;
  DecodedAtlasB2pHash atlas_b2p;
  uint32_t daih_num_tiles_minus1 = 0;
  uint32_t daih_tile_id_len_minus1 = 0;
  std::vector<uint64_t> daih_tile_id;              // by t
  std::vector<DecodedAtlasTileHash> tiles;         // by t
  std::vector<DecodedAtlasTileB2pHash> tiles_b2p;  // by t
  bool operator==(const DecodedAtlasInformationHash&) const = default;
};

template <class V, class H>
Status decoded_atlas_tile_hash(V& v, H& h, unsigned hash_type, uint64_t tile_id);

template <class V, class S>
Status decoded_atlas_information_hash(V& v, S& s);

}  // namespace v3c
