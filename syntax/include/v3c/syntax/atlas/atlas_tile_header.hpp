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
template <class V, class H, class FindAsps, class FindAfps>
Status atlas_tile_header(V& v, H& h, unsigned nal_unit_type, FindAsps find_asps, FindAfps find_afps,
                         const AtlasSequenceParameterSet*& asps_out,
                         const AtlasFrameParameterSet*& afps_out) {
  auto scope = v.scope("atlas_tile_header", "ISO/IEC 23090-5 8.3.6.11");
  if (is_irap_nal_unit(nal_unit_type))
    TRY(v.u(1, "ath_no_output_of_prior_atlas_frames_flag",
            h.ath_no_output_of_prior_atlas_frames_flag));
  TRY(v.ue("ath_atlas_frame_parameter_set_id", h.ath_atlas_frame_parameter_set_id));
  afps_out = find_afps(h.ath_atlas_frame_parameter_set_id);
  if (!afps_out)
    return v.fail("missing-parameter-set",
                  "ath_atlas_frame_parameter_set_id " +
                      std::to_string(h.ath_atlas_frame_parameter_set_id) +
                      " names no atlas frame parameter set received before");
  const AtlasFrameParameterSet& afps = *afps_out;
  asps_out = find_asps(afps.afps_atlas_sequence_parameter_set_id);
  if (!asps_out)
    return v.fail("missing-parameter-set",
                  "the atlas frame parameter set names atlas sequence parameter set " +
                      std::to_string(afps.afps_atlas_sequence_parameter_set_id) +
                      ", which was not received");
  const AtlasSequenceParameterSet& asps = *asps_out;
  TRY(v.ue("ath_atlas_adaptation_parameter_set_id", h.ath_atlas_adaptation_parameter_set_id));
  const unsigned id_bits = tile_id_bits(afps);
  if (id_bits > 32) return v.fail("ath_id longer than 32 bits");
  if (id_bits) TRY(v.u(id_bits, "ath_id", h.ath_id));
  TRY(v.ue("ath_type", h.ath_type, atlas_tile_type_name));
  if (h.ath_type > SKIP_TILE_ATTR)
    v.diagnose(Severity::error, "reserved-tile-type",
               "ath_type " + std::to_string(h.ath_type) + " is reserved");
  if (afps.afps_output_flag_present_flag)
    TRY(v.u(1, "ath_atlas_output_flag", h.ath_atlas_output_flag));
  TRY(v.u(asps.afoc_lsb_bits(), "ath_atlas_frm_order_cnt_lsb", h.ath_atlas_frm_order_cnt_lsb));
  const uint32_t lists = asps.asps_num_ref_atlas_frame_lists_in_asps;
  if (lists > 0) {
    TRY(v.u(1, "ath_ref_atlas_frame_list_asps_flag", h.ath_ref_atlas_frame_list_asps_flag));
  } else {
    TRY(v.infer("ath_ref_atlas_frame_list_asps_flag", h.ath_ref_atlas_frame_list_asps_flag, 0));
  }
  if (!h.ath_ref_atlas_frame_list_asps_flag) {
    TRY(ref_list_struct(v, h.ref_list, lists, asps.asps_long_term_ref_atlas_frames_flag,
                        asps.afoc_lsb_bits()));
  } else if (lists > 1) {
    TRY(v.u(ceil_log2(lists), "ath_ref_atlas_frame_list_idx", h.ath_ref_atlas_frame_list_idx));
    if (h.ath_ref_atlas_frame_list_idx >= lists)
      return v.fail("ath_ref_atlas_frame_list_idx names no list of the ASPS");
  }
  const size_t long_term = h.active_ref_list(asps).long_term_entries();
  TRY(v.resize(h.ath_additional_afoc_lsb_present_flag, long_term, 1, "long-term entries"));
  TRY(v.resize(h.ath_additional_afoc_lsb_val, long_term, 0, "long-term entries"));
  for (size_t j = 0; j < long_term; ++j) {
    TRY(v.u(1, Name("ath_additional_afoc_lsb_present_flag", j),
            h.ath_additional_afoc_lsb_present_flag[j]));
    if (h.ath_additional_afoc_lsb_present_flag[j])
      TRY(v.u(afps.afps_additional_lt_afoc_lsb_len, Name("ath_additional_afoc_lsb_val", j),
              h.ath_additional_afoc_lsb_val[j]));
  }
  if (h.ath_type != SKIP_TILE) {
    if (asps.asps_normal_axis_limits_quantization_enabled_flag) {
      TRY(v.u(5, "ath_pos_min_d_quantizer", h.ath_pos_min_d_quantizer));
      if (asps.asps_normal_axis_max_delta_value_enabled_flag)
        TRY(v.u(5, "ath_pos_delta_max_d_quantizer", h.ath_pos_delta_max_d_quantizer));
    }
    if (asps.asps_patch_size_quantizer_present_flag) {
      TRY(v.u(3, "ath_patch_size_x_info_quantizer", h.ath_patch_size_x_info_quantizer));
      TRY(v.u(3, "ath_patch_size_y_info_quantizer", h.ath_patch_size_y_info_quantizer));
    } else {
      TRY(v.infer("ath_patch_size_x_info_quantizer", h.ath_patch_size_x_info_quantizer,
                  asps.asps_log2_patch_packing_block_size));
      TRY(v.infer("ath_patch_size_y_info_quantizer", h.ath_patch_size_y_info_quantizer,
                  asps.asps_log2_patch_packing_block_size));
    }
    if (afps.afps_raw_3d_offset_bit_count_explicit_mode_flag)
      TRY(v.u(floor_log2(asps.asps_geometry_3d_bit_depth_minus1 + 1u),
              "ath_raw_3d_offset_axis_bit_count_minus1",
              h.ath_raw_3d_offset_axis_bit_count_minus1));
    if (h.ath_type == P_TILE && h.active_ref_list(asps).num_ref_entries > 1) {
      TRY(v.u(1, "ath_num_ref_idx_active_override_flag", h.ath_num_ref_idx_active_override_flag));
      if (h.ath_num_ref_idx_active_override_flag)
        TRY(v.ue("ath_num_ref_idx_active_minus1", h.ath_num_ref_idx_active_minus1));
    }
  }
  return v.byte_alignment();
}

}  // namespace v3c
