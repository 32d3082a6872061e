// The descriptors of hevc_slice_segment_header.hpp and their instantiations.
#include "v3c/syntax/video/hevc_slice_segment_header.hpp"

#include <string>

#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/video/hevc_nal_unit_types.hpp"

namespace v3c {

namespace {

// 7.3.6.2; `entry_bits`: Ceil(Log2(NumPicTotalCurr)).
template <class V, class S>
Status ref_pic_lists_modification(V& v, S& s, unsigned entry_bits) {
  auto scope = v.scope("ref_pic_lists_modification", "ITU-T H.265 7.3.6.2");
  for (unsigned list = 0; list < (s.slice_type == HEVC_SLICE_B ? 2u : 1u); ++list) {
    const char* flag =
        list == 0 ? "ref_pic_list_modification_flag_l0" : "ref_pic_list_modification_flag_l1";
    TRY(v.u(1, flag, s.ref_pic_list_modification_flag[list]));
    if (!s.ref_pic_list_modification_flag[list]) continue;
    const uint64_t n = uint64_t{s.num_ref_idx_active_minus1[list]} + 1;
    TRY(v.resize(s.list_entry[list], n, entry_bits, "num_ref_idx_active_minus1"));
    for (uint64_t i = 0; i < n; ++i)
      TRY(v.u(entry_bits, Name(list == 0 ? "list_entry_l0" : "list_entry_l1", i),
              s.list_entry[list][i]));
  }
  return {};
}

// 7.3.6.3. Every reference picture is taken to differ from the current one (the condition on
// pic_layer_id and PicOrderCnt): only a current-picture reference (SCC) makes them equal, which
// the caller refuses.
template <class V, class T>
Status pred_weight_table(V& v, T& t, unsigned slice_type, const std::array<uint32_t, 2>& active,
                         unsigned chroma_array_type) {
  auto scope = v.scope("pred_weight_table", "ITU-T H.265 7.3.6.3");
  TRY(v.ue("luma_log2_weight_denom", t.luma_log2_weight_denom));
  if (t.luma_log2_weight_denom > 7) return v.fail("luma_log2_weight_denom shall be in 0..7");
  if (chroma_array_type != 0) {
    TRY(v.se("delta_chroma_log2_weight_denom", t.delta_chroma_log2_weight_denom));
    const int chroma = int(t.luma_log2_weight_denom) + t.delta_chroma_log2_weight_denom;
    if (chroma < 0 || chroma > 7) return v.fail("ChromaLog2WeightDenom shall be in 0..7");
  }
  for (unsigned list = 0; list < (slice_type == HEVC_SLICE_B ? 2u : 1u); ++list) {
    const bool l0 = list == 0;
    const uint64_t n = uint64_t{active[list]} + 1;
    auto& weights = t.lists[list];
    TRY(v.resize(weights, n, 1, "num_ref_idx_active_minus1"));
    for (uint64_t i = 0; i < n; ++i)
      TRY(v.u(1, Name(l0 ? "luma_weight_l0_flag" : "luma_weight_l1_flag", i),
              weights[i].luma_weight_flag));
    if (chroma_array_type != 0)
      for (uint64_t i = 0; i < n; ++i)
        TRY(v.u(1, Name(l0 ? "chroma_weight_l0_flag" : "chroma_weight_l1_flag", i),
                weights[i].chroma_weight_flag));
    for (uint64_t i = 0; i < n; ++i) {
      auto& w = weights[i];
      if (w.luma_weight_flag) {
        TRY(v.se(Name(l0 ? "delta_luma_weight_l0" : "delta_luma_weight_l1", i),
                 w.delta_luma_weight));
        TRY(v.se(Name(l0 ? "luma_offset_l0" : "luma_offset_l1", i), w.luma_offset));
      }
      if (!w.chroma_weight_flag) continue;
      for (unsigned j = 0; j < 2; ++j) {
        TRY(v.se(Name(l0 ? "delta_chroma_weight_l0" : "delta_chroma_weight_l1", i, j),
                 w.delta_chroma_weight[j]));
        TRY(v.se(Name(l0 ? "delta_chroma_offset_l0" : "delta_chroma_offset_l1", i, j),
                 w.delta_chroma_offset[j]));
      }
    }
  }
  return {};
}

// NumPicTotalCurr (7-55) of the slice's reference picture set.
template <class S>
unsigned num_pic_total_curr(const S& s, const HevcSps& sps, const HevcPps& pps,
                            const HevcRpsDeltas& rps) {
  unsigned n = rps.num_used();
  for (size_t i = 0; i < s.long_term.size(); ++i) {
    if (i < s.num_long_term_sps) {
      const uint32_t k = s.long_term[i].lt_idx_sps;
      n += k < sps.used_by_curr_pic_lt_sps_flag.size() && sps.used_by_curr_pic_lt_sps_flag[k];
    } else {
      n += s.long_term[i].used_by_curr_pic_lt_flag;
    }
  }
  if (pps.pps_scc_extension_flag && pps.scc.pps_curr_pic_ref_enabled_flag) ++n;
  return n;
}

}  // namespace

template <class V, class S>
Status hevc_slice_segment_header(V& v, S& s, unsigned nal_unit_type, const HevcPpsLookup& sets,
                                 bool full) {
  auto scope = v.scope("slice_segment_header", "ITU-T H.265 7.3.6.1");
  TRY(v.u(1, "first_slice_segment_in_pic_flag", s.first_slice_segment_in_pic_flag));
  if (!full && !s.first_slice_segment_in_pic_flag) return {};
  if (is_hevc_irap(nal_unit_type))
    TRY(v.u(1, "no_output_of_prior_pics_flag", s.no_output_of_prior_pics_flag));
  TRY(v.ue("slice_pic_parameter_set_id", s.slice_pic_parameter_set_id));
  if (s.slice_pic_parameter_set_id > 63)
    return v.fail("slice_pic_parameter_set_id " + std::to_string(s.slice_pic_parameter_set_id) +
                  " shall be in 0..63");
  const HevcSliceParameterSets found = sets(s.slice_pic_parameter_set_id);
  if (!found.pps)
    return v.fail("slice_pic_parameter_set_id " + std::to_string(s.slice_pic_parameter_set_id) +
                  " refers to a PPS that has not been received");
  const HevcPps& pps = *found.pps;
  if (!found.sps)
    return v.fail("the PPS " + std::to_string(s.slice_pic_parameter_set_id) + " refers to SPS " +
                  std::to_string(pps.pps_seq_parameter_set_id) + ", which has not been received");
  const HevcSps& sps = *found.sps;
  if (!s.first_slice_segment_in_pic_flag) {
    if (pps.dependent_slice_segments_enabled_flag)
      TRY(v.u(1, "dependent_slice_segment_flag", s.dependent_slice_segment_flag));
    const uint64_t ctbs = sps.pic_size_in_ctbs();
    TRY(v.u(ceil_log2(ctbs), "slice_segment_address", s.slice_segment_address));
    if (s.slice_segment_address >= ctbs)
      return v.fail("slice_segment_address shall be less than PicSizeInCtbsY");
  }
  if (!s.dependent_slice_segment_flag) {
    TRY(v.resize(s.slice_reserved_flag, pps.num_extra_slice_header_bits, 1,
                 "num_extra_slice_header_bits"));
    for (unsigned i = 0; i < pps.num_extra_slice_header_bits; ++i)
      TRY(v.u(1, Name("slice_reserved_flag", i), s.slice_reserved_flag[i]));
    TRY(v.ue("slice_type", s.slice_type, hevc_slice_type_name));
    if (s.slice_type > 2) return v.fail("slice_type shall be 0 (B), 1 (P) or 2 (I)");
    if (pps.output_flag_present_flag) TRY(v.u(1, "pic_output_flag", s.pic_output_flag));
    if (sps.separate_colour_plane_flag) TRY(v.u(2, "colour_plane_id", s.colour_plane_id));
    const unsigned poc_bits = sps.log2_max_pic_order_cnt_lsb_minus4 + 4;
    const HevcRpsDeltas* rps = nullptr;
    std::vector<HevcRpsDeltas> deltas;  // the SPS's sets, then the slice's own
    if (!is_hevc_idr(nal_unit_type)) {
      TRY(v.u(poc_bits, "slice_pic_order_cnt_lsb", s.slice_pic_order_cnt_lsb));
      if (!full) return {};
      TRY(v.u(1, "short_term_ref_pic_set_sps_flag", s.short_term_ref_pic_set_sps_flag));
      const unsigned sets_in_sps = sps.num_short_term_ref_pic_sets;
      if (sps.rps_deltas.size() != sets_in_sps)
        return v.fail("the SPS's reference picture sets are not known");
      if (!s.short_term_ref_pic_set_sps_flag) {
        deltas = sps.rps_deltas;
        TRY(hevc_st_ref_pic_set(v, s.st_ref_pic_set, sets_in_sps, sets_in_sps, deltas));
        rps = &deltas.back();
      } else {
        if (sets_in_sps == 0)
          return v.fail("short_term_ref_pic_set_sps_flag is 1, the SPS has no set to use");
        if (sets_in_sps > 1)
          TRY(v.u(ceil_log2(sets_in_sps), "short_term_ref_pic_set_idx",
                  s.short_term_ref_pic_set_idx));
        if (s.short_term_ref_pic_set_idx >= sets_in_sps)
          return v.fail(
              "short_term_ref_pic_set_idx shall be less than num_short_term_ref_pic_sets");
        rps = &sps.rps_deltas[s.short_term_ref_pic_set_idx];
      }
      if (sps.long_term_ref_pics_present_flag) {
        if (sps.num_long_term_ref_pics_sps > 0) {
          TRY(v.ue("num_long_term_sps", s.num_long_term_sps));
          if (s.num_long_term_sps > sps.num_long_term_ref_pics_sps)
            return v.fail("num_long_term_sps shall be at most num_long_term_ref_pics_sps");
        }
        TRY(v.ue("num_long_term_pics", s.num_long_term_pics));
        const uint64_t lt = uint64_t{s.num_long_term_sps} + s.num_long_term_pics;
        if (lt > kHevcMaxRpsPictures) return v.fail("more than 16 long-term pictures");
        TRY(v.resize(s.long_term, lt, 1, "num_long_term_sps + num_long_term_pics"));
        for (uint64_t i = 0; i < lt; ++i) {
          auto& p = s.long_term[i];
          if (i < s.num_long_term_sps) {
            if (sps.num_long_term_ref_pics_sps > 1)
              TRY(v.u(ceil_log2(sps.num_long_term_ref_pics_sps), Name("lt_idx_sps", i),
                      p.lt_idx_sps));
          } else {
            TRY(v.u(poc_bits, Name("poc_lsb_lt", i), p.poc_lsb_lt));
            TRY(v.u(1, Name("used_by_curr_pic_lt_flag", i), p.used_by_curr_pic_lt_flag));
          }
          TRY(v.u(1, Name("delta_poc_msb_present_flag", i), p.delta_poc_msb_present_flag));
          if (p.delta_poc_msb_present_flag)
            TRY(v.ue(Name("delta_poc_msb_cycle_lt", i), p.delta_poc_msb_cycle_lt));
        }
      }
      if (sps.sps_temporal_mvp_enabled_flag)
        TRY(v.u(1, "slice_temporal_mvp_enabled_flag", s.slice_temporal_mvp_enabled_flag));
    } else if (!full) {
      return {};
    }
    const unsigned chroma_array_type = sps.chroma_array_type();
    if (sps.sample_adaptive_offset_enabled_flag) {
      TRY(v.u(1, "slice_sao_luma_flag", s.slice_sao_luma_flag));
      if (chroma_array_type != 0) TRY(v.u(1, "slice_sao_chroma_flag", s.slice_sao_chroma_flag));
    }
    if (s.slice_type == HEVC_SLICE_P || s.slice_type == HEVC_SLICE_B) {
      const bool b = s.slice_type == HEVC_SLICE_B;
      TRY(v.u(1, "num_ref_idx_active_override_flag", s.num_ref_idx_active_override_flag));
      if (s.num_ref_idx_active_override_flag) {
        TRY(v.ue("num_ref_idx_l0_active_minus1", s.num_ref_idx_active_minus1[0]));
        if (b) TRY(v.ue("num_ref_idx_l1_active_minus1", s.num_ref_idx_active_minus1[1]));
        if (s.num_ref_idx_active_minus1[0] > 14 || s.num_ref_idx_active_minus1[1] > 14)
          return v.fail("num_ref_idx_l0_active_minus1 and _l1_ shall be in 0..14");
      } else {
        TRY(v.infer("num_ref_idx_l0_active_minus1", s.num_ref_idx_active_minus1[0],
                    pps.num_ref_idx_l0_default_active_minus1));
        if (b)
          TRY(v.infer("num_ref_idx_l1_active_minus1", s.num_ref_idx_active_minus1[1],
                      pps.num_ref_idx_l1_default_active_minus1));
      }
      const unsigned total = rps ? num_pic_total_curr(s, sps, pps, *rps) : 0;
      if (pps.lists_modification_present_flag && total > 1)
        TRY(ref_pic_lists_modification(v, s, ceil_log2(total)));
      if (b) TRY(v.u(1, "mvd_l1_zero_flag", s.mvd_l1_zero_flag));
      if (pps.cabac_init_present_flag) TRY(v.u(1, "cabac_init_flag", s.cabac_init_flag));
      if (s.slice_temporal_mvp_enabled_flag) {
        if (b) TRY(v.u(1, "collocated_from_l0_flag", s.collocated_from_l0_flag));
        if ((s.collocated_from_l0_flag && s.num_ref_idx_active_minus1[0] > 0) ||
            (!s.collocated_from_l0_flag && s.num_ref_idx_active_minus1[1] > 0))
          TRY(v.ue("collocated_ref_idx", s.collocated_ref_idx));
      }
      if ((pps.weighted_pred_flag && s.slice_type == HEVC_SLICE_P) ||
          (pps.weighted_bipred_flag && b)) {
        if (pps.pps_scc_extension_flag && pps.scc.pps_curr_pic_ref_enabled_flag)
          return v.fail(
              "not supported: pred_weight_table with the current picture as a "
              "reference (SCC): which entries are coded depends on the decoded lists");
        TRY(pred_weight_table(v, s.pred_weight_table, s.slice_type, s.num_ref_idx_active_minus1,
                              chroma_array_type));
      }
      TRY(v.ue("five_minus_max_num_merge_cand", s.five_minus_max_num_merge_cand));
      if (s.five_minus_max_num_merge_cand > 4)
        return v.fail("five_minus_max_num_merge_cand shall be in 0..4");
      if (sps.sps_scc_extension_flag && sps.scc.motion_vector_resolution_control_idc == 2)
        TRY(v.u(1, "use_integer_mv_flag", s.use_integer_mv_flag));
    }
    TRY(v.se("slice_qp_delta", s.slice_qp_delta));
    if (pps.pps_slice_chroma_qp_offsets_present_flag) {
      TRY(v.se("slice_cb_qp_offset", s.slice_cb_qp_offset));
      TRY(v.se("slice_cr_qp_offset", s.slice_cr_qp_offset));
    }
    if (pps.pps_scc_extension_flag && pps.scc.pps_slice_act_qp_offsets_present_flag) {
      TRY(v.se("slice_act_y_qp_offset", s.slice_act_y_qp_offset));
      TRY(v.se("slice_act_cb_qp_offset", s.slice_act_cb_qp_offset));
      TRY(v.se("slice_act_cr_qp_offset", s.slice_act_cr_qp_offset));
    }
    if (pps.pps_range_extension_flag && pps.range.chroma_qp_offset_list_enabled_flag)
      TRY(v.u(1, "cu_chroma_qp_offset_enabled_flag", s.cu_chroma_qp_offset_enabled_flag));
    if (pps.deblocking_filter_override_enabled_flag)
      TRY(v.u(1, "deblocking_filter_override_flag", s.deblocking_filter_override_flag));
    if (s.deblocking_filter_override_flag) {
      TRY(v.u(1, "slice_deblocking_filter_disabled_flag", s.slice_deblocking_filter_disabled_flag));
      if (!s.slice_deblocking_filter_disabled_flag) {
        TRY(v.se("slice_beta_offset_div2", s.slice_beta_offset_div2));
        TRY(v.se("slice_tc_offset_div2", s.slice_tc_offset_div2));
      }
    } else {
      TRY(v.infer("slice_deblocking_filter_disabled_flag", s.slice_deblocking_filter_disabled_flag,
                  pps.pps_deblocking_filter_disabled_flag));
    }
    if (pps.pps_loop_filter_across_slices_enabled_flag &&
        (s.slice_sao_luma_flag || s.slice_sao_chroma_flag ||
         !s.slice_deblocking_filter_disabled_flag))
      TRY(v.u(1, "slice_loop_filter_across_slices_enabled_flag",
              s.slice_loop_filter_across_slices_enabled_flag));
  }
  if (pps.tiles_enabled_flag || pps.entropy_coding_sync_enabled_flag) {
    TRY(v.ue("num_entry_point_offsets", s.num_entry_point_offsets));
    if (s.num_entry_point_offsets > 0) {
      TRY(v.ue("offset_len_minus1", s.offset_len_minus1));
      if (s.offset_len_minus1 > 31) return v.fail("offset_len_minus1 shall be in 0..31");
      const unsigned bits = s.offset_len_minus1 + 1;
      TRY(v.resize(s.entry_point_offset_minus1, s.num_entry_point_offsets, bits,
                   "num_entry_point_offsets"));
      for (uint32_t i = 0; i < s.num_entry_point_offsets; ++i)
        TRY(v.u(bits, Name("entry_point_offset_minus1", i), s.entry_point_offset_minus1[i]));
    }
  }
  if (pps.slice_segment_header_extension_present_flag) {
    TRY(v.ue("slice_segment_header_extension_length", s.slice_segment_header_extension_length));
    if (s.slice_segment_header_extension_length > 256)
      return v.fail("slice_segment_header_extension_length shall be in 0..256");
    TRY(v.resize(s.slice_segment_header_extension_data_byte,
                 s.slice_segment_header_extension_length, 8,
                 "slice_segment_header_extension_length"));
    for (uint32_t i = 0; i < s.slice_segment_header_extension_length; ++i)
      TRY(v.u(8, Name("slice_segment_header_extension_data_byte", i),
              s.slice_segment_header_extension_data_byte[i]));
  }
  return v.byte_alignment();
}

const char* hevc_slice_type_name(uint64_t slice_type) {
  switch (slice_type) {
    case HEVC_SLICE_B:
      return "B";
    case HEVC_SLICE_P:
      return "P";
    case HEVC_SLICE_I:
      return "I";
    default:
      return nullptr;
  }
}

template Status hevc_slice_segment_header(Measurer&, HevcSliceSegmentHeader&, unsigned,
                                          const HevcPpsLookup&, bool);
template Status hevc_slice_segment_header(Reader&, HevcSliceSegmentHeader&, unsigned,
                                          const HevcPpsLookup&, bool);
template Status hevc_slice_segment_header(Writer&, HevcSliceSegmentHeader&, unsigned,
                                          const HevcPpsLookup&, bool);
template Status hevc_slice_segment_header(Writer&, const HevcSliceSegmentHeader&, unsigned,
                                          const HevcPpsLookup&, bool);

}  // namespace v3c
