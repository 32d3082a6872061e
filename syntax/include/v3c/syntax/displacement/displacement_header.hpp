// displacement_header (ISO/IEC 23090-29 J.7.1.2): the parameter sets it activates, the
// reference list, the per-LoD vertex counts and subblock splits, inverse quantization offsets
// and, for inter layers, the per-LoD inter flags.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/displacement/dfps.hpp"
#include "v3c/syntax/displacement/displ_quantization_parameters.hpp"
#include "v3c/syntax/displacement/displ_ref_list_struct.hpp"
#include "v3c/syntax/displacement/dsps.hpp"
#include "v3c/syntax/parameter_set_lookup.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// dh_type: the test model's P_DISPL and I_DISPL; 2 carries no displacement data unit.
constexpr uint32_t kPDispl = 0;       // P_DISPL: inter
constexpr uint32_t kIDispl = 1;       // I_DISPL: intra
constexpr uint32_t kNoDataDispl = 2;  // no displacement data unit

namespace names {
const char* displacement_type(uint64_t v);
}

// One inverse quantization offset: the sign and two precisions (level of detail i, component j,
// zone k: 0 the dead zone, 1 the positive and 2 the negative non-dead zone).
struct DisplIqOffset {
  bool dh_iq_offset_sign = false;
  int32_t dh_iq_offset_first_precision = 0;
  int32_t dh_iq_offset_second_precision = 0;
};

struct DisplacementHeader {
  bool dh_no_output_of_prior_displ_frames_flag = false;
  uint32_t dh_displ_frame_parameter_set_id = 0;
  uint32_t dh_displ_id = 0;
  uint32_t dh_type = 0;
  bool dh_displ_output_flag = false;
  uint32_t dh_displ_frm_order_cnt_lsb = 0;
  bool dh_ref_displ_frame_list_dsps_flag = false;
  uint32_t dh_ref_displ_frame_list_idx = 0;
  DisplRefListStruct ref_list;  // when !dh_ref_displ_frame_list_dsps_flag
  std::vector<uint8_t> dh_additional_dfoc_lsb_present_flag;
  std::vector<uint32_t> dh_additional_dfoc_lsb_val;
  bool dh_parameters_override_flag = false;
  bool dh_subdivision_override_flag = false;
  bool dh_quantization_override_flag = false;
  uint8_t dh_subdivision_iteration_count = 0;
  std::vector<uint32_t> dh_vertex_count_lod;
  std::vector<uint8_t> dh_lod_split_flag;
  std::vector<uint8_t> dh_num_subblock_lod_minus1;
  DisplQuantizationParameters quantization;  // when dh_quantization_override_flag
  bool dh_iq_offset_flag = false;
  std::vector<std::vector<std::array<DisplIqOffset, 3>>> iq_offsets;  // [lod][component][zone]
  bool dh_num_ref_idx_active_override_flag = false;
  uint32_t dh_num_ref_idx_active_minus1 = 0;
  bool dh_layer_inter_disable_flag = false;
  std::vector<uint8_t> dh_lod_inter_flag;

  unsigned lod_count() const { return dh_subdivision_iteration_count + 1u; }
};

// The parameter sets a header activates.
struct DisplacementActiveSets {
  const DisplSequenceParameterSet* dsps = nullptr;
  const DisplFrameParameterSet* dfps = nullptr;
};

// `find_dfps(id)` and `find_dsps(id)` give the parameter sets received so far (or nullptr); the
// ones the header activates are returned in `active`.
template <class V, class H>
Status displacement_header(V& v, H& h, unsigned nal_unit_type,
                           ParameterSetLookup<DisplSequenceParameterSet> find_dsps,
                           ParameterSetLookup<DisplFrameParameterSet> find_dfps,
                           DisplacementActiveSets& active);

}  // namespace v3c
