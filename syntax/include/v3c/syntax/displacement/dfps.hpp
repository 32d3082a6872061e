// displ_frame_parameter_set_rbsp and displ_information (ISO/IEC 23090-29 J.7.1.2).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/displacement/displ_quantization_parameters.hpp"
#include "v3c/syntax/displacement/dsps.hpp"
#include "v3c/syntax/parameter_set_lookup.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct DisplInformation {
  bool di_use_single_displ_flag = false;
  uint32_t di_num_displs_minus2 = 0;
  bool di_signalled_displ_id_flag = false;
  uint32_t di_signalled_displ_id_delta_length = 0;
  std::vector<uint32_t> di_displ_id;

  // NumDispls.
  uint64_t displacement_count() const {
    return di_use_single_displ_flag ? 1 : uint64_t{di_num_displs_minus2} + 2;
  }
  // The bits of di_displ_id and dh_displ_id.
  uint64_t id_bits() const {
    return uint64_t{di_signalled_displ_id_delta_length} + ceil_log2(displacement_count());
  }
};

struct DisplFrameParameterSet {
  uint32_t dfps_displ_sequence_parameter_set_id = 0;
  uint32_t dfps_displ_frame_parameter_set_id = 0;
  DisplInformation information;
  bool dfps_output_flag_present_flag = false;
  uint32_t dfps_num_ref_idx_default_active_minus1 = 0;
  uint32_t dfps_additional_lt_dfoc_lsb_len = 0;
  bool dfps_override_flag = false;
  bool dfps_subdivision_enable_flag = false;
  bool dfps_quantization_parameters_enable_flag = false;
  uint8_t dfps_subdivision_iteration_count = 0;
  DisplQuantizationParameters quantization;  // when dfps_quantization_parameters_enable_flag
  bool dfps_extension_present_flag = false;
  uint8_t dfps_extension_8bits = 0;
  std::vector<uint8_t> dfps_extension_data_flag;
};

template <class V, class D>
Status displ_information(V& v, D& d);

// `find_dsps(id)` gives the DSPS received so far with that id, or nullptr.
template <class V, class F>
Status displ_frame_parameter_set_rbsp(V& v, F& f,
                                      ParameterSetLookup<DisplSequenceParameterSet> find_dsps);

// The quantization parameters in force for a frame of this DFPS: its own, else the DSPS's.
inline const DisplQuantizationParameters& frame_quantization(const DisplFrameParameterSet& f,
                                                             const DisplSequenceParameterSet& s) {
  return f.dfps_quantization_parameters_enable_flag ? f.quantization : s.quantization;
}

}  // namespace v3c
