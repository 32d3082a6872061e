// The descriptors of v3c_parameter_set.hpp and their instantiations.
#include "v3c/syntax/v3c/v3c_parameter_set.hpp"

namespace v3c {

bool looks_like_typed_vps_extensions(const BitReader& at_count, bool prefer_typed) {
  BitReader br = at_count;
  const uint64_t count = br.read(8);
  if (!br.error() && count == 0) return prefer_typed;
  const uint64_t total = br.read_ue() + 1;
  if (br.error()) return false;
  uint64_t used = 0;
  for (uint64_t i = 0; i < count; ++i) {
    br.read(8);
    const uint64_t length = br.read(16);
    if (br.error()) return false;
    used += 3 + length;
    if (used > total || length * 8 > br.bits_left()) return false;
    br.seek(br.position() + length * 8);
  }
  return used == total;
}

template <class V, class A>
Status vps_atlas(V& v, A& a) {
  TRY(v.u(6, "vps_atlas_id", a.vps_atlas_id));
  const unsigned j = a.vps_atlas_id;
  TRY(v.ue(Name("vps_frame_width", j), a.vps_frame_width));
  TRY(v.ue(Name("vps_frame_height", j), a.vps_frame_height));
  TRY(v.u(4, Name("vps_map_count_minus1", j), a.vps_map_count_minus1));
  if (a.vps_map_count_minus1 > 0) {
    TRY(v.u(1, Name("vps_multiple_map_streams_present_flag", j),
            a.vps_multiple_map_streams_present_flag));
  } else {
    TRY(v.infer(Name("vps_multiple_map_streams_present_flag", j),
                a.vps_multiple_map_streams_present_flag, 0));
  }
  const unsigned maps = a.vps_map_count_minus1 + 1u;
  TRY(v.resize(a.vps_map_absolute_coding_enabled_flag, maps, 0, "vps_map_count_minus1"));
  TRY(v.resize(a.vps_map_predictor_index_diff, maps, 0, "vps_map_count_minus1"));
  TRY(v.infer(Name("vps_map_absolute_coding_enabled_flag", j, 0),
              a.vps_map_absolute_coding_enabled_flag[0], 1));
  for (unsigned i = 1; i < maps; ++i) {
    if (a.vps_multiple_map_streams_present_flag) {
      TRY(v.u(1, Name("vps_map_absolute_coding_enabled_flag", j, i),
              a.vps_map_absolute_coding_enabled_flag[i]));
    } else {
      TRY(v.infer(Name("vps_map_absolute_coding_enabled_flag", j, i),
                  a.vps_map_absolute_coding_enabled_flag[i], 1));
    }
    if (a.vps_map_absolute_coding_enabled_flag[i] == 0)
      TRY(v.ue(Name("vps_map_predictor_index_diff", j, i), a.vps_map_predictor_index_diff[i]));
  }
  TRY(v.u(1, Name("vps_auxiliary_video_present_flag", j), a.vps_auxiliary_video_present_flag));
  TRY(v.u(1, Name("vps_occupancy_video_present_flag", j), a.vps_occupancy_video_present_flag));
  TRY(v.u(1, Name("vps_geometry_video_present_flag", j), a.vps_geometry_video_present_flag));
  TRY(v.u(1, Name("vps_attribute_video_present_flag", j), a.vps_attribute_video_present_flag));
  if (a.vps_occupancy_video_present_flag) TRY(occupancy_information(v, a.occupancy, j));
  if (a.vps_geometry_video_present_flag)
    TRY(geometry_information(v, a.geometry, j, a.vps_auxiliary_video_present_flag));
  if (a.vps_attribute_video_present_flag)
    TRY(attribute_information(v, a.attribute, j, a.vps_auxiliary_video_present_flag,
                              a.vps_map_count_minus1));
  return {};
}

template <class V, class S>
Status vps_typed_extension(V& v, S& s, size_t i) {
  auto& e = s.extensions[i];
  auto scope = v.scope(Name("vps_extension", i));
  TRY(v.u(8, "vps_extension_type", e.vps_extension_type, names::vps_extension_type));
  TRY(v.u(16, "vps_extension_length", e.vps_extension_length));
  Range r;
  TRY(v.enter(e.vps_extension_length, "vps_extension", r));
  const uint64_t start = v.position();
  switch (e.vps_extension_type) {
    case VPS_EXT_PACKED:
      TRY(vps_packed_video_extension(v, e.packed, s.atlases));
      break;
    case VPS_EXT_VDMC:
      TRY(vps_vdmc_extension(v, e.vdmc, s.atlases, [&](size_t k, bool consistent) {
        return detail::attribute_nominal_frame_size_count(s, i, k, consistent);
      }));
      break;
    default:
      v.diagnose(Severity::info, "vps-extension-not-parsed",
                 "VPS extension type " + std::to_string(e.vps_extension_type) +
                     " is kept as bytes, not parsed");
      TRY(v.bytes("vps_extension_data_byte", e.vps_extension_data_byte, e.vps_extension_length));
      break;
  }
  TRY(v.length_alignment(start));
  return v.leave(r);
}

template <class V, class S>
Status v3c_parameter_set(V& v, S& s) {
  auto scope = v.scope("v3c_parameter_set", "ISO/IEC 23090-5 8.3.4.1");
  TRY(profile_tier_level(v, s.ptl));
  TRY(v.u(4, "vps_v3c_parameter_set_id", s.vps_v3c_parameter_set_id));
  TRY(v.reserved(8, "vps_reserved_zero_8bits", s.vps_reserved_zero_8bits));
  TRY(v.u(6, "vps_atlas_count_minus1", s.vps_atlas_count_minus1));
  TRY(v.resize(s.atlases, s.vps_atlas_count_minus1 + 1u, 24, "vps_atlas_count_minus1"));
  for (auto& a : s.atlases) TRY(vps_atlas(v, a));
  TRY(v.u(1, "vps_extension_present_flag", s.vps_extension_present_flag));
  if (s.vps_extension_present_flag) {
    if constexpr (V::reading)
      s.typed_extensions = looks_like_typed_vps_extensions(
          v.bits(), names::is_vdmc_toolset(s.ptl.ptl_profile_toolset_idc));
    TRY(v.u(8, s.typed_extensions ? "vps_extension_count" : "vps_extension_8bits",
            s.vps_extension_count));
  }
  if (s.vps_extension_count) {
    TRY(v.ue("vps_extension_length_minus1", s.vps_extension_length_minus1));
    Range all;
    TRY(v.enter(uint64_t{s.vps_extension_length_minus1} + 1, "the VPS extensions", all));
    if (s.typed_extensions) {
      TRY(v.resize(s.extensions, s.vps_extension_count, 24, "vps_extension_count"));
      for (size_t i = 0; i < s.extensions.size(); ++i) TRY(vps_typed_extension(v, s, i));
    } else {
      TRY(v.bytes("vps_extension_data_byte", s.vps_extension_data_byte,
                  uint64_t{s.vps_extension_length_minus1} + 1));
    }
    TRY(v.leave(all));
  }
  TRY(v.byte_alignment());
  return {};
}

template Status v3c_parameter_set(Measurer&, V3cParameterSet&);
template Status v3c_parameter_set(Measurer&, const V3cParameterSet&);
template Status v3c_parameter_set(Reader&, V3cParameterSet&);
template Status v3c_parameter_set(Writer&, V3cParameterSet&);
template Status v3c_parameter_set(Writer&, const V3cParameterSet&);
template Status vps_atlas(Measurer&, VpsAtlas&);
template Status vps_atlas(Measurer&, const VpsAtlas&);
template Status vps_atlas(Reader&, VpsAtlas&);
template Status vps_atlas(Writer&, VpsAtlas&);
template Status vps_atlas(Writer&, const VpsAtlas&);

}  // namespace v3c
