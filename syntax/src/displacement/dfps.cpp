// The descriptors of dfps.hpp and their instantiations.
#include "v3c/syntax/displacement/dfps.hpp"

namespace v3c {

template <class V, class D>
Status displ_information(V& v, D& d) {
  auto scope = v.scope("displ_information", "ISO/IEC 23090-29 J.7.1.2");
  TRY(v.u(1, "di_use_single_displ_flag", d.di_use_single_displ_flag));
  if (!d.di_use_single_displ_flag) TRY(v.ue("di_num_displs_minus2", d.di_num_displs_minus2));
  TRY(v.u(1, "di_signalled_displ_id_flag", d.di_signalled_displ_id_flag));
  if (d.di_signalled_displ_id_flag) {
    TRY(v.ue("di_signalled_displ_id_delta_length", d.di_signalled_displ_id_delta_length));
    const uint64_t bits = d.id_bits();
    if (bits > 32) return v.fail("di_displ_id longer than 32 bits");
    TRY(v.resize(d.di_displ_id, d.displacement_count(), bits, "NumDispls"));
    for (size_t i = 0; i < d.di_displ_id.size(); ++i)
      TRY(v.u(static_cast<unsigned>(bits), Name("di_displ_id", i), d.di_displ_id[i]));
  } else {
    TRY(v.infer("di_signalled_displ_id_delta_length", d.di_signalled_displ_id_delta_length, 0));
  }
  return {};
}

template <class V, class F>
Status displ_frame_parameter_set_rbsp(V& v, F& f,
                                      ParameterSetLookup<DisplSequenceParameterSet> find_dsps) {
  auto scope = v.scope("displ_frame_parameter_set_rbsp", "ISO/IEC 23090-29 J.7.1.2");
  TRY(v.ue("dfps_displ_sequence_parameter_set_id", f.dfps_displ_sequence_parameter_set_id));
  const DisplSequenceParameterSet* dsps = find_dsps(f.dfps_displ_sequence_parameter_set_id);
  if (!dsps)
    return v.fail("missing-parameter-set",
                  "dfps_displ_sequence_parameter_set_id " +
                      std::to_string(f.dfps_displ_sequence_parameter_set_id) +
                      " names no displacement sequence parameter set received before");
  TRY(v.ue("dfps_displ_frame_parameter_set_id", f.dfps_displ_frame_parameter_set_id));
  if (f.dfps_displ_frame_parameter_set_id > 63)
    return v.fail("dfps_displ_frame_parameter_set_id is " +
                  std::to_string(f.dfps_displ_frame_parameter_set_id) +
                  ", shall be in the range 0 to 63");
  TRY(displ_information(v, f.information));
  TRY(v.u(1, "dfps_output_flag_present_flag", f.dfps_output_flag_present_flag));
  TRY(v.ue("dfps_num_ref_idx_default_active_minus1", f.dfps_num_ref_idx_default_active_minus1));
  TRY(v.ue("dfps_additional_lt_dfoc_lsb_len", f.dfps_additional_lt_dfoc_lsb_len));
  if (f.dfps_additional_lt_dfoc_lsb_len > 32)
    return v.fail("dfps_additional_lt_dfoc_lsb_len is " +
                  std::to_string(f.dfps_additional_lt_dfoc_lsb_len) + ", more than 32 bits");
  TRY(v.u(1, "dfps_override_flag", f.dfps_override_flag));
  if (f.dfps_override_flag) {
    TRY(v.u(1, "dfps_subdivision_enable_flag", f.dfps_subdivision_enable_flag));
    TRY(v.u(1, "dfps_quantization_parameters_enable_flag",
            f.dfps_quantization_parameters_enable_flag));
  } else {
    TRY(v.infer("dfps_subdivision_enable_flag", f.dfps_subdivision_enable_flag, 0));
    TRY(v.infer("dfps_quantization_parameters_enable_flag",
                f.dfps_quantization_parameters_enable_flag, 0));
  }
  if (f.dfps_subdivision_enable_flag) {
    TRY(v.u(3, "dfps_subdivision_iteration_count", f.dfps_subdivision_iteration_count));
  } else {
    TRY(v.infer("dfps_subdivision_iteration_count", f.dfps_subdivision_iteration_count,
                dsps->dsps_subdivision_iteration_count));
  }
  if (f.dfps_quantization_parameters_enable_flag)
    TRY(displ_quantization_parameters(v, f.quantization, f.dfps_subdivision_iteration_count + 1u,
                                      dsps->components()));
  TRY(v.u(1, "dfps_extension_present_flag", f.dfps_extension_present_flag));
  if (f.dfps_extension_present_flag) {
    TRY(v.u(8, "dfps_extension_8bits", f.dfps_extension_8bits));
  } else {
    TRY(v.infer("dfps_extension_8bits", f.dfps_extension_8bits, 0));
  }
  if (f.dfps_extension_8bits)
    TRY(extension_data_flags(v, "dfps_extension_data_flag", f.dfps_extension_data_flag));
  return v.rbsp_trailing_bits();
}

template Status displ_frame_parameter_set_rbsp(Measurer&, const DisplFrameParameterSet&,
                                               ParameterSetLookup<DisplSequenceParameterSet>);
template Status displ_frame_parameter_set_rbsp(Reader&, DisplFrameParameterSet&,
                                               ParameterSetLookup<DisplSequenceParameterSet>);
template Status displ_frame_parameter_set_rbsp(Writer&, DisplFrameParameterSet&,
                                               ParameterSetLookup<DisplSequenceParameterSet>);
template Status displ_frame_parameter_set_rbsp(Writer&, const DisplFrameParameterSet&,
                                               ParameterSetLookup<DisplSequenceParameterSet>);
template Status displ_information(Measurer&, const DisplInformation&);
template Status displ_information(Reader&, DisplInformation&);
template Status displ_information(Writer&, DisplInformation&);
template Status displ_information(Writer&, const DisplInformation&);

}  // namespace v3c
