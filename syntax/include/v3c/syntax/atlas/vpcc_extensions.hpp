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
Status asps_vpcc_extension(V& v, E& e, const A& asps) {
  auto scope = v.scope("asps_vpcc_extension", "ISO/IEC 23090-5 H.7.3.6.1.1");
  TRY(v.u(1, "asps_vpcc_remove_duplicate_point_enabled_flag",
          e.asps_vpcc_remove_duplicate_point_enabled_flag));
  if (asps.asps_pixel_deinterleaving_enabled_flag || asps.asps_plr_enabled_flag)
    TRY(v.ue("asps_vpcc_surface_thickness_minus1", e.asps_vpcc_surface_thickness_minus1));
  return {};
}

template <class V, class P>
Status point_local_reconstruction_information(V& v, P& p, unsigned map_count_minus1) {
  auto scope = v.scope("point_local_reconstruction_information", "ISO/IEC 23090-5 8.3.6.1.2");
  TRY(v.resize(p.maps, map_count_minus1 + 1u, 1, "asps_map_count_minus1"));
  for (unsigned j = 0; j <= map_count_minus1; ++j) {
    auto& m = p.maps[j];
    TRY(v.u(1, Name("plri_map_present_flag", j), m.plri_map_present_flag));
    if (!m.plri_map_present_flag) continue;
    TRY(v.u(4, Name("plri_number_of_modes_minus1", j), m.plri_number_of_modes_minus1));
    const unsigned modes = m.plri_number_of_modes_minus1 + 1u;
    TRY(v.resize(m.plri_interpolate_flag, modes, 6, "plri_number_of_modes_minus1"));
    TRY(v.resize(m.plri_filling_flag, modes, 0, "plri_number_of_modes_minus1"));
    TRY(v.resize(m.plri_minimum_depth, modes, 0, "plri_number_of_modes_minus1"));
    TRY(v.resize(m.plri_neighbour_minus1, modes, 0, "plri_number_of_modes_minus1"));
    for (unsigned i = 0; i < modes; ++i) {
      TRY(v.u(1, Name("plri_interpolate_flag", j, i), m.plri_interpolate_flag[i]));
      TRY(v.u(1, Name("plri_filling_flag", j, i), m.plri_filling_flag[i]));
      TRY(v.u(2, Name("plri_minimum_depth", j, i), m.plri_minimum_depth[i]));
      TRY(v.u(2, Name("plri_neighbour_minus1", j, i), m.plri_neighbour_minus1[i]));
    }
    TRY(v.u(6, Name("plri_block_threshold_per_patch_minus1", j),
            m.plri_block_threshold_per_patch_minus1));
  }
  return {};
}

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
                                       uint64_t block_count) {
  auto scope = v.scope("point_local_reconstruction_data", "ISO/IEC 23090-5 8.3.7.9");
  TRY(v.resize(d, plri.maps.size(), 0, "asps_map_count_minus1"));
  for (size_t j = 0; j < plri.maps.size(); ++j) {
    const PlrMapInformation& m = plri.maps[j];
    if (!m.plri_map_present_flag) continue;
    auto& e = d[j];
    if (block_count > m.plri_block_threshold_per_patch_minus1 + 1u) {
      TRY(v.u(1, Name("plrd_level", j), e.plrd_level));
    } else {
      TRY(v.infer(Name("plrd_level", j), e.plrd_level, 1));
    }
    const unsigned bits = m.mode_bits();
    if (!e.plrd_level) {
      TRY(v.resize(e.plrd_present_block_flag, block_count, 1, "BlockCnt"));
      TRY(v.resize(e.plrd_block_mode_minus1, block_count, 0, "BlockCnt"));
      for (uint64_t i = 0; i < block_count; ++i) {
        TRY(v.u(1, Name("plrd_present_block_flag", j, i), e.plrd_present_block_flag[i]));
        if (e.plrd_present_block_flag[i])
          TRY(v.u(bits, Name("plrd_block_mode_minus1", j, i), e.plrd_block_mode_minus1[i]));
      }
    } else {
      TRY(v.u(1, Name("plrd_present_flag", j), e.plrd_present_flag));
      if (e.plrd_present_flag) TRY(v.u(bits, Name("plrd_mode_minus1", j), e.plrd_mode_minus1));
    }
  }
  return {};
}

}  // namespace v3c
