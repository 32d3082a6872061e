// The descriptors of base_mesh_frame_parameter_set.hpp and their instantiations.
#include "v3c/syntax/basemesh/base_mesh_frame_parameter_set.hpp"

namespace v3c {

template <class V, class S>
Status base_mesh_submesh_information(V& v, S& s) {
  auto scope = v.scope("base_mesh_submesh_information", "ISO/IEC 23090-29 Annex H");
  TRY(v.u(6, "bmsi_num_submeshes_minus1", s.bmsi_num_submeshes_minus1));
  const unsigned n = s.bmsi_num_submeshes_minus1 + 1u;
  TRY(v.u(1, "bmsi_signalled_submesh_id_flag", s.bmsi_signalled_submesh_id_flag));
  if (s.bmsi_signalled_submesh_id_flag) {
    TRY(v.ue("bmsi_signalled_submesh_id_delta_length", s.bmsi_signalled_submesh_id_delta_length));
  } else {
    TRY(v.infer("bmsi_signalled_submesh_id_delta_length", s.bmsi_signalled_submesh_id_delta_length,
                0));
  }
  const uint64_t bits = s.submesh_id_bits();
  if (bits > 32) return v.fail("bmsi_submesh_id would take more than 32 bits");
  TRY(v.resize(s.bmsi_submesh_id, n, s.bmsi_signalled_submesh_id_flag ? bits : 0,
               "bmsi_num_submeshes_minus1"));
  for (unsigned i = 0; i < n; ++i) {
    if (s.bmsi_signalled_submesh_id_flag) {
      TRY(v.u(static_cast<unsigned>(bits), Name("bmsi_submesh_id", i), s.bmsi_submesh_id[i]));
      for (unsigned k = 0; k < i; ++k)
        if (s.bmsi_submesh_id[k] == s.bmsi_submesh_id[i])
          v.diagnose(Severity::error, "duplicate-submesh-id",
                     "bmsi_submesh_id[" + std::to_string(i) + "] repeats bmsi_submesh_id[" +
                         std::to_string(k) + "]");
    } else {
      TRY(v.infer(Name("bmsi_submesh_id", i), s.bmsi_submesh_id[i], i));
    }
  }
  return {};
}

template <class V, class F>
Status base_mesh_frame_parameter_set_rbsp(
    V& v, F& f, ParameterSetLookup<BaseMeshSequenceParameterSet> find_sps) {
  auto scope = v.scope("base_mesh_frame_parameter_set_rbsp", "ISO/IEC 23090-29 Annex H");
  TRY(v.ue("bfps_mesh_sequence_parameter_set_id", f.bfps_mesh_sequence_parameter_set_id));
  if (f.bfps_mesh_sequence_parameter_set_id > 15)
    return v.fail("bfps_mesh_sequence_parameter_set_id shall be in 0..15");
  if (!find_sps(f.bfps_mesh_sequence_parameter_set_id))
    v.diagnose(Severity::error, "missing-parameter-set",
               "bfps_mesh_sequence_parameter_set_id " +
                   std::to_string(f.bfps_mesh_sequence_parameter_set_id) +
                   " names no base-mesh sequence parameter set received before");
  TRY(v.ue("bfps_mesh_frame_parameter_set_id", f.bfps_mesh_frame_parameter_set_id));
  if (f.bfps_mesh_frame_parameter_set_id > 63)
    return v.fail("bfps_mesh_frame_parameter_set_id shall be in 0..63");
  TRY(base_mesh_submesh_information(v, f.submeshes));
  TRY(v.u(1, "bfps_output_flag_present_flag", f.bfps_output_flag_present_flag));
  TRY(v.ue("bfps_num_ref_idx_default_active_minus1", f.bfps_num_ref_idx_default_active_minus1));
  TRY(v.ue("bfps_additional_lt_mfoc_lsb_len", f.bfps_additional_lt_mfoc_lsb_len));
  if (f.bfps_additional_lt_mfoc_lsb_len > 32)
    return v.fail("bfps_additional_lt_mfoc_lsb_len larger than 32 is not supported");
  TRY(v.u(1, "bfps_extension_present_flag", f.bfps_extension_present_flag));
  if (f.bfps_extension_present_flag) {
    TRY(v.u(8, "bfps_extension_8bits", f.bfps_extension_8bits));
  } else {
    TRY(v.infer("bfps_extension_8bits", f.bfps_extension_8bits, 0));
  }
  if (f.bfps_extension_8bits)
    TRY(extension_data_flags(v, "bfps_extension_data_flag", f.bfps_extension_data_flag));
  return v.rbsp_trailing_bits();
}

template Status base_mesh_frame_parameter_set_rbsp(
    Reader&, BaseMeshFrameParameterSet&, ParameterSetLookup<BaseMeshSequenceParameterSet>);
template Status base_mesh_frame_parameter_set_rbsp(
    Writer&, BaseMeshFrameParameterSet&, ParameterSetLookup<BaseMeshSequenceParameterSet>);
template Status base_mesh_frame_parameter_set_rbsp(
    Writer&, const BaseMeshFrameParameterSet&, ParameterSetLookup<BaseMeshSequenceParameterSet>);
template Status base_mesh_submesh_information(Reader&, BaseMeshSubmeshInformation&);
template Status base_mesh_submesh_information(Writer&, BaseMeshSubmeshInformation&);
template Status base_mesh_submesh_information(Writer&, const BaseMeshSubmeshInformation&);

}  // namespace v3c
