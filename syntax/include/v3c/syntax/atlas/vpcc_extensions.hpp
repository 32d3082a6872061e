// The V-PCC parts of the atlas sequence parameter set: asps_vpcc_extension (ISO/IEC 23090-5
// H.7.3.6.1.1) and point_local_reconstruction_information (8.3.6.1.2), and the per-patch
// point_local_reconstruction_data (8.3.7.9) that the patch data units carry.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct AspsVpccExtension {
  bool asps_vpcc_remove_duplicate_point_enabled_flag = false;
  uint32_t asps_vpcc_surface_thickness_minus1 = 0;
};

// point_local_reconstruction_information for one map j.
struct PlrMapInformation {
  bool plri_map_present_flag = false;
  uint8_t plri_number_of_modes_minus1 = 0;
  std::vector<uint8_t> plri_interpolate_flag;  // [i], by mode
  std::vector<uint8_t> plri_filling_flag;
  std::vector<uint8_t> plri_minimum_depth;
  std::vector<uint8_t> plri_neighbour_minus1;
  uint8_t plri_block_threshold_per_patch_minus1 = 0;

  // The bits of plrd_mode_minus1 and plrd_block_mode_minus1,
  // Ceil(Log2(plri_number_of_modes_minus1)) as the V-PCC test model codes them.
  unsigned mode_bits() const { return ceil_log2(plri_number_of_modes_minus1); }
};

struct PlrInformation {
  std::vector<PlrMapInformation> maps;  // [j], asps_map_count_minus1 + 1 of them
};

template <class V, class E, class A>
Status asps_vpcc_extension(V& v, E& e, const A& asps);

template <class V, class P>
Status point_local_reconstruction_information(V& v, P& p, unsigned map_count_minus1);

// point_local_reconstruction_data of one patch for one map j.
struct PlrMapData {
  bool plrd_level = false;
  bool plrd_present_flag = false;
  uint8_t plrd_mode_minus1 = 0;
  std::vector<uint8_t> plrd_present_block_flag;  // [i], by block, when plrd_level is 0
  std::vector<uint8_t> plrd_block_mode_minus1;   // [i]
};

// `maps` is point_local_reconstruction_information, `block_count` BlockCnt(TilePatch2dSizeX,
// TilePatch2dSizeY) of the patch: its size in patch packing blocks.
template <class V, class D>
Status point_local_reconstruction_data(V& v, D& d, const PlrInformation& plri,
                                       uint64_t block_count);

}  // namespace v3c
