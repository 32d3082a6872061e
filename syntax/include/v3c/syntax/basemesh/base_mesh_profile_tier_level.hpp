// base_mesh_profile_tier_level (ISO/IEC 23090-29 H.8.1.3.1.2) and
// base_mesh_profile_toolset_constraints_information (H.8.1.3.1.3).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct BaseMeshProfileToolsetConstraints {
  bool bmptc_one_mesh_frame_only_flag = false;
  bool bmptc_intra_frames_only_flag = false;
  bool bmptc_motion_vector_derivation_disable_flag = false;
  bool bmptc_no_cra_bla_flag = false;
  bool bmptc_no_rasl_flag = false;
  bool bmptc_no_radl_flag = false;
  bool bmptc_one_submesh_per_frame_flag = false;
  bool bmptc_no_temporal_scalability_flag = false;
  uint8_t bmptc_num_reserved_constraint_bytes = 0;
  std::vector<uint8_t> bmptc_reserved_constraint_byte;
};

struct BaseMeshSubLayerProfileLevel {
  bool bmptl_sub_layer_profile_present_flag = false;
  bool bmptl_sub_layer_level_present_flag = false;
  bool bmptl_sub_layer_tier_flag = false;
  uint8_t bmptl_sub_layer_profile_idc = 0;
  uint8_t bmptl_sub_layer_level_idc = 0;
};

struct BaseMeshProfileTierLevel {
  bool bmptl_tier_flag = false;
  uint8_t bmptl_profile_idc = 0;
  uint32_t bmptl_reserved_zero_32bits = 0;
  uint8_t bmptl_level_idc = 0;
  std::vector<BaseMeshSubLayerProfileLevel> sub_layers;  // [i], bmsps_max_sub_layers_minus1 + 1
  uint8_t bmptl_num_sub_profiles = 0;
  bool bmptl_extended_sub_profile_flag = false;
  std::vector<uint64_t> bmptl_sub_profile_idc;
  bool bmptl_toolset_constraints_present_flag = false;
  BaseMeshProfileToolsetConstraints bmptc;
};

// `max_sub_layers_minus1` is bmsps_max_sub_layers_minus1.
template <class V, class P>
Status base_mesh_profile_tier_level(V& v, P& p, unsigned max_sub_layers_minus1);

}  // namespace v3c
