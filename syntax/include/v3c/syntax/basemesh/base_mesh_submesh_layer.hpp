// base_mesh_submesh_layer_rbsp (ISO/IEC 23090-29 Annex H): the submesh header, then the submesh
// data unit of an intra, inter (motion-coded) or skip submesh.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/basemesh/base_mesh_frame_parameter_set.hpp"
#include "v3c/syntax/basemesh/base_mesh_ref_list_struct.hpp"
#include "v3c/syntax/basemesh/base_mesh_sequence_parameter_set.hpp"
#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"
#include "v3c/syntax/parameter_set_lookup.hpp"
#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/v3c/frame_order.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// smh_type (../shared/reference/V3C-TABLES.md).
enum BaseMeshSubmeshType : uint32_t { P_BASEMESH = 0, I_BASEMESH = 1, SKIP_BASEMESH = 2 };

namespace names {
const char* base_mesh_submesh_type(uint64_t v);  // "P_BASEMESH", ...
}  // namespace names

// "I", "P" or "SKIP"; nullptr for a reserved type.
constexpr const char* submesh_type_letter(uint64_t t) {
  return t == I_BASEMESH ? "I" : t == P_BASEMESH ? "P" : t == SKIP_BASEMESH ? "SKIP" : "reserved";
}

struct BaseMeshSubmeshHeader {
  bool smh_no_output_of_prior_submesh_frames_flag = false;
  uint32_t smh_submesh_frame_parameter_set_id = 0;
  uint32_t smh_id = 0;
  uint32_t smh_type = 0;
  bool smh_mesh_output_flag = true;
  uint32_t smh_basemesh_frm_order_cnt_lsb = 0;
  bool smh_ref_basemesh_frame_list_msps_flag = false;
  BaseMeshRefListStruct ref_list;  // when smh_ref_basemesh_frame_list_msps_flag is 0
  uint32_t smh_ref_mesh_frame_list_idx = 0;
  std::vector<uint8_t> smh_additional_mfoc_lsb_present_flag;  // [j], long-term entries
  std::vector<uint32_t> smh_additional_mfoc_lsb_val;
  bool smh_num_ref_idx_active_override_flag = false;
  uint32_t smh_num_ref_idx_active_minus1 = 0;

  const BaseMeshRefListStruct& active_ref_list(const BaseMeshSequenceParameterSet& sps) const {
    if (smh_ref_basemesh_frame_list_msps_flag && smh_ref_mesh_frame_list_idx < sps.ref_lists.size())
      return sps.ref_lists[smh_ref_mesh_frame_list_idx];
    return ref_list;
  }
  // NumRefIdxActive of a P submesh.
  uint32_t num_ref_idx_active(const BaseMeshSequenceParameterSet& sps,
                              const BaseMeshFrameParameterSet& fps) const {
    if (smh_type != P_BASEMESH) return 0;
    if (smh_num_ref_idx_active_override_flag) return smh_num_ref_idx_active_minus1 + 1;
    const uint32_t entries = active_ref_list(sps).num_ref_entries;
    const uint32_t dflt = fps.bfps_num_ref_idx_default_active_minus1 + 1;
    return entries >= dflt ? dflt : entries;
  }
};

struct BaseMeshSubmeshDataUnitIntra {
  uint64_t payload_bytes = 0;  // the mesh-codec payload's size, up to the rbsp_trailing_bits
  MeshCodecPayload payload;
};

struct BaseMeshSubmeshDataUnitInter {
  uint32_t bmsdu_reference_frame_index = 0;
  Bytes bmsdu_motion_payload;  // the motion-coded payload, up to the rbsp_trailing_bits
};

struct BaseMeshSubmeshLayer {
  BaseMeshSubmeshHeader header;
  BaseMeshSubmeshDataUnitIntra intra;  // I_BASEMESH
  BaseMeshSubmeshDataUnitInter inter;  // P_BASEMESH
};

// `find_fps(id)` and `find_sps(id)` give the parameter sets received so far (or nullptr); the
// ones the header activates are returned in `sps_out` and `fps_out`.
template <class V, class H>
Status base_mesh_submesh_header(V& v, H& h, unsigned nal_unit_type,
                                ParameterSetLookup<BaseMeshSequenceParameterSet> find_sps,
                                ParameterSetLookup<BaseMeshFrameParameterSet> find_fps,
                                const BaseMeshSequenceParameterSet*& sps_out,
                                const BaseMeshFrameParameterSet*& fps_out);

template <class V, class D>
Status base_mesh_submesh_data_unit_intra(V& v, D& d, const BaseMeshSequenceParameterSet& sps);

template <class V, class L>
Status base_mesh_submesh_layer_rbsp(V& v, L& l, unsigned nal_unit_type,
                                    ParameterSetLookup<BaseMeshSequenceParameterSet> find_sps,
                                    ParameterSetLookup<BaseMeshFrameParameterSet> find_fps,
                                    FrameOrderCounter& frames);

}  // namespace v3c
