// The descriptors of atlas_tile_header.hpp and their instantiations.
#include "v3c/syntax/atlas/atlas_tile_header.hpp"

namespace v3c {

template <class V, class H>
Status atlas_tile_header(V& v, H& h, unsigned nal_unit_type,
                         ParameterSetLookup<AtlasSequenceParameterSet> find_asps,
                         ParameterSetLookup<AtlasFrameParameterSet> find_afps,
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

template Status atlas_tile_header(Measurer&, const AtlasTileHeader&, unsigned int,
                                  ParameterSetLookup<AtlasSequenceParameterSet>,
                                  ParameterSetLookup<AtlasFrameParameterSet>,
                                  const AtlasSequenceParameterSet*&,
                                  const AtlasFrameParameterSet*&);
template Status atlas_tile_header(Reader&, AtlasTileHeader&, unsigned int,
                                  ParameterSetLookup<AtlasSequenceParameterSet>,
                                  ParameterSetLookup<AtlasFrameParameterSet>,
                                  const AtlasSequenceParameterSet*&,
                                  const AtlasFrameParameterSet*&);
template Status atlas_tile_header(Writer&, AtlasTileHeader&, unsigned int,
                                  ParameterSetLookup<AtlasSequenceParameterSet>,
                                  ParameterSetLookup<AtlasFrameParameterSet>,
                                  const AtlasSequenceParameterSet*&,
                                  const AtlasFrameParameterSet*&);
template Status atlas_tile_header(Writer&, const AtlasTileHeader&, unsigned int,
                                  ParameterSetLookup<AtlasSequenceParameterSet>,
                                  ParameterSetLookup<AtlasFrameParameterSet>,
                                  const AtlasSequenceParameterSet*&,
                                  const AtlasFrameParameterSet*&);

}  // namespace v3c
