// The descriptors of decoded_atlas_information_hash.hpp and their instantiations.
#include "v3c/syntax/sei/decoded_atlas_information_hash.hpp"

namespace v3c::sei_detail {

// The hash value of one unit, by daih_hash_type; `sub` is the tile id for the tile units, or -1.
template <class V, class Md5, class Crc, class Sum>
Status hash_value(V& v, unsigned hash_type, const char* md5_name, const char* crc_name,
                  const char* sum_name, int64_t sub, Md5& md5, Crc& crc, Sum& checksum) {
  const auto name = [sub](const char* n) { return sub < 0 ? Name(n) : Name(n, sub); };
  if (hash_type == 0) {
    for (unsigned i = 0; i < 16; ++i)
      TRY(v.u(8, sub < 0 ? Name(md5_name, i) : Name(md5_name, sub, i), md5[i]));
  } else if (hash_type == 1) {
    TRY(v.u(16, name(crc_name), crc));
  } else if (hash_type == 2) {
    TRY(v.u(32, name(sum_name), checksum));
  }
  return {};
}

}  // namespace v3c::sei_detail

namespace v3c {

template <class V, class H>
Status decoded_high_level_hash(V& v, H& h, unsigned hash_type) {
  auto scope = v.scope("decoded_high_level_hash", "ISO/IEC 23090-5 F.2.12.1");
  return sei_detail::hash_value(v, hash_type, "daih_high_level_md5", "daih_high_level_crc",
                                "daih_high_level_checksum", -1, h.daih_high_level_md5,
                                h.daih_high_level_crc, h.daih_high_level_checksum);
}

template <class V, class H>
Status decoded_atlas_hash(V& v, H& h, unsigned hash_type) {
  auto scope = v.scope("decoded_atlas_hash", "ISO/IEC 23090-5 F.2.12.2");
  return sei_detail::hash_value(v, hash_type, "daih_atlas_md5", "daih_atlas_crc",
                                "daih_atlas_checksum", -1, h.daih_atlas_md5, h.daih_atlas_crc,
                                h.daih_atlas_checksum);
}

template <class V, class H>
Status decoded_atlas_b2p_hash(V& v, H& h, unsigned hash_type) {
  auto scope = v.scope("decoded_atlas_b2p_hash", "ISO/IEC 23090-5 F.2.12.3");
  return sei_detail::hash_value(v, hash_type, "daih_atlas_b2p_md5", "daih_atlas_b2p_crc",
                                "daih_atlas_b2p_checksum", -1, h.daih_atlas_b2p_md5,
                                h.daih_atlas_b2p_crc, h.daih_atlas_b2p_checksum);
}

template <class V, class H>
Status decoded_atlas_tile_hash(V& v, H& h, unsigned hash_type, uint64_t tile_id) {
  auto scope = v.scope(Name("decoded_atlas_tile_hash", tile_id), "ISO/IEC 23090-5 F.2.12.4");
  return sei_detail::hash_value(v, hash_type, "daih_atlas_tile_md5", "daih_atlas_tile_crc",
                                "daih_atlas_tile_checksum", static_cast<int64_t>(tile_id),
                                h.daih_atlas_tile_md5, h.daih_atlas_tile_crc,
                                h.daih_atlas_tile_checksum);
}

template <class V, class H>
Status decoded_atlas_tile_b2p_hash(V& v, H& h, unsigned hash_type, uint64_t tile_id) {
  auto scope = v.scope(Name("decoded_atlas_tile_b2p_hash", tile_id), "ISO/IEC 23090-5 F.2.12.5");
  return sei_detail::hash_value(v, hash_type, "daih_atlas_tile_b2p_md5", "daih_atlas_tile_b2p_crc",
                                "daih_atlas_tile_b2p_checksum", static_cast<int64_t>(tile_id),
                                h.daih_atlas_tile_b2p_md5, h.daih_atlas_tile_b2p_crc,
                                h.daih_atlas_tile_b2p_checksum);
}

template <class V, class S>
Status decoded_atlas_information_hash(V& v, S& s) {
  auto scope = v.scope("decoded_atlas_information_hash", "ISO/IEC 23090-5 F.2.12");
  TRY(v.u(1, "daih_cancel_flag", s.daih_cancel_flag));
  if (s.daih_cancel_flag) return {};
  TRY(v.u(1, "daih_persistence_flag", s.daih_persistence_flag));
  TRY(v.u(8, "daih_hash_type", s.daih_hash_type));
  if (s.daih_hash_type > 2)
    v.diagnose(Severity::warning, "reserved-value",
               "daih_hash_type " + std::to_string(s.daih_hash_type) +
                   " is reserved: no hash value is read");
  TRY(v.u(1, "daih_decoded_high_level_hash_present_flag",
          s.daih_decoded_high_level_hash_present_flag));
  TRY(v.u(1, "daih_decoded_atlas_hash_present_flag", s.daih_decoded_atlas_hash_present_flag));
  TRY(v.u(1, "daih_decoded_atlas_b2p_hash_present_flag",
          s.daih_decoded_atlas_b2p_hash_present_flag));
  TRY(v.u(1, "daih_decoded_atlas_tiles_hash_present_flag",
          s.daih_decoded_atlas_tiles_hash_present_flag));
  TRY(v.u(1, "daih_decoded_atlas_tiles_b2p_hash_present_flag",
          s.daih_decoded_atlas_tiles_b2p_hash_present_flag));
  TRY(v.reserved(1, "daih_reserved_zero_1bit", s.daih_reserved_zero_1bit));
  const unsigned type = s.daih_hash_type;
  if (s.daih_decoded_high_level_hash_present_flag)
    TRY(decoded_high_level_hash(v, s.high_level, type));
  if (s.daih_decoded_atlas_hash_present_flag) TRY(decoded_atlas_hash(v, s.atlas, type));
  if (s.daih_decoded_atlas_b2p_hash_present_flag) TRY(decoded_atlas_b2p_hash(v, s.atlas_b2p, type));
  const bool tiles = s.daih_decoded_atlas_tiles_hash_present_flag;
  const bool tiles_b2p = s.daih_decoded_atlas_tiles_b2p_hash_present_flag;
  if (!tiles && !tiles_b2p) return {};
  TRY(v.ue("daih_num_tiles_minus1", s.daih_num_tiles_minus1));
  TRY(v.ue("daih_tile_id_len_minus1", s.daih_tile_id_len_minus1));
  const uint64_t count = uint64_t{s.daih_num_tiles_minus1} + 1;
  const uint64_t id_bits = uint64_t{s.daih_tile_id_len_minus1} + 1;
  TRY(v.resize(s.daih_tile_id, count, id_bits, "daih_num_tiles_minus1"));
  for (uint64_t t = 0; t < count; ++t)
    TRY(sei_detail::u_v(v, id_bits, Name("daih_tile_id", t), s.daih_tile_id[t]));
  TRY(v.byte_alignment());
  const unsigned hash_bits = type == 0 ? 128 : type == 1 ? 16 : type == 2 ? 32 : 0;
  TRY(v.resize(s.tiles, tiles ? count : 0, hash_bits, "daih_num_tiles_minus1"));
  TRY(v.resize(s.tiles_b2p, tiles_b2p ? count : 0, hash_bits, "daih_num_tiles_minus1"));
  for (uint64_t t = 0; t < count; ++t) {
    const uint64_t j = s.daih_tile_id[t];
    if (tiles) TRY(decoded_atlas_tile_hash(v, s.tiles[t], type, j));
    if (tiles_b2p) TRY(decoded_atlas_tile_b2p_hash(v, s.tiles_b2p[t], type, j));
  }
  return {};
}

template Status decoded_atlas_information_hash(Measurer&, const DecodedAtlasInformationHash&);
template Status decoded_atlas_information_hash(Reader&, DecodedAtlasInformationHash&);
template Status decoded_atlas_information_hash(Writer&, const DecodedAtlasInformationHash&);
template Status decoded_atlas_tile_hash(Measurer&, const DecodedAtlasTileHash&, unsigned int,
                                        uint64_t);
template Status decoded_atlas_tile_hash(Reader&, DecodedAtlasTileHash&, unsigned int, uint64_t);
template Status decoded_atlas_tile_hash(Writer&, const DecodedAtlasTileHash&, unsigned int,
                                        uint64_t);

}  // namespace v3c
