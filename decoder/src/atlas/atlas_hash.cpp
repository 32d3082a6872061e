#include "v3c/decoder/atlas/atlas_hash.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "v3c/decoder/logs/atlas_logs.hpp"
#include "v3c/decoder/logs/hls_log.hpp"
#include "v3c/decoder/logs/tmc2_logs.hpp"
#include "v3c/decoder/md5.hpp"

namespace v3c::decoder {
namespace {

// What a frame's hash units hash, by unit; a unit without bytes is not computed (`why`).
struct HashInputs {
  std::optional<std::vector<uint8_t>> high_level, atlas, atlas_b2p;
  std::vector<std::pair<uint64_t, std::vector<uint8_t>>> tiles, tiles_b2p;  // by tile id
  std::vector<uint64_t> skip_tiles;  // V-DMC skip tiles: not computed
  std::string why;                   // nothing is computed
  std::string why_b2p;               // no block-to-patch unit is computed
};

HashInputs hash_inputs(const DecodedAtlasFrame& f) {
  HashInputs in;
  if (!f.asps || !f.afps || f.tiles.empty()) {
    in.why = "the frame lacks its tiles or parameter sets";
    return in;
  }
  if (f.tiles.front().vpcc_layer) {
    in.why = tmc2_unsupported(f);
    if (!in.why.empty()) return in;
    const DecodedTile& tile = f.tiles.front();  // tmc2_unsupported accepts one tile
    in.high_level = tmc2_high_level_bytes(f);
    in.atlas = tmc2_patch_bytes(tile, f);
    in.atlas_b2p = tmc2_block_to_patch_bytes(tile, f);
    in.tiles.emplace_back(tile.vpcc_layer->header.ath_id, *in.atlas);
    in.tiles_b2p.emplace_back(tile.vpcc_layer->header.ath_id, *in.atlas_b2p);
    return in;
  }
  // V-DMC: the test model's HLS byte string of the ASPS and the AFPS of the last tile.
  const AtlasFrameParameterSet* afps =
      f.tiles.back().afps ? f.tiles.back().afps.get() : f.afps.get();
  in.high_level = hls_bytes(*f.asps, *afps);
  in.atlas = atlas_patch_bytes(f);
  in.why_b2p = "a block-to-patch map of a V-DMC atlas (mesh patches have none)";
  // One tile a tile id, the first in tile order (geometry tiles before attribute tiles).
  std::vector<const DecodedTile*> tiles;
  for (const DecodedTile& t : f.tiles)
    if (t.index != DecodedTile::kUnknownTile) tiles.push_back(&t);
  std::stable_sort(tiles.begin(), tiles.end(),
                   [](const DecodedTile* a, const DecodedTile* b) { return a->index < b->index; });
  for (const DecodedTile* t : tiles) {
    bool seen =
        std::find(in.skip_tiles.begin(), in.skip_tiles.end(), t->tile_id) != in.skip_tiles.end();
    for (const auto& [id, bytes] : in.tiles) seen = seen || id == t->tile_id;
    if (seen) continue;
    if (t->type == SKIP_TILE || t->type == SKIP_TILE_ATTR)
      in.skip_tiles.push_back(t->tile_id);
    else
      in.tiles.emplace_back(t->tile_id, tile_patch_bytes(f, *t));
  }
  return in;
}

// The three value fields of one hash unit, whichever structure holds them.
struct UnitFields {
  std::array<uint8_t, 16>* md5;
  uint16_t* crc;
  uint32_t* checksum;
};
UnitFields fields(DecodedHighLevelHash& h) {
  return {&h.daih_high_level_md5, &h.daih_high_level_crc, &h.daih_high_level_checksum};
}
UnitFields fields(DecodedAtlasHash& h) {
  return {&h.daih_atlas_md5, &h.daih_atlas_crc, &h.daih_atlas_checksum};
}
UnitFields fields(DecodedAtlasB2pHash& h) {
  return {&h.daih_atlas_b2p_md5, &h.daih_atlas_b2p_crc, &h.daih_atlas_b2p_checksum};
}
UnitFields fields(DecodedAtlasTileHash& h) {
  return {&h.daih_atlas_tile_md5, &h.daih_atlas_tile_crc, &h.daih_atlas_tile_checksum};
}
UnitFields fields(DecodedAtlasTileB2pHash& h) {
  return {&h.daih_atlas_tile_b2p_md5, &h.daih_atlas_tile_b2p_crc, &h.daih_atlas_tile_b2p_checksum};
}

std::string signalled(const UnitFields& u, uint8_t type) {
  if (type == 0) return hex_digest(*u.md5);
  if (type == 1) return fmt::format("{:04x}", *u.crc);
  return fmt::format("{:08x}", *u.checksum);
}

std::string computed(std::span<const uint8_t> bytes, uint8_t type) {
  if (type == 0) return md5_hex(bytes);
  if (type == 1) return fmt::format("{:04x}", atlas_hash_crc(bytes));
  return fmt::format("{:08x}", atlas_hash_checksum(bytes));
}

void fill(const UnitFields& u, std::span<const uint8_t> bytes, uint8_t type) {
  if (type == 0) {
    *u.md5 = md5_digest(bytes);
  } else if (type == 1) {
    *u.crc = atlas_hash_crc(bytes);
  } else {
    *u.checksum = atlas_hash_checksum(bytes);
  }
}

const char* type_name(uint8_t type) { return type == 0 ? "MD5" : type == 1 ? "CRC" : "checksum"; }

const std::vector<uint8_t>* tile_bytes(
    const std::vector<std::pair<uint64_t, std::vector<uint8_t>>>& tiles, uint64_t id) {
  for (const auto& [tile_id, bytes] : tiles)
    if (tile_id == id) return &bytes;
  return nullptr;
}

}  // namespace

uint16_t atlas_hash_crc(std::span<const uint8_t> bytes) {
  uint32_t crc = 0xFFFF;
  const uint64_t bits = (uint64_t{bytes.size()} + 2) * 8;
  for (uint64_t i = 0; i < bits; ++i) {
    const uint8_t byte = i / 8 < bytes.size() ? bytes[i / 8] : 0;
    const uint32_t msb = (crc >> 15) & 1;
    const uint32_t bit = (byte >> (7 - (i & 7))) & 1u;
    crc = (((crc << 1) + bit) & 0xFFFF) ^ (msb * 0x1021);
  }
  return static_cast<uint16_t>(crc);
}

uint32_t atlas_hash_checksum(std::span<const uint8_t> bytes) {
  uint32_t sum = 0;
  for (size_t i = 0; i < bytes.size(); ++i) {
    // The mask a byte, as TMC2 keeps it (past 65535 bytes it would need more).
    const auto mask = static_cast<uint8_t>((i & 0xFF) ^ (i >> 8));
    sum += static_cast<uint8_t>(bytes[i] ^ mask);
  }
  return sum;
}

std::vector<AtlasHashCheck> check_atlas_hash(const DecodedAtlasFrame& frame,
                                             const DecodedAtlasInformationHash& message) {
  std::vector<AtlasHashCheck> out;
  if (message.daih_cancel_flag || hash_type_reserved(message)) return out;
  auto m = message;  // a copy, for UnitFields's pointers
  const uint8_t type = m.daih_hash_type;
  const HashInputs in = hash_inputs(frame);
  auto add = [&](const char* unit, std::optional<uint64_t> tile, const UnitFields& u,
                 const std::vector<uint8_t>* bytes, const std::string& why) {
    AtlasHashCheck c{unit, tile, type_name(type), signalled(u, type), "", ""};
    if (!in.why.empty())
      c.not_supported = in.why;
    else if (!bytes && !why.empty())
      c.not_supported = why;
    else if (!bytes &&
             std::find(in.skip_tiles.begin(), in.skip_tiles.end(), *tile) != in.skip_tiles.end())
      c.not_supported = fmt::format(
          "tile {} is a skip tile, whose patches the V-DMC test model does not decode", *tile);
    else if (!bytes)
      c.not_supported = fmt::format("the frame has no tile {}", *tile);
    else
      c.computed = computed(*bytes, type);
    out.push_back(std::move(c));
  };
  auto opt = [](const std::optional<std::vector<uint8_t>>& b) { return b ? &*b : nullptr; };
  if (m.daih_decoded_high_level_hash_present_flag)
    add("high_level", std::nullopt, fields(m.high_level), opt(in.high_level), "");
  if (m.daih_decoded_atlas_hash_present_flag)
    add("atlas", std::nullopt, fields(m.atlas), opt(in.atlas), "");
  if (m.daih_decoded_atlas_b2p_hash_present_flag)
    add("atlas_b2p", std::nullopt, fields(m.atlas_b2p), opt(in.atlas_b2p), in.why_b2p);
  for (size_t t = 0; t < m.daih_tile_id.size(); ++t) {
    const uint64_t id = m.daih_tile_id[t];
    if (m.daih_decoded_atlas_tiles_hash_present_flag && t < m.tiles.size())
      add("tile", id, fields(m.tiles[t]), tile_bytes(in.tiles, id), "");
    if (m.daih_decoded_atlas_tiles_b2p_hash_present_flag && t < m.tiles_b2p.size())
      add("tile_b2p", id, fields(m.tiles_b2p[t]), tile_bytes(in.tiles_b2p, id), in.why_b2p);
  }
  return out;
}

Status make_atlas_hash(const DecodedAtlasFrame& frame, uint8_t hash_type,
                       DecodedAtlasInformationHash& out) {
  if (hash_type > 2)
    return Status(Error{fmt::format("hash type {} is reserved", hash_type), "", 0});
  const HashInputs in = hash_inputs(frame);
  if (!in.why.empty())
    return Status(
        Error{fmt::format("the hashes of atlas frame {} are not computed: {}", frame.order, in.why),
              "", 0});
  out = {};
  out.daih_hash_type = hash_type;
  out.daih_decoded_high_level_hash_present_flag = true;
  fill(fields(out.high_level), *in.high_level, hash_type);
  out.daih_decoded_atlas_hash_present_flag = true;
  fill(fields(out.atlas), *in.atlas, hash_type);
  if (in.atlas_b2p) {
    out.daih_decoded_atlas_b2p_hash_present_flag = true;
    fill(fields(out.atlas_b2p), *in.atlas_b2p, hash_type);
  }
  if (in.tiles.empty()) return {};
  out.daih_decoded_atlas_tiles_hash_present_flag = true;
  out.daih_decoded_atlas_tiles_b2p_hash_present_flag = !in.tiles_b2p.empty();
  out.daih_num_tiles_minus1 = static_cast<uint32_t>(in.tiles.size() - 1);
  uint64_t largest = 0;
  for (const auto& [id, bytes] : in.tiles) {
    out.daih_tile_id.push_back(id);
    largest = std::max(largest, id);
  }
  unsigned bits = 1;
  while (bits < 64 && (largest >> bits) != 0) ++bits;
  out.daih_tile_id_len_minus1 = bits - 1;
  out.tiles.resize(in.tiles.size());
  for (size_t t = 0; t < in.tiles.size(); ++t)
    fill(fields(out.tiles[t]), in.tiles[t].second, hash_type);
  if (out.daih_decoded_atlas_tiles_b2p_hash_present_flag) {
    out.tiles_b2p.resize(in.tiles.size());
    for (size_t t = 0; t < in.tiles.size(); ++t)
      if (const auto* b = tile_bytes(in.tiles_b2p, in.tiles[t].first))
        fill(fields(out.tiles_b2p[t]), *b, hash_type);
  }
  return {};
}

}  // namespace v3c::decoder
