// The descriptors of base_mesh_submesh_layer.hpp and their instantiations.
#include "v3c/syntax/basemesh/base_mesh_submesh_layer.hpp"

namespace v3c::base_mesh_detail {

// The bytes from here to the byte that holds the rbsp_stop_one_bit: read from the RBSP when
// reading (the payload shall end on a byte boundary), the structure's count when writing.
template <class V, class C>
Status payload_bytes_to_trailing_bits(V& v, C& count, const char* what) {
  if constexpr (V::reading) {
    if (!v.byte_aligned()) return v.fail(std::string(what) + " does not start byte aligned");
    const uint64_t stop = sei_detail::last_one_bit(v.bits());
    if (stop >= v.bits().end())
      return v.fail(std::string(what) + ": the RBSP has no rbsp_stop_one_bit");
    const uint64_t bits = stop - v.position();
    if (bits % 8 != 0)
      return v.fail(std::string(what) + " of " + std::to_string(bits) +
                    " bits does not end on a byte boundary before the rbsp_trailing_bits");
    count = bits / 8;
  }
  (void)v;
  (void)count;
  return {};
}

}  // namespace v3c::base_mesh_detail

namespace v3c {

template <class V, class H>
Status base_mesh_submesh_header(V& v, H& h, unsigned nal_unit_type,
                                ParameterSetLookup<BaseMeshSequenceParameterSet> find_sps,
                                ParameterSetLookup<BaseMeshFrameParameterSet> find_fps,
                                const BaseMeshSequenceParameterSet*& sps_out,
                                const BaseMeshFrameParameterSet*& fps_out) {
  auto scope = v.scope("base_mesh_submesh_header", "ISO/IEC 23090-29 Annex H");
  if (is_irap_nal_unit(nal_unit_type))
    TRY(v.u(1, "smh_no_output_of_prior_submesh_frames_flag",
            h.smh_no_output_of_prior_submesh_frames_flag));
  TRY(v.ue("smh_submesh_frame_parameter_set_id", h.smh_submesh_frame_parameter_set_id));
  fps_out = find_fps(h.smh_submesh_frame_parameter_set_id);
  if (!fps_out)
    return v.fail("missing-parameter-set",
                  "smh_submesh_frame_parameter_set_id " +
                      std::to_string(h.smh_submesh_frame_parameter_set_id) +
                      " names no base-mesh frame parameter set received before");
  const BaseMeshFrameParameterSet& fps = *fps_out;
  sps_out = find_sps(fps.bfps_mesh_sequence_parameter_set_id);
  if (!sps_out)
    return v.fail("missing-parameter-set",
                  "the base-mesh frame parameter set names base-mesh sequence "
                  "parameter set " +
                      std::to_string(fps.bfps_mesh_sequence_parameter_set_id) +
                      ", which was not received");
  const BaseMeshSequenceParameterSet& sps = *sps_out;
  const BaseMeshSubmeshInformation& si = fps.submeshes;
  if (si.bmsi_signalled_submesh_id_flag || si.bmsi_num_submeshes_minus1 != 0) {
    TRY(v.u(static_cast<unsigned>(si.submesh_id_bits()), "smh_id", h.smh_id));
  } else {
    TRY(v.infer("smh_id", h.smh_id, 0));
  }
  TRY(v.ue("smh_type", h.smh_type, names::base_mesh_submesh_type));
  if (h.smh_type > SKIP_BASEMESH)
    return v.fail("smh_type " + std::to_string(h.smh_type) + " is reserved");
  if (fps.bfps_output_flag_present_flag) {
    TRY(v.u(1, "smh_mesh_output_flag", h.smh_mesh_output_flag));
  } else {
    TRY(v.infer("smh_mesh_output_flag", h.smh_mesh_output_flag, 1));
  }
  TRY(v.u(sps.mfoc_lsb_bits(), "smh_basemesh_frm_order_cnt_lsb", h.smh_basemesh_frm_order_cnt_lsb));
  const uint32_t lists = sps.bmsps_num_ref_mesh_frame_lists_in_bmsps;
  if (lists > 0) {
    TRY(v.u(1, "smh_ref_basemesh_frame_list_msps_flag", h.smh_ref_basemesh_frame_list_msps_flag));
  } else {
    TRY(v.infer("smh_ref_basemesh_frame_list_msps_flag", h.smh_ref_basemesh_frame_list_msps_flag,
                0));
  }
  if (!h.smh_ref_basemesh_frame_list_msps_flag) {
    TRY(base_mesh_ref_list_struct(v, h.ref_list, lists, sps.bmsps_long_term_ref_mesh_frames_flag,
                                  sps.mfoc_lsb_bits()));
  } else if (lists > 1) {
    TRY(v.u(ceil_log2(lists), "smh_ref_mesh_frame_list_idx", h.smh_ref_mesh_frame_list_idx));
    if (h.smh_ref_mesh_frame_list_idx >= lists)
      return v.fail("smh_ref_mesh_frame_list_idx names no list of the BMSPS");
  } else {
    TRY(v.infer("smh_ref_mesh_frame_list_idx", h.smh_ref_mesh_frame_list_idx, 0));
  }
  const BaseMeshRefListStruct& refs = h.active_ref_list(sps);
  const size_t long_term = refs.long_term_entries();
  TRY(v.resize(h.smh_additional_mfoc_lsb_present_flag, long_term, 1, "long-term entries"));
  TRY(v.resize(h.smh_additional_mfoc_lsb_val, long_term, 0, "long-term entries"));
  for (size_t j = 0; j < long_term; ++j) {
    TRY(v.u(1, Name("smh_additional_mfoc_lsb_present_flag", j),
            h.smh_additional_mfoc_lsb_present_flag[j]));
    if (h.smh_additional_mfoc_lsb_present_flag[j])
      TRY(v.u(fps.bfps_additional_lt_mfoc_lsb_len, Name("smh_additional_mfoc_lsb_val", j),
              h.smh_additional_mfoc_lsb_val[j]));
  }
  if (h.smh_type == P_BASEMESH && refs.num_ref_entries > 1) {
    TRY(v.u(1, "smh_num_ref_idx_active_override_flag", h.smh_num_ref_idx_active_override_flag));
    if (h.smh_num_ref_idx_active_override_flag)
      TRY(v.ue("smh_num_ref_idx_active_minus1", h.smh_num_ref_idx_active_minus1));
  }
  if (h.smh_type == P_BASEMESH && h.num_ref_idx_active(sps, fps) == 0)
    v.diagnose(Severity::error, "no-reference",
               "a P submesh has an empty reference mesh frame list");
  return v.byte_alignment();
}

template <class V, class D>
Status base_mesh_submesh_data_unit_intra(V& v, D& d, const BaseMeshSequenceParameterSet& sps) {
  auto scope = v.scope("base_mesh_submesh_data_unit_intra", "ISO/IEC 23090-29 Annex H");
  TRY(base_mesh_detail::payload_bytes_to_trailing_bits(v, d.payload_bytes,
                                                       "the intra submesh payload"));
  v.attribute("payload_bytes", d.payload_bytes);
  return mesh_codec_payload(v, d.payload, sps.bmsps_intra_mesh_codec_id, d.payload_bytes);
}

template <class V, class D>
Status base_mesh_submesh_data_unit_inter(V& v, D& d, uint32_t num_ref_idx_active) {
  auto scope = v.scope("base_mesh_submesh_data_unit_inter", "ISO/IEC 23090-29 Annex H");
  if (num_ref_idx_active > 1) {
    TRY(v.ue("bmsdu_reference_frame_index", d.bmsdu_reference_frame_index));
    if (d.bmsdu_reference_frame_index >= num_ref_idx_active)
      v.diagnose(Severity::error, "value-range",
                 "bmsdu_reference_frame_index shall be less than NumRefIdxActive (" +
                     std::to_string(num_ref_idx_active) + ")");
    TRY(v.byte_alignment());
  } else {
    TRY(v.infer("bmsdu_reference_frame_index", d.bmsdu_reference_frame_index, 0));
  }
  uint64_t count = d.bmsdu_motion_payload.size();
  TRY(base_mesh_detail::payload_bytes_to_trailing_bits(v, count, "the motion payload"));
  return v.bytes("bmsdu_motion_payload", d.bmsdu_motion_payload, count);
}

template <class V, class L>
Status base_mesh_submesh_data_unit(V& v, L& l, const BaseMeshSequenceParameterSet& sps,
                                   const BaseMeshFrameParameterSet& fps) {
  auto scope = v.scope("base_mesh_submesh_data_unit", "ISO/IEC 23090-29 Annex H");
  switch (l.header.smh_type) {
    case I_BASEMESH:
      return base_mesh_submesh_data_unit_intra(v, l.intra, sps);
    case P_BASEMESH:
      return base_mesh_submesh_data_unit_inter(v, l.inter, l.header.num_ref_idx_active(sps, fps));
    default: {
      auto skip = v.scope("base_mesh_submesh_data_unit_skip", "ISO/IEC 23090-29 Annex H");
      return {};
    }
  }
}

template <class V, class L>
Status base_mesh_submesh_layer_rbsp(V& v, L& l, unsigned nal_unit_type,
                                    ParameterSetLookup<BaseMeshSequenceParameterSet> find_sps,
                                    ParameterSetLookup<BaseMeshFrameParameterSet> find_fps,
                                    FrameOrderCounter& frames) {
  auto scope = v.scope("base_mesh_submesh_layer_rbsp", "ISO/IEC 23090-29 Annex H");
  const BaseMeshSequenceParameterSet* sps = nullptr;
  const BaseMeshFrameParameterSet* fps = nullptr;
  TRY(base_mesh_submesh_header(v, l.header, nal_unit_type, find_sps, find_fps, sps, fps));
  v.attribute(
      "base_mesh_frame_index",
      frames
          .frame_of(l.header.smh_basemesh_frm_order_cnt_lsb, sps->mfoc_lsb_bits(),
                    mesh_restarts_order_count(nal_unit_type), sps->bmsps_sequence_parameter_set_id)
          .decode_index);
  v.attribute("submesh_id", l.header.smh_id);
  v.attribute("submesh_type", submesh_type_letter(l.header.smh_type));
  // The codec of the submesh's payload: the static-mesh codec of an I submesh, the motion codec
  // (bmsps_inter_mesh_codec_id, which has no public names) of a P submesh.
  if (l.header.smh_type == P_BASEMESH) {
    v.attribute("inter_mesh_codec_id", uint64_t{sps->bmsps_inter_mesh_codec_id});
  } else if (l.header.smh_type == I_BASEMESH) {
    if (const char* codec = mesh_codec_name(sps->bmsps_intra_mesh_codec_id)) {
      v.attribute("mesh_codec", codec);
    } else {
      v.attribute("mesh_codec", uint64_t{sps->bmsps_intra_mesh_codec_id});
    }
  }
  TRY(base_mesh_submesh_data_unit(v, l, *sps, *fps));
  return v.rbsp_trailing_bits();
}

template Status base_mesh_submesh_data_unit_intra(Reader&, BaseMeshSubmeshDataUnitIntra&,
                                                  const BaseMeshSequenceParameterSet&);
template Status base_mesh_submesh_data_unit_intra(Writer&, BaseMeshSubmeshDataUnitIntra&,
                                                  const BaseMeshSequenceParameterSet&);
template Status base_mesh_submesh_data_unit_intra(Writer&, const BaseMeshSubmeshDataUnitIntra&,
                                                  const BaseMeshSequenceParameterSet&);
template Status base_mesh_submesh_header(Reader&, BaseMeshSubmeshHeader&, unsigned int,
                                         ParameterSetLookup<BaseMeshSequenceParameterSet>,
                                         ParameterSetLookup<BaseMeshFrameParameterSet>,
                                         const BaseMeshSequenceParameterSet*&,
                                         const BaseMeshFrameParameterSet*&);
template Status base_mesh_submesh_header(Writer&, BaseMeshSubmeshHeader&, unsigned int,
                                         ParameterSetLookup<BaseMeshSequenceParameterSet>,
                                         ParameterSetLookup<BaseMeshFrameParameterSet>,
                                         const BaseMeshSequenceParameterSet*&,
                                         const BaseMeshFrameParameterSet*&);
template Status base_mesh_submesh_header(Writer&, const BaseMeshSubmeshHeader&, unsigned int,
                                         ParameterSetLookup<BaseMeshSequenceParameterSet>,
                                         ParameterSetLookup<BaseMeshFrameParameterSet>,
                                         const BaseMeshSequenceParameterSet*&,
                                         const BaseMeshFrameParameterSet*&);
template Status base_mesh_submesh_layer_rbsp(Reader&, BaseMeshSubmeshLayer&, unsigned int,
                                             ParameterSetLookup<BaseMeshSequenceParameterSet>,
                                             ParameterSetLookup<BaseMeshFrameParameterSet>,
                                             FrameOrderCounter&);
template Status base_mesh_submesh_layer_rbsp(Writer&, BaseMeshSubmeshLayer&, unsigned int,
                                             ParameterSetLookup<BaseMeshSequenceParameterSet>,
                                             ParameterSetLookup<BaseMeshFrameParameterSet>,
                                             FrameOrderCounter&);
template Status base_mesh_submesh_layer_rbsp(Writer&, const BaseMeshSubmeshLayer&, unsigned int,
                                             ParameterSetLookup<BaseMeshSequenceParameterSet>,
                                             ParameterSetLookup<BaseMeshFrameParameterSet>,
                                             FrameOrderCounter&);

}  // namespace v3c
