// The descriptors of vpcc_patches.hpp and their instantiations.
#include "v3c/syntax/atlas/vpcc_patches.hpp"

#include "out_of_line_variant_members.hpp"

namespace v3c::detail {

Status vpcc_no_miv_extension(const Visitor& v, const AtlasTileContext& ctx, const char* what) {
  if (ctx.asps.asps_miv_extension_present_flag)
    return v.fail(std::string(what) + " (ISO/IEC 23090-12) is not parsed by this version");
  return {};
}

// The index of alternative T in VpccPatch.
template <class T, size_t I = 0>
constexpr size_t vpcc_patch_index() {
  if constexpr (std::is_same_v<T, std::variant_alternative_t<I, VpccPatch::Base>>) {
    return I;
  } else {
    return vpcc_patch_index<T, I + 1>();
  }
}

// The reference index of an inter or merge patch: coded when NumRefIdxActive > 1, else 0.
template <class V, class T>
Status vpcc_ref_index(V& v, const char* name, T& field, const AtlasTileContext& ctx) {
  const unsigned active = vpcc_num_ref_idx_active(ctx);
  if (active > 1) {
    TRY(v.ue(name, field));
    if (field >= active)
      v.diagnose(Severity::error, "ref-index-range",
                 std::string(name) + " " + std::to_string(field) +
                     " shall be less than NumRefIdxActive (" + std::to_string(active) + ")");
  } else {
    TRY(v.infer(name, field, 0));
  }
  return {};
}

// point_local_reconstruction_data of a patch whose size depends on a reference patch.
template <class V, class D>
Status vpcc_predicted_plr_data(V& v, D& plrd, const VpccPatch2d& r, const AtlasTileContext& ctx,
                               const char* what) {
  if (!r.known)
    return v.fail(std::string("point_local_reconstruction_data of this ") + what +
                  " needs the size of its reference patch, and the reference atlas frame was not "
                  "given to this parse");
  return point_local_reconstruction_data(v, plrd, ctx.asps.plr, vpcc_block_count(r, ctx));
}

}  // namespace v3c::detail

