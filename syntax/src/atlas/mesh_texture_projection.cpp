// The descriptors of mesh_texture_projection.hpp and their instantiations.
#include "v3c/syntax/atlas/mesh_texture_projection.hpp"

namespace v3c {

template <class V, class S>
Status subpatch_information(V& v, S& s, unsigned idx, const AtlasSequenceParameterSet& asps) {
  auto scope = v.scope(Name("subpatch_information", idx), "ISO/IEC 23090-29 8.3.7.12");
  TRY(v.u(asps.asps_extended_projection_enabled_flag ? 5 : 3, "si_projection_id",
          s.si_projection_id));
  TRY(v.ue("si_orientation_id", s.si_orientation_id));
  TRY(v.ue("si_2d_pos_x", s.si_2d_pos_x));
  TRY(v.ue("si_2d_pos_y", s.si_2d_pos_y));
  if (asps.vdmc.asve_projection_texcoord_bbox_bias_enable_flag) {
    TRY(v.ue("si_2d_pos_bias_x", s.si_2d_pos_bias_x));
    TRY(v.ue("si_2d_pos_bias_y", s.si_2d_pos_bias_y));
    TRY(v.se("si_2d_size_x_minus1", s.si_2d_size_x_minus1));
    TRY(v.se("si_2d_size_y_minus1", s.si_2d_size_y_minus1));
  }
  TRY(v.u(1, "si_scale_present_flag", s.si_scale_present_flag));
  if (s.si_scale_present_flag) TRY(v.ue("si_subpatch_scale", s.si_subpatch_scale));
  return {};
}

template <class V, class S>
Status subpatch_raw_information(V& v, S& s, unsigned idx, const AtlasSequenceParameterSet& asps) {
  auto scope = v.scope(Name("subpatch_raw_information", idx), "ISO/IEC 23090-29 8.3.7");
  const unsigned bits = asps.vdmc.asve_projection_raw_texcoord_bit_depth_minus1 + 1u;
  TRY(v.ue("sri_num_raw_uv_minus1", s.sri_num_raw_uv_minus1));
  const uint64_t count = uint64_t{s.sri_num_raw_uv_minus1} + 1;
  TRY(v.resize(s.sri_u_coord, count, 2 * bits, "sri_num_raw_uv_minus1"));
  TRY(v.resize(s.sri_v_coord, count, 0, "sri_num_raw_uv_minus1"));
  for (uint64_t i = 0; i < count; ++i) {
    TRY(v.u(bits, Name("sri_u_coord", i), s.sri_u_coord[i]));
    TRY(v.u(bits, Name("sri_v_coord", i), s.sri_v_coord[i]));
  }
  return {};
}

template <class V, class S>
Status subpatch_inter_information(V& v, S& s, unsigned idx, const AtlasSequenceParameterSet& asps) {
  auto scope = v.scope(Name("subpatch_inter_information", idx), "ISO/IEC 23090-29 8.3.7");
  TRY(v.se("sii_subpatch_idx_diff", s.sii_subpatch_idx_diff));
  TRY(v.se("sii_2d_pos_x_delta", s.sii_2d_pos_x_delta));
  TRY(v.se("sii_2d_pos_y_delta", s.sii_2d_pos_y_delta));
  if (asps.vdmc.asve_projection_texcoord_bbox_bias_enable_flag) {
    TRY(v.se("sii_2d_pos_bias_x_delta", s.sii_2d_pos_bias_x_delta));
    TRY(v.se("sii_2d_pos_bias_y_delta", s.sii_2d_pos_bias_y_delta));
    TRY(v.se("sii_2d_size_x_delta", s.sii_2d_size_x_delta));
    TRY(v.se("sii_2d_size_y_delta", s.sii_2d_size_y_delta));
  }
  return {};
}

template <class V, class S>
Status subpatch_merge_information(V& v, S& s, unsigned idx, const AtlasSequenceParameterSet& asps) {
  auto scope = v.scope(Name("subpatch_merge_information", idx), "ISO/IEC 23090-29 8.3.7");
  TRY(v.ue("smi_subpatch_idx", s.smi_subpatch_idx));
  TRY(v.se("smi_2d_pos_x_delta", s.smi_2d_pos_x_delta));
  TRY(v.se("smi_2d_pos_y_delta", s.smi_2d_pos_y_delta));
  if (asps.vdmc.asve_projection_texcoord_bbox_bias_enable_flag) {
    TRY(v.se("smi_2d_pos_bias_x_delta", s.smi_2d_pos_bias_x_delta));
    TRY(v.se("smi_2d_pos_bias_y_delta", s.smi_2d_pos_bias_y_delta));
    TRY(v.se("smi_2d_size_x_delta", s.smi_2d_size_x_delta));
    TRY(v.se("smi_2d_size_y_delta", s.smi_2d_size_y_delta));
  }
  return {};
}

template <class V, class T>
Status texture_projection_information(V& v, T& t, const AtlasSequenceParameterSet& asps) {
  auto scope = v.scope("texture_projection_information", "ISO/IEC 23090-29 8.3.7.11");
  TRY(v.u(1, "tpi_face_id_present_flag", t.tpi_face_id_present_flag));
  TRY(v.u(40, "tpi_frame_upscale_minus1", t.tpi_frame_upscale_minus1));
  TRY(v.u(6, "tpi_frame_downscale", t.tpi_frame_downscale));
  TRY(v.ue("tpi_subpatch_count_minus1", t.tpi_subpatch_count_minus1));
  if (asps.vdmc.asve_projection_raw_texcoord_present_flag) {
    TRY(v.u(1, "tpi_subpatch_raw_enable_flag", t.tpi_subpatch_raw_enable_flag));
  } else {
    TRY(v.infer("tpi_subpatch_raw_enable_flag", t.tpi_subpatch_raw_enable_flag, 0));
  }
  const uint64_t count = uint64_t{t.tpi_subpatch_count_minus1} + 1;
  TRY(v.resize(t.tpi_face_id2subpatch_idx, count, kMinSubpatchBits, "tpi_subpatch_count_minus1"));
  TRY(v.resize(t.tpi_subpatch_raw_present_flag, count, 0, "tpi_subpatch_count_minus1"));
  TRY(v.resize(t.subpatch, count, 0, "tpi_subpatch_count_minus1"));
  TRY(v.resize(t.subpatch_raw, count, 0, "tpi_subpatch_count_minus1"));
  for (unsigned idx = 0; idx < count; ++idx) {
    if (t.tpi_face_id_present_flag) {
      TRY(v.ue(Name("tpi_face_id2subpatch_idx", idx), t.tpi_face_id2subpatch_idx[idx]));
    } else {
      TRY(v.infer(Name("tpi_face_id2subpatch_idx", idx), t.tpi_face_id2subpatch_idx[idx], idx));
    }
    if (t.tpi_subpatch_raw_enable_flag) {
      TRY(v.u(1, Name("tpi_subpatch_raw_present_flag", idx), t.tpi_subpatch_raw_present_flag[idx]));
    } else {
      TRY(v.infer(Name("tpi_subpatch_raw_present_flag", idx), t.tpi_subpatch_raw_present_flag[idx],
                  0));
    }
    if (t.tpi_subpatch_raw_present_flag[idx]) {
      TRY(subpatch_raw_information(v, t.subpatch_raw[idx], idx, asps));
    } else {
      TRY(subpatch_information(v, t.subpatch[idx], idx, asps));
    }
  }
  return {};
}

template <class V, class T>
Status texture_projection_inter_information(V& v, T& t, const AtlasSequenceParameterSet& asps) {
  auto scope = v.scope("texture_projection_inter_information", "ISO/IEC 23090-29 8.3.7");
  TRY(v.u(1, "tpii_face_id_present_flag", t.tpii_face_id_present_flag));
  TRY(v.u(40, "tpii_frame_upscale_minus1", t.tpii_frame_upscale_minus1));
  TRY(v.u(6, "tpii_frame_downscale", t.tpii_frame_downscale));
  TRY(v.ue("tpii_subpatch_count_minus1", t.tpii_subpatch_count_minus1));
  TRY(v.u(1, "tpii_subpatch_inter_enable_flag", t.tpii_subpatch_inter_enable_flag));
  if (asps.vdmc.asve_projection_raw_texcoord_present_flag) {
    TRY(v.u(1, "tpii_subpatch_raw_enable_flag", t.tpii_subpatch_raw_enable_flag));
  } else {
    TRY(v.infer("tpii_subpatch_raw_enable_flag", t.tpii_subpatch_raw_enable_flag, 0));
  }
  const uint64_t count = uint64_t{t.tpii_subpatch_count_minus1} + 1;
  TRY(v.resize(t.tpii_face_id2subpatch_idx, count, kMinSubpatchBits, "tpii_subpatch_count_minus1"));
  TRY(v.resize(t.tpii_update_flag, count, 0, "tpii_subpatch_count_minus1"));
  TRY(v.resize(t.tpii_subpatch_raw_present_flag, count, 0, "tpii_subpatch_count_minus1"));
  TRY(v.resize(t.subpatch_inter, count, 0, "tpii_subpatch_count_minus1"));
  TRY(v.resize(t.subpatch_raw, count, 0, "tpii_subpatch_count_minus1"));
  TRY(v.resize(t.subpatch, count, 0, "tpii_subpatch_count_minus1"));
  for (unsigned idx = 0; idx < count; ++idx) {
    if (t.tpii_face_id_present_flag) {
      TRY(v.ue(Name("tpii_face_id2subpatch_idx", idx), t.tpii_face_id2subpatch_idx[idx]));
    } else {
      TRY(v.infer(Name("tpii_face_id2subpatch_idx", idx), t.tpii_face_id2subpatch_idx[idx], idx));
    }
    if (t.tpii_subpatch_inter_enable_flag) {
      TRY(v.u(1, Name("tpii_update_flag", idx), t.tpii_update_flag[idx]));
    } else {
      TRY(v.infer(Name("tpii_update_flag", idx), t.tpii_update_flag[idx], 0));
    }
    if (t.tpii_subpatch_raw_enable_flag) {
      TRY(v.u(1, Name("tpii_subpatch_raw_present_flag", idx),
              t.tpii_subpatch_raw_present_flag[idx]));
    } else {
      TRY(v.infer(Name("tpii_subpatch_raw_present_flag", idx),
                  t.tpii_subpatch_raw_present_flag[idx], 0));
    }
    if (t.tpii_update_flag[idx]) {
      TRY(subpatch_inter_information(v, t.subpatch_inter[idx], idx, asps));
    } else if (t.tpii_subpatch_raw_present_flag[idx]) {
      TRY(subpatch_raw_information(v, t.subpatch_raw[idx], idx, asps));
    } else {
      TRY(subpatch_information(v, t.subpatch[idx], idx, asps));
    }
  }
  return {};
}

template <class V, class T>
Status texture_projection_merge_information(V& v, T& t, const AtlasSequenceParameterSet& asps) {
  auto scope = v.scope("texture_projection_merge_information", "ISO/IEC 23090-29 8.3.7");
  TRY(v.u(1, "tpmi_subpatch_merge_present_flag", t.tpmi_subpatch_merge_present_flag));
  if (t.tpmi_subpatch_merge_present_flag) {
    TRY(v.ue("tpmi_subpatch_count_minus1", t.tpmi_subpatch_count_minus1));
    const uint64_t count = uint64_t{t.tpmi_subpatch_count_minus1} + 1;
    TRY(v.resize(t.subpatch_merge, count, kMinSubpatchBits, "tpmi_subpatch_count_minus1"));
    for (unsigned idx = 0; idx < count; ++idx)
      TRY(subpatch_merge_information(v, t.subpatch_merge[idx], idx, asps));
  } else {
    TRY(v.resize(t.subpatch_merge, 0, 0, "tpmi_subpatch_count_minus1"));
  }
  return {};
}

template Status texture_projection_information(Measurer&, const TextureProjectionInformation&,
                                               const AtlasSequenceParameterSet&);
template Status texture_projection_information(Reader&, TextureProjectionInformation&,
                                               const AtlasSequenceParameterSet&);
template Status texture_projection_information(Writer&, const TextureProjectionInformation&,
                                               const AtlasSequenceParameterSet&);
template Status texture_projection_inter_information(Measurer&,
                                                     const TextureProjectionInterInformation&,
                                                     const AtlasSequenceParameterSet&);
template Status texture_projection_inter_information(Reader&, TextureProjectionInterInformation&,
                                                     const AtlasSequenceParameterSet&);
template Status texture_projection_inter_information(Writer&,
                                                     const TextureProjectionInterInformation&,
                                                     const AtlasSequenceParameterSet&);
template Status texture_projection_merge_information(Measurer&,
                                                     const TextureProjectionMergeInformation&,
                                                     const AtlasSequenceParameterSet&);
template Status texture_projection_merge_information(Reader&, TextureProjectionMergeInformation&,
                                                     const AtlasSequenceParameterSet&);
template Status texture_projection_merge_information(Writer&,
                                                     const TextureProjectionMergeInformation&,
                                                     const AtlasSequenceParameterSet&);

}  // namespace v3c
