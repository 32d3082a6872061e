// The descriptors of displacement_header.hpp and their instantiations.
#include "v3c/syntax/displacement/displacement_header.hpp"

namespace v3c {

template <class V, class O>
Status displ_iq_offset(V& v, O& o, unsigned i, unsigned j, unsigned k) {
  TRY(v.u(1, Name("dh_iq_offset_sign", i, j, k), o.dh_iq_offset_sign));
  TRY(v.se(Name("dh_iq_offset_first_precision", i, j, k), o.dh_iq_offset_first_precision));
  TRY(v.se(Name("dh_iq_offset_second_precision", i, j, k), o.dh_iq_offset_second_precision));
  return {};
}

// The per-LoD part: vertex counts and subblock splits, quantization, inverse quantization offsets.
template <class V, class H>
Status displacement_header_lods(V& v, H& h, const DisplSequenceParameterSet& dsps) {
  const unsigned lods = h.lod_count();
  TRY(v.resize(h.dh_vertex_count_lod, lods, 2, "levels of detail"));
  TRY(v.resize(h.dh_lod_split_flag, lods, 0, "levels of detail"));
  TRY(v.resize(h.dh_num_subblock_lod_minus1, lods, 0, "levels of detail"));
  for (unsigned i = 0; i < lods; ++i) {
    TRY(v.ue(Name("dh_vertex_count_lod", i), h.dh_vertex_count_lod[i]));
    TRY(v.u(1, Name("dh_lod_split_flag", i), h.dh_lod_split_flag[i]));
    if (h.dh_lod_split_flag[i]) {
      TRY(v.u(8, Name("dh_num_subblock_lod_minus1", i), h.dh_num_subblock_lod_minus1[i]));
    } else {
      TRY(v.infer(Name("dh_num_subblock_lod_minus1", i), h.dh_num_subblock_lod_minus1[i], 0));
    }
  }
  const unsigned components = dsps.components();
  if (h.dh_quantization_override_flag)
    TRY(displ_quantization_parameters(v, h.quantization, lods, components));
  if (!dsps.dsps_inverse_quantization_offset_present_flag) return {};
  TRY(v.u(1, "dh_iq_offset_flag", h.dh_iq_offset_flag));
  if (!h.dh_iq_offset_flag) return {};
  TRY(v.resize(h.iq_offsets, lods, 3 * components * 3, "levels of detail"));
  for (unsigned i = 0; i < lods; ++i) {
    TRY(v.resize(h.iq_offsets[i], components, 9, "components"));
    for (unsigned j = 0; j < components; ++j)
      for (unsigned k = 0; k < 3; ++k) TRY(displ_iq_offset(v, h.iq_offsets[i][j][k], i, j, k));
  }
  return {};
}

template <class V, class H>
Status displacement_header(V& v, H& h, unsigned nal_unit_type,
                           ParameterSetLookup<DisplSequenceParameterSet> find_dsps,
                           ParameterSetLookup<DisplFrameParameterSet> find_dfps,
                           DisplacementActiveSets& active) {
  auto scope = v.scope("displacement_header", "ISO/IEC 23090-29 J.7.1.2");
  if (is_irap_nal_unit(nal_unit_type))
    TRY(v.u(1, "dh_no_output_of_prior_displ_frames_flag",
            h.dh_no_output_of_prior_displ_frames_flag));
  TRY(v.ue("dh_displ_frame_parameter_set_id", h.dh_displ_frame_parameter_set_id));
  active.dfps = find_dfps(h.dh_displ_frame_parameter_set_id);
  if (!active.dfps)
    return v.fail("missing-parameter-set",
                  "dh_displ_frame_parameter_set_id " +
                      std::to_string(h.dh_displ_frame_parameter_set_id) +
                      " names no displacement frame parameter set received before");
  const DisplFrameParameterSet& dfps = *active.dfps;
  active.dsps = find_dsps(dfps.dfps_displ_sequence_parameter_set_id);
  if (!active.dsps)
    return v.fail("missing-parameter-set",
                  "the displacement frame parameter set names displacement sequence "
                  "parameter set " +
                      std::to_string(dfps.dfps_displ_sequence_parameter_set_id) +
                      ", which was not received");
  const DisplSequenceParameterSet& dsps = *active.dsps;

  const uint64_t id_bits = dfps.information.id_bits();
  if (id_bits > 32) return v.fail("dh_displ_id longer than 32 bits");
  if (id_bits) {
    TRY(v.u(static_cast<unsigned>(id_bits), "dh_displ_id", h.dh_displ_id));
  } else {
    TRY(v.infer("dh_displ_id", h.dh_displ_id, 0));
  }
  TRY(v.ue("dh_type", h.dh_type, names::displacement_type));
  if (h.dh_type > kNoDataDispl) {
    v.diagnose(Severity::error, "reserved-value",
               "dh_type " + std::to_string(h.dh_type) + " is reserved");
    return v.fail("dh_type " + std::to_string(h.dh_type) +
                  " is reserved: its displacement data unit cannot be read");
  }
  if (dfps.dfps_output_flag_present_flag)
    TRY(v.u(1, "dh_displ_output_flag", h.dh_displ_output_flag));
  TRY(v.u(dsps.dfoc_bits(), "dh_displ_frm_order_cnt_lsb", h.dh_displ_frm_order_cnt_lsb));

  const uint32_t lists = dsps.dsps_num_ref_displ_frame_lists_in_dsps;
  if (lists > 0) {
    TRY(v.u(1, "dh_ref_displ_frame_list_dsps_flag", h.dh_ref_displ_frame_list_dsps_flag));
  } else {
    TRY(v.infer("dh_ref_displ_frame_list_dsps_flag", h.dh_ref_displ_frame_list_dsps_flag, 0));
  }
  if (!h.dh_ref_displ_frame_list_dsps_flag) {
    TRY(displ_ref_list_struct(v, h.ref_list, lists, dsps.dsps_long_term_ref_displ_frames_flag,
                              dsps.dfoc_bits()));
  } else if (lists > 1) {
    TRY(v.u(ceil_log2(lists), "dh_ref_displ_frame_list_idx", h.dh_ref_displ_frame_list_idx));
    if (h.dh_ref_displ_frame_list_idx >= lists)
      return v.fail("dh_ref_displ_frame_list_idx " + std::to_string(h.dh_ref_displ_frame_list_idx) +
                    " names no list of the " + std::to_string(lists) + " in the DSPS");
  } else {
    TRY(v.infer("dh_ref_displ_frame_list_idx", h.dh_ref_displ_frame_list_idx, 0));
  }
  const DisplRefListStruct& refs = h.dh_ref_displ_frame_list_dsps_flag
                                       ? dsps.ref_lists[h.dh_ref_displ_frame_list_idx]
                                       : h.ref_list;
  const size_t long_term = refs.long_term_entries();
  TRY(v.resize(h.dh_additional_dfoc_lsb_present_flag, long_term, 1, "NumLtrDisplFrmEntries"));
  TRY(v.resize(h.dh_additional_dfoc_lsb_val, long_term, 0, "NumLtrDisplFrmEntries"));
  for (size_t j = 0; j < long_term; ++j) {
    TRY(v.u(1, Name("dh_additional_dfoc_lsb_present_flag", j),
            h.dh_additional_dfoc_lsb_present_flag[j]));
    if (h.dh_additional_dfoc_lsb_present_flag[j])
      TRY(v.u(dfps.dfps_additional_lt_dfoc_lsb_len, Name("dh_additional_dfoc_lsb_val", j),
              h.dh_additional_dfoc_lsb_val[j]));
  }

  TRY(v.u(1, "dh_parameters_override_flag", h.dh_parameters_override_flag));
  if (h.dh_parameters_override_flag) {
    TRY(v.u(1, "dh_subdivision_override_flag", h.dh_subdivision_override_flag));
    TRY(v.u(1, "dh_quantization_override_flag", h.dh_quantization_override_flag));
  } else {
    TRY(v.infer("dh_subdivision_override_flag", h.dh_subdivision_override_flag, 0));
    TRY(v.infer("dh_quantization_override_flag", h.dh_quantization_override_flag, 0));
  }
  if (h.dh_subdivision_override_flag) {
    TRY(v.u(3, "dh_subdivision_iteration_count", h.dh_subdivision_iteration_count));
  } else {
    TRY(v.infer("dh_subdivision_iteration_count", h.dh_subdivision_iteration_count,
                dfps.dfps_subdivision_iteration_count));
  }
  TRY(displacement_header_lods(v, h, dsps));

  if (h.dh_type == kPDispl) {
    if (refs.num_ref_entries > 1) {
      TRY(v.u(1, "dh_num_ref_idx_active_override_flag", h.dh_num_ref_idx_active_override_flag));
      if (h.dh_num_ref_idx_active_override_flag)
        TRY(v.ue("dh_num_ref_idx_active_minus1", h.dh_num_ref_idx_active_minus1));
    }
    TRY(v.u(1, "dh_layer_inter_disable_flag", h.dh_layer_inter_disable_flag));
    if (!h.dh_layer_inter_disable_flag) {
      TRY(v.resize(h.dh_lod_inter_flag, h.lod_count(), 1, "levels of detail"));
      for (size_t i = 0; i < h.dh_lod_inter_flag.size(); ++i)
        TRY(v.u(1, Name("dh_lod_inter_flag", i), h.dh_lod_inter_flag[i]));
    }
  }
  return v.byte_alignment();
}

template Status displacement_header(Measurer&, const DisplacementHeader&, unsigned int,
                                    ParameterSetLookup<DisplSequenceParameterSet>,
                                    ParameterSetLookup<DisplFrameParameterSet>,
                                    DisplacementActiveSets&);
template Status displacement_header(Reader&, DisplacementHeader&, unsigned int,
                                    ParameterSetLookup<DisplSequenceParameterSet>,
                                    ParameterSetLookup<DisplFrameParameterSet>,
                                    DisplacementActiveSets&);
template Status displacement_header(Writer&, DisplacementHeader&, unsigned int,
                                    ParameterSetLookup<DisplSequenceParameterSet>,
                                    ParameterSetLookup<DisplFrameParameterSet>,
                                    DisplacementActiveSets&);
template Status displacement_header(Writer&, const DisplacementHeader&, unsigned int,
                                    ParameterSetLookup<DisplSequenceParameterSet>,
                                    ParameterSetLookup<DisplFrameParameterSet>,
                                    DisplacementActiveSets&);

}  // namespace v3c