namespace v3c {

template <class V, class U>
Status patch_data_unit(V& v, U& u, const AtlasTileContext& ctx, VpccTileState& s) {
  auto scope = v.scope("patch_data_unit", "ISO/IEC 23090-5 8.3.7.3");
  const AtlasSequenceParameterSet& asps = ctx.asps;
  const AtlasTileHeader& ath = ctx.ath;
  TRY(v.ue("pdu_2d_pos_x", u.pdu_2d_pos_x));
  TRY(v.ue("pdu_2d_pos_y", u.pdu_2d_pos_y));
  TRY(v.ue("pdu_2d_size_x_minus1", u.pdu_2d_size_x_minus1));
  TRY(v.ue("pdu_2d_size_y_minus1", u.pdu_2d_size_y_minus1));
  const unsigned uv_bits = asps.asps_geometry_3d_bit_depth_minus1 + 1u;
  TRY(v.u(uv_bits, "pdu_3d_offset_u", u.pdu_3d_offset_u));
  TRY(v.u(uv_bits, "pdu_3d_offset_v", u.pdu_3d_offset_v));
  if (ath.ath_pos_min_d_quantizer > uv_bits)
    return v.fail("ath_pos_min_d_quantizer " + std::to_string(ath.ath_pos_min_d_quantizer) +
                  " leaves pdu_3d_offset_d fewer than 0 bits");
  TRY(v.u(uv_bits - ath.ath_pos_min_d_quantizer, "pdu_3d_offset_d", u.pdu_3d_offset_d));
  if (asps.asps_normal_axis_max_delta_value_enabled_flag) {
    const unsigned depth =
        (asps.asps_geometry_2d_bit_depth_minus1 < asps.asps_geometry_3d_bit_depth_minus1
             ? asps.asps_geometry_2d_bit_depth_minus1
             : asps.asps_geometry_3d_bit_depth_minus1) +
        1u;
    if (ath.ath_pos_delta_max_d_quantizer > depth)
      return v.fail("ath_pos_delta_max_d_quantizer " +
                    std::to_string(ath.ath_pos_delta_max_d_quantizer) +
                    " leaves pdu_3d_range_d fewer than 0 bits");
    TRY(v.u(depth - ath.ath_pos_delta_max_d_quantizer, "pdu_3d_range_d", u.pdu_3d_range_d));
  }
  TRY(v.u(ceil_log2(uint64_t{asps.asps_max_number_projections_minus1} + 1), "pdu_projection_id",
          u.pdu_projection_id));
  if (u.pdu_projection_id > asps.asps_max_number_projections_minus1)
    v.diagnose(Severity::error, "value-range",
               "pdu_projection_id " + std::to_string(u.pdu_projection_id) +
                   " exceeds asps_max_number_projections_minus1");
  TRY(v.u(asps.asps_use_eight_orientations_flag ? 3 : 1, "pdu_orientation_index",
          u.pdu_orientation_index));
  if (ctx.afps.afps_lod_mode_enabled_flag) {
    TRY(v.u(1, "pdu_lod_enabled_flag", u.pdu_lod_enabled_flag));
  } else {
    TRY(v.infer("pdu_lod_enabled_flag", u.pdu_lod_enabled_flag, 0));
  }
  if (u.pdu_lod_enabled_flag) {
    TRY(v.ue("pdu_lod_scale_x_minus1", u.pdu_lod_scale_x_minus1));
    TRY(v.ue("pdu_lod_scale_y_idc", u.pdu_lod_scale_y_idc));
  }
  const VpccPatch2d r = vpcc_patch_2d(u, ctx);
  if (asps.asps_plr_enabled_flag)
    TRY(point_local_reconstruction_data(v, u.plrd, asps.plr, vpcc_block_count(r, ctx)));
  TRY(detail::vpcc_no_miv_extension(v, ctx, "pdu_miv_extension"));
  s.add(r);
  return {};
}

template <class V, class U>
Status inter_patch_data_unit(V& v, U& u, const AtlasTileContext& ctx, VpccTileState& s) {
  auto scope = v.scope("inter_patch_data_unit", "ISO/IEC 23090-5 8.3.7.6");
  TRY(detail::vpcc_ref_index(v, "ipdu_ref_index", u.ipdu_ref_index, ctx));
  TRY(v.se("ipdu_patch_index", u.ipdu_patch_index));
  TRY(v.se("ipdu_2d_pos_x", u.ipdu_2d_pos_x));
  TRY(v.se("ipdu_2d_pos_y", u.ipdu_2d_pos_y));
  TRY(v.se("ipdu_2d_delta_size_x", u.ipdu_2d_delta_size_x));
  TRY(v.se("ipdu_2d_delta_size_y", u.ipdu_2d_delta_size_y));
  TRY(v.se("ipdu_3d_offset_u", u.ipdu_3d_offset_u));
  TRY(v.se("ipdu_3d_offset_v", u.ipdu_3d_offset_v));
  TRY(v.se("ipdu_3d_offset_d", u.ipdu_3d_offset_d));
  if (ctx.asps.asps_normal_axis_max_delta_value_enabled_flag)
    TRY(v.se("ipdu_3d_range_d", u.ipdu_3d_range_d));
  const VpccPatch2d r = vpcc_patch_2d(u, ctx, s);
  if (ctx.asps.asps_plr_enabled_flag)
    TRY(detail::vpcc_predicted_plr_data(v, u.plrd, r, ctx, "inter patch"));
  TRY(detail::vpcc_no_miv_extension(v, ctx, "ipdu_miv_extension"));
  s.add(r);
  return {};
}

template <class V, class U>
Status merge_patch_data_unit(V& v, U& u, unsigned p, const AtlasTileContext& ctx,
                             VpccTileState& s) {
  auto scope = v.scope("merge_patch_data_unit", "ISO/IEC 23090-5 8.3.7.5");
  const bool plr = ctx.asps.asps_plr_enabled_flag;
  bool override_plr = false;  // overridePlrFlag
  TRY(detail::vpcc_ref_index(v, "mpdu_ref_index", u.mpdu_ref_index, ctx));
  TRY(v.u(1, "mpdu_override_2d_params_flag", u.mpdu_override_2d_params_flag));
  if (u.mpdu_override_2d_params_flag) {
    TRY(v.se("mpdu_2d_pos_x", u.mpdu_2d_pos_x));
    TRY(v.se("mpdu_2d_pos_y", u.mpdu_2d_pos_y));
    TRY(v.se("mpdu_2d_delta_size_x", u.mpdu_2d_delta_size_x));
    TRY(v.se("mpdu_2d_delta_size_y", u.mpdu_2d_delta_size_y));
    override_plr = plr;
  } else {
    TRY(v.u(1, "mpdu_override_3d_params_flag", u.mpdu_override_3d_params_flag));
    if (u.mpdu_override_3d_params_flag) {
      TRY(v.se("mpdu_3d_offset_u", u.mpdu_3d_offset_u));
      TRY(v.se("mpdu_3d_offset_v", u.mpdu_3d_offset_v));
      TRY(v.se("mpdu_3d_offset_d", u.mpdu_3d_offset_d));
      if (ctx.asps.asps_normal_axis_max_delta_value_enabled_flag)
        TRY(v.se("mpdu_3d_range_d", u.mpdu_3d_range_d));
      if (plr) {
        TRY(v.u(1, "mpdu_override_plr_flag", u.mpdu_override_plr_flag));
        override_plr = u.mpdu_override_plr_flag;
      }
    }
  }
  const VpccPatch2d r = vpcc_patch_2d(u, p, ctx, s);
  if (override_plr && plr) TRY(detail::vpcc_predicted_plr_data(v, u.plrd, r, ctx, "merge patch"));
  TRY(detail::vpcc_no_miv_extension(v, ctx, "mpdu_miv_extension"));
  s.add(r);
  return {};
}

template <class V, class U>
Status skip_patch_data_unit(V& v, U& u, unsigned p, VpccTileState& s) {
  auto scope = v.scope("skip_patch_data_unit", "ISO/IEC 23090-5 8.3.7.4");
  s.add(vpcc_patch_2d(u, p, s));
  return {};
}

template <class V, class U>
Status raw_patch_data_unit(V& v, U& u, const AtlasTileContext& ctx, VpccTileState& s) {
  auto scope = v.scope("raw_patch_data_unit", "ISO/IEC 23090-5 8.3.7.7");
  if (vpcc_tile_has_auxiliary_video(ctx)) {
    TRY(v.u(1, "rpdu_patch_in_auxiliary_video_flag", u.rpdu_patch_in_auxiliary_video_flag));
  } else {
    TRY(v.infer("rpdu_patch_in_auxiliary_video_flag", u.rpdu_patch_in_auxiliary_video_flag, 0));
  }
  TRY(v.ue("rpdu_2d_pos_x", u.rpdu_2d_pos_x));
  TRY(v.ue("rpdu_2d_pos_y", u.rpdu_2d_pos_y));
  TRY(v.ue("rpdu_2d_size_x_minus1", u.rpdu_2d_size_x_minus1));
  TRY(v.ue("rpdu_2d_size_y_minus1", u.rpdu_2d_size_y_minus1));
  const unsigned bits = vpcc_raw_3d_offset_bits(ctx);
  if (bits > 32) return v.fail("rpdu_3d_offset_u would be longer than 32 bits");
  TRY(v.u(bits, "rpdu_3d_offset_u", u.rpdu_3d_offset_u));
  TRY(v.u(bits, "rpdu_3d_offset_v", u.rpdu_3d_offset_v));
  TRY(v.u(bits, "rpdu_3d_offset_d", u.rpdu_3d_offset_d));
  TRY(v.ue("rpdu_points_minus1", u.rpdu_points_minus1));
  s.add(vpcc_block_patch_2d(u.rpdu_2d_pos_x, u.rpdu_2d_pos_y, u.rpdu_2d_size_x_minus1,
                            u.rpdu_2d_size_y_minus1, u.rpdu_patch_in_auxiliary_video_flag, ctx));
  return {};
}

template <class V, class U>
Status eom_patch_data_unit(V& v, U& u, const AtlasTileContext& ctx, VpccTileState& s) {
  auto scope = v.scope("eom_patch_data_unit", "ISO/IEC 23090-5 8.3.7.8");
  if (vpcc_tile_has_auxiliary_video(ctx)) {
    TRY(v.u(1, "epdu_patch_in_auxiliary_video_flag", u.epdu_patch_in_auxiliary_video_flag));
  } else {
    TRY(v.infer("epdu_patch_in_auxiliary_video_flag", u.epdu_patch_in_auxiliary_video_flag, 0));
  }
  TRY(v.ue("epdu_2d_pos_x", u.epdu_2d_pos_x));
  TRY(v.ue("epdu_2d_pos_y", u.epdu_2d_pos_y));
  TRY(v.ue("epdu_2d_size_x_minus1", u.epdu_2d_size_x_minus1));
  TRY(v.ue("epdu_2d_size_y_minus1", u.epdu_2d_size_y_minus1));
  TRY(v.ue("epdu_patch_count_minus1", u.epdu_patch_count_minus1));
  const uint64_t count = uint64_t{u.epdu_patch_count_minus1} + 1;
  TRY(v.resize(u.associations, count, 2, "epdu_patch_count_minus1"));
  for (uint64_t i = 0; i < count; ++i) {
    auto& a = u.associations[i];
    TRY(v.ue(Name("epdu_associated_patch_idx", i), a.epdu_associated_patch_idx));
    TRY(v.ue(Name("epdu_points", i), a.epdu_points));
  }
  s.add(vpcc_block_patch_2d(u.epdu_2d_pos_x, u.epdu_2d_pos_y, u.epdu_2d_size_x_minus1,
                            u.epdu_2d_size_y_minus1, u.epdu_patch_in_auxiliary_video_flag, ctx));
  return {};
}

}  // namespace v3c

