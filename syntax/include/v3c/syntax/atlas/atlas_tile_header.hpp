// atlas_tile_header (ISO/IEC 23090-5 8.3.6.11), with the V-DMC attribute tiles counted in the
// tile id length (ISO/IEC 23090-29).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/afps.hpp"
#include "v3c/syntax/atlas/asps.hpp"
#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/atlas/ref_list_struct.hpp"
#include "v3c/syntax/parameter_set_lookup.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

enum AtlasTileType : uint8_t {
  P_TILE = 0,
  I_TILE = 1,
  SKIP_TILE = 2,
  P_TILE_ATTR = 3,
  I_TILE_ATTR = 4,
  SKIP_TILE_ATTR = 5,
};
const char* atlas_tile_type_name(uint64_t t);

struct AtlasTileHeader {
  bool ath_no_output_of_prior_atlas_frames_flag = false;
  uint32_t ath_atlas_frame_parameter_set_id = 0;
  uint32_t ath_atlas_adaptation_parameter_set_id = 0;
  uint32_t ath_id = 0;
  uint32_t ath_type = 0;
  bool ath_atlas_output_flag = false;
  uint32_t ath_atlas_frm_order_cnt_lsb = 0;
  bool ath_ref_atlas_frame_list_asps_flag = false;
  uint32_t ath_ref_atlas_frame_list_idx = 0;
  RefListStruct ref_list;  // when not taken from the ASPS
  std::vector<uint8_t> ath_additional_afoc_lsb_present_flag;
  std::vector<uint32_t> ath_additional_afoc_lsb_val;
  uint8_t ath_pos_min_d_quantizer = 0;
  uint8_t ath_pos_delta_max_d_quantizer = 0;
  uint8_t ath_patch_size_x_info_quantizer = 0;
  uint8_t ath_patch_size_y_info_quantizer = 0;
  uint32_t ath_raw_3d_offset_axis_bit_count_minus1 = 0;
  bool ath_num_ref_idx_active_override_flag = false;
  uint32_t ath_num_ref_idx_active_minus1 = 0;

  bool is_skip() const { return ath_type == SKIP_TILE || ath_type == SKIP_TILE_ATTR; }
  const RefListStruct& active_ref_list(const AtlasSequenceParameterSet& asps) const {
    if (ath_ref_atlas_frame_list_asps_flag && ath_ref_atlas_frame_list_idx < asps.ref_lists.size())
      return asps.ref_lists[ath_ref_atlas_frame_list_idx];
    return ref_list;
  }
};

// The bits of ath_id: the longest tile id of the frame's tiles and of its attribute tiles.
inline unsigned tile_id_bits(const AtlasFrameParameterSet& afps) {
  const TileLayout& t = afps.tiles;
  unsigned bits =
      t.signalled_tile_id_flag ? t.signalled_tile_id_length_minus1 + 1 : ceil_log2(t.tile_count());
  uint32_t start_id = t.max_tile_id() + 1;
  if (afps.afps_vdmc_extension_present_flag) {
    for (const TileLayout& a : afps.vdmc.attribute_tiles) {
      const unsigned b = a.signalled_tile_id_flag ? a.signalled_tile_id_length_minus1 + 1
                                                  : ceil_log2(uint64_t{a.tile_count()} + start_id);
      bits = std::max(bits, b);
      start_id = a.max_tile_id() + 1;
    }
  }
  return bits;
}

// `find_afps(id)` and `find_asps(id)` give the parameter sets received so far (or nullptr); the
// ones the header activates are returned in `asps_out` and `afps_out`.
template <class V, class H>
Status atlas_tile_header(V& v, H& h, unsigned nal_unit_type,
                         ParameterSetLookup<AtlasSequenceParameterSet> find_asps,
                         ParameterSetLookup<AtlasFrameParameterSet> find_afps,
                         const AtlasSequenceParameterSet*& asps_out,
                         const AtlasFrameParameterSet*& afps_out);

}  // namespace v3c
