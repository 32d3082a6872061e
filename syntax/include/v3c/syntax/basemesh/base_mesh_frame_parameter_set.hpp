// base_mesh_frame_parameter_set_rbsp and base_mesh_submesh_information (ISO/IEC 23090-29
// Annex H).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/parameter_set_lookup.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct BaseMeshSequenceParameterSet;

struct BaseMeshSubmeshInformation {
  uint8_t bmsi_num_submeshes_minus1 = 0;
  bool bmsi_signalled_submesh_id_flag = false;
  uint32_t bmsi_signalled_submesh_id_delta_length = 0;
  std::vector<uint32_t> bmsi_submesh_id;  // [i]; inferred equal to i when not signalled

  // The bits of bmsi_submesh_id and smh_id.
  uint64_t submesh_id_bits() const {
    return uint64_t{bmsi_signalled_submesh_id_delta_length} +
           ceil_log2(uint64_t{bmsi_num_submeshes_minus1} + 1);
  }
};

struct BaseMeshFrameParameterSet {
  uint32_t bfps_mesh_sequence_parameter_set_id = 0;
  uint32_t bfps_mesh_frame_parameter_set_id = 0;
  BaseMeshSubmeshInformation submeshes;
  bool bfps_output_flag_present_flag = false;
  uint32_t bfps_num_ref_idx_default_active_minus1 = 0;
  uint32_t bfps_additional_lt_mfoc_lsb_len = 0;
  bool bfps_extension_present_flag = false;
  uint8_t bfps_extension_8bits = 0;
  std::vector<uint8_t> bfps_extension_data_flag;
};

template <class V, class S>
Status base_mesh_submesh_information(V& v, S& s);

// `find_sps(id)` gives the BMSPS received so far with that id, or nullptr. The BMFPS parses
// without it, so a missing one is a diagnostic, raised at the id that names it.
template <class V, class F>
Status base_mesh_frame_parameter_set_rbsp(
    V& v, F& f, ParameterSetLookup<BaseMeshSequenceParameterSet> find_sps);

}  // namespace v3c