namespace v3c::detail {

// The alternative T of a patch: made when reading, looked up when writing, where a patch that
// holds another alternative is a clear failure.
template <class T, class V, class P, class F>
Status vpcc_patch_as(V& v, P& patch, unsigned p, uint64_t ath_type, unsigned mode, F visit) {
  if constexpr (V::reading) {
    return visit(patch.template emplace<T>());
  } else {
    auto* t = std::get_if<T>(&patch);
    if (!t)
      return v.fail("patch " + std::to_string(p) + " has atdu_patch_mode " + std::to_string(mode) +
                    " (" + vpcc_patch_mode_name(ath_type, mode) + "), which needs a " +
                    vpcc_patch_structure_name(vpcc_patch_index<T>()) +
                    ", but the structure holds a " + vpcc_patch_structure_name(patch.index()));
    return visit(*t);
  }
}

}  // namespace v3c::detail

namespace v3c {

template <class V, class P>
Status vpcc_patch_information_data(V& v, P& patch, unsigned p, unsigned patch_mode,
                                   const AtlasTileContext& ctx, VpccTileState& s) {
  using M = VpccPatchMode;
  const uint32_t type = ctx.ath.ath_type;
  if (type != I_TILE && type != P_TILE) {
    const char* name = atlas_tile_type_name(type);
    return v.fail("ath_type " + std::to_string(type) + " (" + (name ? name : "reserved") +
                  ") has no V-PCC patch data units");
  }
  const char* mode_name = vpcc_patch_mode_name(type, patch_mode);
  if (!mode_name || patch_mode == M::I_END)
    return v.fail("atdu_patch_mode " + std::to_string(patch_mode) + " of patch " +
                  std::to_string(p) + " is " + (mode_name ? "the end mode" : "reserved") + " in a" +
                  (type == I_TILE ? "n I_TILE" : " P_TILE") + ": no patch data unit");
  const bool raw = type == I_TILE ? patch_mode == M::I_RAW : patch_mode == M::P_RAW;
  const bool eom = type == I_TILE ? patch_mode == M::I_EOM : patch_mode == M::P_EOM;
  if (raw && !ctx.asps.asps_raw_patch_enabled_flag)
    v.diagnose(Severity::error, "raw-patch-disabled",
               std::string(mode_name) + " patch while asps_raw_patch_enabled_flag is 0");
  if (eom && !ctx.asps.asps_eom_patch_enabled_flag)
    v.diagnose(Severity::error, "eom-patch-disabled",
               std::string(mode_name) + " patch while asps_eom_patch_enabled_flag is 0");
  const bool intra = type == I_TILE ? patch_mode == M::I_INTRA : patch_mode == M::P_INTRA;
  if (raw)
    return detail::vpcc_patch_as<RawPatchDataUnit>(
        v, patch, p, type, patch_mode, [&](auto& u) { return raw_patch_data_unit(v, u, ctx, s); });
  if (eom)
    return detail::vpcc_patch_as<EomPatchDataUnit>(
        v, patch, p, type, patch_mode, [&](auto& u) { return eom_patch_data_unit(v, u, ctx, s); });
  if (intra)
    return detail::vpcc_patch_as<PatchDataUnit>(
        v, patch, p, type, patch_mode, [&](auto& u) { return patch_data_unit(v, u, ctx, s); });
  if (patch_mode == M::P_INTER)
    return detail::vpcc_patch_as<InterPatchDataUnit>(v, patch, p, type, patch_mode, [&](auto& u) {
      return inter_patch_data_unit(v, u, ctx, s);
    });
  if (patch_mode == M::P_MERGE)
    return detail::vpcc_patch_as<MergePatchDataUnit>(v, patch, p, type, patch_mode, [&](auto& u) {
      return merge_patch_data_unit(v, u, p, ctx, s);
    });
  return detail::vpcc_patch_as<SkipPatchDataUnit>(
      v, patch, p, type, patch_mode, [&](auto& u) { return skip_patch_data_unit(v, u, p, s); });
}

template <class V, class P>
Status vpcc_patch_information_data(V& v, P& patch, unsigned p, unsigned patch_mode,
                                   const AtlasTileContext& ctx) {
  VpccTileState s;
  s.record = false;
  return vpcc_patch_information_data(v, patch, p, patch_mode, ctx, s);
}

template Status eom_patch_data_unit(Measurer&, const EomPatchDataUnit&, const AtlasTileContext&,
                                    VpccTileState&);
template Status eom_patch_data_unit(Reader&, EomPatchDataUnit&, const AtlasTileContext&,
                                    VpccTileState&);
template Status eom_patch_data_unit(Writer&, EomPatchDataUnit&, const AtlasTileContext&,
                                    VpccTileState&);
template Status eom_patch_data_unit(Writer&, const EomPatchDataUnit&, const AtlasTileContext&,
                                    VpccTileState&);
template Status inter_patch_data_unit(Measurer&, const InterPatchDataUnit&, const AtlasTileContext&,
                                      VpccTileState&);
template Status inter_patch_data_unit(Reader&, InterPatchDataUnit&, const AtlasTileContext&,
                                      VpccTileState&);
template Status inter_patch_data_unit(Writer&, InterPatchDataUnit&, const AtlasTileContext&,
                                      VpccTileState&);
template Status inter_patch_data_unit(Writer&, const InterPatchDataUnit&, const AtlasTileContext&,
                                      VpccTileState&);
template Status patch_data_unit(Measurer&, const PatchDataUnit&, const AtlasTileContext&,
                                VpccTileState&);
template Status patch_data_unit(Reader&, PatchDataUnit&, const AtlasTileContext&, VpccTileState&);
template Status patch_data_unit(Writer&, PatchDataUnit&, const AtlasTileContext&, VpccTileState&);
template Status patch_data_unit(Writer&, const PatchDataUnit&, const AtlasTileContext&,
                                VpccTileState&);
template Status vpcc_patch_information_data(Measurer&, const VpccPatch&, unsigned int, unsigned int,
                                            const AtlasTileContext&, VpccTileState&);
template Status vpcc_patch_information_data(Reader&, VpccPatch&, unsigned int, unsigned int,
                                            const AtlasTileContext&, VpccTileState&);
template Status vpcc_patch_information_data(Writer&, VpccPatch&, unsigned int, unsigned int,
                                            const AtlasTileContext&);
template Status vpcc_patch_information_data(Writer&, VpccPatch&, unsigned int, unsigned int,
                                            const AtlasTileContext&, VpccTileState&);
template Status vpcc_patch_information_data(Writer&, const VpccPatch&, unsigned int, unsigned int,
                                            const AtlasTileContext&, VpccTileState&);

// The members of VpccPatch, compiled here only (out_of_line_variant.hpp).
template class OutOfLineVariant<std::monostate, PatchDataUnit, InterPatchDataUnit,
                                MergePatchDataUnit, SkipPatchDataUnit, RawPatchDataUnit,
                                EomPatchDataUnit>;

}  // namespace v3c
