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

template <class V, class O>
Status displ_iq_offset(V& v, O& o, unsigned i, unsigned j, unsigned k) {
  TRY(v.u(1, Name("dh_iq_offset_sign", i, j, k), o.dh_iq_offset_sign));
  TRY(v.se(Name("dh_iq_offset_first_precision", i, j, k), o.dh_iq_offset_first_precision));
  TRY(v.se(Name("dh_iq_offset_second_precision", i, j, k), o.dh_iq_offset_second_precision));
  return {};
}

// The per-LoD part: vertex counts and subblock splits, quantization, inverse quantization offsets.
template <class V, class H>
Status displacement_header_lods(V& v, H& h, const DisplSequenceParameterSet& dsps) {
  const unsigned lods = h.lod_count();
  TRY(v.resize(h.dh_vertex_count_lod, lods, 2, "levels of detail"));
  TRY(v.resize(h.dh_lod_split_flag, lods, 0, "levels of detail"));
  TRY(v.resize(h.dh_num_subblock_lod_minus1, lods, 0, "levels of detail"));
  for (unsigned i = 0; i < lods; ++i) {
    TRY(v.ue(Name("dh_vertex_count_lod", i), h.dh_vertex_count_lod[i]));
    TRY(v.u(1, Name("dh_lod_split_flag", i), h.dh_lod_split_flag[i]));
    if (h.dh_lod_split_flag[i]) {
      TRY(v.u(8, Name("dh_num_subblock_lod_minus1", i), h.dh_num_subblock_lod_minus1[i]));
    } else {
      TRY(v.infer(Name("dh_num_subblock_lod_minus1", i), h.dh_num_subblock_lod_minus1[i], 0));
    }
  }
  const unsigned components = dsps.components();
  if (h.dh_quantization_override_flag)
    TRY(displ_quantization_parameters(v, h.quantization, lods, components));
  if (!dsps.dsps_inverse_quantization_offset_present_flag) return {};
  TRY(v.u(1, "dh_iq_offset_flag", h.dh_iq_offset_flag));
  if (!h.dh_iq_offset_flag) return {};
  TRY(v.resize(h.iq_offsets, lods, 3 * components * 3, "levels of detail"));
  for (unsigned i = 0; i < lods; ++i) {
    TRY(v.resize(h.iq_offsets[i], components, 9, "components"));
    for (unsigned j = 0; j < components; ++j)
      for (unsigned k = 0; k < 3; ++k) TRY(displ_iq_offset(v, h.iq_offsets[i][j][k], i, j, k));
  }
  return {};
}

