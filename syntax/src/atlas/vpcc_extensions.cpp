// The descriptors of vpcc_extensions.hpp and their instantiations.
#include "v3c/syntax/atlas/vpcc_extensions.hpp"
#include "v3c/syntax/atlas/asps.hpp"

namespace v3c {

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

template Status asps_vpcc_extension(Measurer&, const AspsVpccExtension&,
                                    const AtlasSequenceParameterSet&);
template Status asps_vpcc_extension(Reader&, AspsVpccExtension&, const AtlasSequenceParameterSet&);
template Status asps_vpcc_extension(Writer&, AspsVpccExtension&, const AtlasSequenceParameterSet&);
template Status asps_vpcc_extension(Writer&, const AspsVpccExtension&,
                                    const AtlasSequenceParameterSet&);
template Status point_local_reconstruction_data(
    Measurer&, const std::vector<PlrMapData, std::allocator<PlrMapData> >&, const PlrInformation&,
    uint64_t);
template Status point_local_reconstruction_data(
    Reader&, std::vector<PlrMapData, std::allocator<PlrMapData> >&, const PlrInformation&,
    uint64_t);
template Status point_local_reconstruction_data(
    Writer&, const std::vector<PlrMapData, std::allocator<PlrMapData> >&, const PlrInformation&,
    uint64_t);
template Status point_local_reconstruction_data(
    Writer&, std::vector<PlrMapData, std::allocator<PlrMapData> >&, const PlrInformation&,
    uint64_t);
template Status point_local_reconstruction_information(Measurer&, const PlrInformation&,
                                                       unsigned int);
template Status point_local_reconstruction_information(Reader&, PlrInformation&, unsigned int);
template Status point_local_reconstruction_information(Writer&, PlrInformation&, unsigned int);
template Status point_local_reconstruction_information(Writer&, const PlrInformation&,
                                                       unsigned int);

}  // namespace v3c
