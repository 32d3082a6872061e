// Projected texture coordinates of the V-DMC mesh patches (ISO/IEC 23090-29; 8.3.7.11 and
// 8.3.7.12 of the V-DMC test model v14, which numbers the raw, inter and merge forms 8.3.7.XX):
// the texture projection information of intra, inter and merge patches and their sub-patches.
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/asps.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct SubpatchInformation {
  uint8_t si_projection_id = 0;
  uint32_t si_orientation_id = 0;
  uint32_t si_2d_pos_x = 0;
  uint32_t si_2d_pos_y = 0;
  uint32_t si_2d_pos_bias_x = 0;
  uint32_t si_2d_pos_bias_y = 0;
  int32_t si_2d_size_x_minus1 = 0;
  int32_t si_2d_size_y_minus1 = 0;
  bool si_scale_present_flag = false;
  uint32_t si_subpatch_scale = 0;
};

struct SubpatchRawInformation {
  uint32_t sri_num_raw_uv_minus1 = 0;
  std::vector<uint32_t> sri_u_coord;  // [i]
  std::vector<uint32_t> sri_v_coord;  // [i]
};

struct SubpatchInterInformation {
  int32_t sii_subpatch_idx_diff = 0;
  int32_t sii_2d_pos_x_delta = 0;
  int32_t sii_2d_pos_y_delta = 0;
  int32_t sii_2d_pos_bias_x_delta = 0;
  int32_t sii_2d_pos_bias_y_delta = 0;
  int32_t sii_2d_size_x_delta = 0;
  int32_t sii_2d_size_y_delta = 0;
};

struct SubpatchMergeInformation {
  uint32_t smi_subpatch_idx = 0;
  int32_t smi_2d_pos_x_delta = 0;
  int32_t smi_2d_pos_y_delta = 0;
  int32_t smi_2d_pos_bias_x_delta = 0;
  int32_t smi_2d_pos_bias_y_delta = 0;
  int32_t smi_2d_size_x_delta = 0;
  int32_t smi_2d_size_y_delta = 0;
};

// texture_projection_information; the sub-patch arrays are indexed by idx, and only the one of
// subpatch and subpatch_raw that idx codes is meaningful.
struct TextureProjectionInformation {
  bool tpi_face_id_present_flag = false;
  uint64_t tpi_frame_upscale_minus1 = 0;
  uint8_t tpi_frame_downscale = 0;
  uint32_t tpi_subpatch_count_minus1 = 0;
  bool tpi_subpatch_raw_enable_flag = false;
  std::vector<uint32_t> tpi_face_id2subpatch_idx;      // [idx]
  std::vector<uint8_t> tpi_subpatch_raw_present_flag;  // [idx]
  std::vector<SubpatchInformation> subpatch;           // [idx], subpatch_information(idx)
  std::vector<SubpatchRawInformation> subpatch_raw;    // [idx], subpatch_raw_information(idx)
};

struct TextureProjectionInterInformation {
  bool tpii_face_id_present_flag = false;
  uint64_t tpii_frame_upscale_minus1 = 0;
  uint8_t tpii_frame_downscale = 0;
  uint32_t tpii_subpatch_count_minus1 = 0;
  bool tpii_subpatch_inter_enable_flag = false;
  bool tpii_subpatch_raw_enable_flag = false;
  std::vector<uint32_t> tpii_face_id2subpatch_idx;       // [idx]
  std::vector<uint8_t> tpii_update_flag;                 // [idx]
  std::vector<uint8_t> tpii_subpatch_raw_present_flag;   // [idx]
  std::vector<SubpatchInterInformation> subpatch_inter;  // [idx], where tpii_update_flag
  std::vector<SubpatchRawInformation> subpatch_raw;      // [idx], where raw and not updated
  std::vector<SubpatchInformation> subpatch;             // [idx], otherwise
};

struct TextureProjectionMergeInformation {
  bool tpmi_subpatch_merge_present_flag = false;
  uint32_t tpmi_subpatch_count_minus1 = 0;
  std::vector<SubpatchMergeInformation> subpatch_merge;  // [idx]
};

// Sub-patch counts are ue(v) codes; every sub-patch takes at least this many bits.
inline constexpr uint64_t kMinSubpatchBits = 3;

template <class V, class T>
Status texture_projection_information(V& v, T& t, const AtlasSequenceParameterSet& asps);

template <class V, class T>
Status texture_projection_inter_information(V& v, T& t, const AtlasSequenceParameterSet& asps);

template <class V, class T>
Status texture_projection_merge_information(V& v, T& t, const AtlasSequenceParameterSet& asps);

}  // namespace v3c