// `find_dfps(id)` and `find_dsps(id)` give the parameter sets received so far (or nullptr); the
// ones the header activates are returned in `active`.
template <class V, class H, class FindDsps, class FindDfps>
Status displacement_header(V& v, H& h, unsigned nal_unit_type, FindDsps find_dsps,
                           FindDfps find_dfps, DisplacementActiveSets& active) {
  auto scope = v.scope("displacement_header", "ISO/IEC 23090-29 J.7.1.2");
  if (is_irap_nal_unit(nal_unit_type))
    TRY(v.u(1, "dh_no_output_of_prior_displ_frames_flag",
            h.dh_no_output_of_prior_displ_frames_flag));
  TRY(v.ue("dh_displ_frame_parameter_set_id", h.dh_displ_frame_parameter_set_id));
  active.dfps = find_dfps(h.dh_displ_frame_parameter_set_id);
  if (!active.dfps)
    return v.fail("missing-parameter-set",
                  "dh_displ_frame_parameter_set_id " +
                      std::to_string(h.dh_displ_frame_parameter_set_id) +
                      " names no displacement frame parameter set received before");
  const DisplFrameParameterSet& dfps = *active.dfps;
  active.dsps = find_dsps(dfps.dfps_displ_sequence_parameter_set_id);
  if (!active.dsps)
    return v.fail("missing-parameter-set",
                  "the displacement frame parameter set names displacement sequence "
                  "parameter set " +
                      std::to_string(dfps.dfps_displ_sequence_parameter_set_id) +
                      ", which was not received");
  const DisplSequenceParameterSet& dsps = *active.dsps;

  const uint64_t id_bits = dfps.information.id_bits();
  if (id_bits > 32) return v.fail("dh_displ_id longer than 32 bits");
  if (id_bits) {
    TRY(v.u(static_cast<unsigned>(id_bits), "dh_displ_id", h.dh_displ_id));
  } else {
    TRY(v.infer("dh_displ_id", h.dh_displ_id, 0));
  }
  TRY(v.ue("dh_type", h.dh_type, names::displacement_type));
  if (h.dh_type > kNoDataDispl) {
    v.diagnose(Severity::error, "reserved-value",
               "dh_type " + std::to_string(h.dh_type) + " is reserved");
    return v.fail("dh_type " + std::to_string(h.dh_type) +
                  " is reserved: its displacement data unit cannot be read");
  }
  if (dfps.dfps_output_flag_present_flag)
    TRY(v.u(1, "dh_displ_output_flag", h.dh_displ_output_flag));
  TRY(v.u(dsps.dfoc_bits(), "dh_displ_frm_order_cnt_lsb", h.dh_displ_frm_order_cnt_lsb));

  const uint32_t lists = dsps.dsps_num_ref_displ_frame_lists_in_dsps;
  if (lists > 0) {
    TRY(v.u(1, "dh_ref_displ_frame_list_dsps_flag", h.dh_ref_displ_frame_list_dsps_flag));
  } else {
    TRY(v.infer("dh_ref_displ_frame_list_dsps_flag", h.dh_ref_displ_frame_list_dsps_flag, 0));
  }
  if (!h.dh_ref_displ_frame_list_dsps_flag) {
    TRY(displ_ref_list_struct(v, h.ref_list, lists, dsps.dsps_long_term_ref_displ_frames_flag,
                              dsps.dfoc_bits()));
  } else if (lists > 1) {
    TRY(v.u(ceil_log2(lists), "dh_ref_displ_frame_list_idx", h.dh_ref_displ_frame_list_idx));
    if (h.dh_ref_displ_frame_list_idx >= lists)
      return v.fail("dh_ref_displ_frame_list_idx " + std::to_string(h.dh_ref_displ_frame_list_idx) +
                    " names no list of the " + std::to_string(lists) + " in the DSPS");
  } else {
    TRY(v.infer("dh_ref_displ_frame_list_idx", h.dh_ref_displ_frame_list_idx, 0));
  }
  const DisplRefListStruct& refs = h.dh_ref_displ_frame_list_dsps_flag
                                       ? dsps.ref_lists[h.dh_ref_displ_frame_list_idx]
                                       : h.ref_list;
  const size_t long_term = refs.long_term_entries();
  TRY(v.resize(h.dh_additional_dfoc_lsb_present_flag, long_term, 1, "NumLtrDisplFrmEntries"));
  TRY(v.resize(h.dh_additional_dfoc_lsb_val, long_term, 0, "NumLtrDisplFrmEntries"));
  for (size_t j = 0; j < long_term; ++j) {
    TRY(v.u(1, Name("dh_additional_dfoc_lsb_present_flag", j),
            h.dh_additional_dfoc_lsb_present_flag[j]));
    if (h.dh_additional_dfoc_lsb_present_flag[j])
      TRY(v.u(dfps.dfps_additional_lt_dfoc_lsb_len, Name("dh_additional_dfoc_lsb_val", j),
              h.dh_additional_dfoc_lsb_val[j]));
  }

  TRY(v.u(1, "dh_parameters_override_flag", h.dh_parameters_override_flag));
  if (h.dh_parameters_override_flag) {
    TRY(v.u(1, "dh_subdivision_override_flag", h.dh_subdivision_override_flag));
    TRY(v.u(1, "dh_quantization_override_flag", h.dh_quantization_override_flag));
  } else {
    TRY(v.infer("dh_subdivision_override_flag", h.dh_subdivision_override_flag, 0));
    TRY(v.infer("dh_quantization_override_flag", h.dh_quantization_override_flag, 0));
  }
  if (h.dh_subdivision_override_flag) {
    TRY(v.u(3, "dh_subdivision_iteration_count", h.dh_subdivision_iteration_count));
  } else {
    TRY(v.infer("dh_subdivision_iteration_count", h.dh_subdivision_iteration_count,
                dfps.dfps_subdivision_iteration_count));
  }
  TRY(displacement_header_lods(v, h, dsps));

  if (h.dh_type == kPDispl) {
    if (refs.num_ref_entries > 1) {
      TRY(v.u(1, "dh_num_ref_idx_active_override_flag", h.dh_num_ref_idx_active_override_flag));
      if (h.dh_num_ref_idx_active_override_flag)
        TRY(v.ue("dh_num_ref_idx_active_minus1", h.dh_num_ref_idx_active_minus1));
    }
    TRY(v.u(1, "dh_layer_inter_disable_flag", h.dh_layer_inter_disable_flag));
    if (!h.dh_layer_inter_disable_flag) {
      TRY(v.resize(h.dh_lod_inter_flag, h.lod_count(), 1, "levels of detail"));
      for (size_t i = 0; i < h.dh_lod_inter_flag.size(); ++i)
        TRY(v.u(1, Name("dh_lod_inter_flag", i), h.dh_lod_inter_flag[i]));
    }
  }
  return v.byte_alignment();
}

}  // namespace v3c
