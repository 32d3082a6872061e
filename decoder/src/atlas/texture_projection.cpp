#include "texture_projection.hpp"
#include "../element_at.hpp"

#include <cmath>

namespace v3c::decoder {
namespace {

// base + delta, wrapping (what the model's size_t and uint64_t arithmetic does).
uint64_t offset(uint64_t base, int64_t delta) { return base + static_cast<uint64_t>(delta); }

void start(uint64_t upscale_minus1, uint8_t downscale, uint32_t count_minus1,
           TextureProjection& out) {
  out.present = true;
  out.frame_upscale = static_cast<int64_t>(model_u40(upscale_minus1) + 1);
  out.frame_downscale = downscale;
  out.frame_scale = static_cast<double>(out.frame_upscale) / std::pow(2, downscale);
  out.subpatches.assign(uint64_t{count_minus1} + 1, ProjectionSubpatch{});
}

void raw(const SubpatchRawInformation& sri, const AtlasSequenceParameterSet& asps,
         ProjectionSubpatch& s) {
  s.projection_id = raw_projection_id(asps);
  s.num_raw_uv_minus1 = sri.sri_num_raw_uv_minus1;
  const double bits = asps.vdmc.asve_projection_raw_texcoord_bit_depth_minus1 + 1;
  const double iscale = 1.0 / (std::pow(2.0, bits) - 1.0);
  s.u.clear();
  s.v.clear();
  for (size_t i = 0; i < sri.sri_u_coord.size() && i < sri.sri_v_coord.size(); ++i) {
    s.u.push_back(static_cast<float>(sri.sri_u_coord[i] * iscale));
    s.v.push_back(static_cast<float>(sri.sri_v_coord[i] * iscale));
  }
}

// A projected sub-patch; its sizes are differences to the previous projected one's, if any.
void projected(const SubpatchInformation& si, const ProjectionSubpatch* previous,
               ProjectionSubpatch& s) {
  s.projection_id = si.si_projection_id;
  s.orientation_id = si.si_orientation_id;
  s.pos_x = si.si_2d_pos_x;
  s.pos_y = si.si_2d_pos_y;
  s.bias_x = si.si_2d_pos_bias_x;
  s.bias_y = si.si_2d_pos_bias_y;
  s.size_x_minus1 = offset(previous ? previous->size_x_minus1 : 0, si.si_2d_size_x_minus1);
  s.size_y_minus1 = offset(previous ? previous->size_y_minus1 : 0, si.si_2d_size_y_minus1);
  s.scale_present = si.si_scale_present_flag;
  if (s.scale_present) s.subpatch_scale = si.si_subpatch_scale;
}

}  // namespace

void decode_texture_projection(const TextureProjectionInformation& tpi,
                               const AtlasSequenceParameterSet& asps, TextureProjection& out) {
  start(tpi.tpi_frame_upscale_minus1, tpi.tpi_frame_downscale, tpi.tpi_subpatch_count_minus1, out);
  size_t previous = 0;  // the model starts from sub-patch 0 whatever it is
  for (size_t idx = 0; idx < out.subpatches.size(); ++idx) {
    ProjectionSubpatch& s = out.subpatches[idx];
    s.face_id = static_cast<int32_t>(element_at(tpi.tpi_face_id2subpatch_idx, idx));
    if (tpi.tpi_subpatch_raw_enable_flag && element_at(tpi.tpi_subpatch_raw_present_flag, idx)) {
      raw(element_at(tpi.subpatch_raw, idx), asps, s);
    } else {
      projected(element_at(tpi.subpatch, idx), idx > 0 ? &out.subpatches[previous] : nullptr, s);
      previous = idx;
    }
  }
}

void decode_texture_projection_inter(const TextureProjectionInterInformation& tpii,
                                     const AtlasSequenceParameterSet& asps,
                                     const TextureProjection& reference, TextureProjection& out) {
  start(tpii.tpii_frame_upscale_minus1, tpii.tpii_frame_downscale, tpii.tpii_subpatch_count_minus1,
        out);
  size_t previous = 0;
  for (size_t idx = 0; idx < out.subpatches.size(); ++idx) {
    ProjectionSubpatch& s = out.subpatches[idx];
    s.face_id = static_cast<int32_t>(element_at(tpii.tpii_face_id2subpatch_idx, idx));
    if (tpii.tpii_subpatch_inter_enable_flag && element_at(tpii.tpii_update_flag, idx)) {
      const SubpatchInterInformation d = element_at(tpii.subpatch_inter, idx);
      const int64_t from = static_cast<int64_t>(idx) + d.sii_subpatch_idx_diff;
      const ProjectionSubpatch r = from >= 0
                                       ? element_at(reference.subpatches, static_cast<size_t>(from))
                                       : ProjectionSubpatch{};
      s.projection_id = r.projection_id;
      s.orientation_id = r.orientation_id;
      s.pos_x = offset(r.pos_x, d.sii_2d_pos_x_delta);
      s.pos_y = offset(r.pos_y, d.sii_2d_pos_y_delta);
      s.bias_x = offset(r.bias_x, d.sii_2d_pos_bias_x_delta);
      s.bias_y = offset(r.bias_y, d.sii_2d_pos_bias_y_delta);
      s.size_x_minus1 = offset(r.size_x_minus1, d.sii_2d_size_x_delta);
      s.size_y_minus1 = offset(r.size_y_minus1, d.sii_2d_size_y_delta);
      s.scale_present = r.scale_present;
      if (s.scale_present) s.subpatch_scale = r.subpatch_scale;
    } else if (tpii.tpii_subpatch_raw_enable_flag &&
               element_at(tpii.tpii_subpatch_raw_present_flag, idx)) {
      raw(element_at(tpii.subpatch_raw, idx), asps, s);
    } else {
      projected(element_at(tpii.subpatch, idx), idx > 0 ? &out.subpatches[previous] : nullptr, s);
      previous = idx;
    }
  }
}

void decode_texture_projection_merge(const TextureProjectionMergeInformation& tpmi,
                                     TextureProjection& out) {
  if (!tpmi.tpmi_subpatch_merge_present_flag) return;
  for (const SubpatchMergeInformation& m : tpmi.subpatch_merge) {
    if (m.smi_subpatch_idx >= out.subpatches.size()) continue;
    ProjectionSubpatch& s = out.subpatches[m.smi_subpatch_idx];
    s.pos_x = offset(s.pos_x, m.smi_2d_pos_x_delta);
    s.pos_y = offset(s.pos_y, m.smi_2d_pos_y_delta);
    s.bias_x = offset(s.bias_x, m.smi_2d_pos_bias_x_delta);
    s.bias_y = offset(s.bias_y, m.smi_2d_pos_bias_y_delta);
    s.size_x_minus1 = offset(s.size_x_minus1, m.smi_2d_size_x_delta);
    s.size_y_minus1 = offset(s.size_y_minus1, m.smi_2d_size_y_delta);
  }
}

}  // namespace v3c::decoder
