// atlas_frame_parameter_set_rbsp (ISO/IEC 23090-5 8.3.6.2.1) with atlas_frame_tile_information
// (8.3.6.2.2) and the V-DMC extension (ISO/IEC 23090-29; 8.3.6.2.3 to 8.3.6.2.5 of the V-DMC
// test model v14): attribute tile information and frame mesh information.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "v3c/syntax/atlas/asps.hpp"
#include "v3c/syntax/atlas/common.hpp"
#include "v3c/syntax/parameter_set_lookup.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// The partition and tile layout shared by atlas_frame_tile_information and
// atlas_frame_tile_attribute_information.
struct TileLayout {
  bool single_tile_in_atlas_frame_flag = true;
  bool uniform_partition_spacing_flag = false;
  uint32_t partition_cols_width_minus1 = 0;
  uint32_t partition_rows_height_minus1 = 0;
  uint32_t num_partition_columns_minus1 = 0;
  uint32_t num_partition_rows_minus1 = 0;
  std::vector<uint32_t> partition_column_width_minus1;
  std::vector<uint32_t> partition_row_height_minus1;
  bool single_partition_per_tile_flag = false;
  uint32_t num_tiles_in_atlas_frame_minus1 = 0;
  std::vector<uint32_t> top_left_partition_idx;
  std::vector<uint32_t> bottom_right_partition_column_offset;
  std::vector<uint32_t> bottom_right_partition_row_offset;
  bool nal_tile_present_flag = false;  // attribute tiles only
  uint32_t auxiliary_video_tile_row_width_minus1 = 0;
  std::vector<uint32_t> auxiliary_video_tile_row_height;
  bool signalled_tile_id_flag = false;
  uint32_t signalled_tile_id_length_minus1 = 0;
  std::vector<uint32_t> tile_id;  // coded, or derived: start id + index

  uint32_t max_tile_id() const {
    uint32_t m = 0;
    for (uint32_t id : tile_id) m = std::max(m, id);
    return m;
  }
  uint32_t tile_count() const { return num_tiles_in_atlas_frame_minus1 + 1; }

  // TileOffsetX, TileOffsetY, TileWidth and TileHeight of every tile, by tile index (ISO/IEC
  // 23090-5 8.4.6.2.2): partitions of 64 samples, the last column and row taking the rest of the
  // frame.
  struct Rect {
    uint64_t x = 0, y = 0, width = 0, height = 0;
  };
  std::vector<Rect> tile_rects(uint64_t frame_width, uint64_t frame_height) const {
    if (single_tile_in_atlas_frame_flag) return {Rect{0, 0, frame_width, frame_height}};
    // The start of each partition column (row), and the frame's end after the last one.
    auto starts = [this](uint64_t count, uint64_t frame, uint32_t uniform_minus1,
                         const std::vector<uint32_t>& each_minus1) {
      std::vector<uint64_t> s(static_cast<size_t>(count) + 1, frame);
      uint64_t pos = 0;
      for (size_t k = 0; k < count; ++k) {
        s[k] = std::min(pos, frame);
        const uint32_t m = uniform_partition_spacing_flag ? uniform_minus1
                           : k < each_minus1.size()       ? each_minus1[k]
                                                          : 0;
        pos += 64 * (uint64_t{m} + 1);
      }
      return s;
    };
    const uint64_t cols = uint64_t{num_partition_columns_minus1} + 1;
    const uint64_t rows = uint64_t{num_partition_rows_minus1} + 1;
    const auto x =
        starts(cols, frame_width, partition_cols_width_minus1, partition_column_width_minus1);
    const auto y =
        starts(rows, frame_height, partition_rows_height_minus1, partition_row_height_minus1);
    std::vector<Rect> out;
    for (size_t i = 0; i < tile_count(); ++i) {
      uint64_t left = i % cols, top = i / cols, right = left, bottom = top;
      if (!single_partition_per_tile_flag) {
        if (i >= top_left_partition_idx.size()) break;
        left = top_left_partition_idx[i] % cols;
        top = top_left_partition_idx[i] / cols;
        right = left + bottom_right_partition_column_offset[i];
        bottom = top + bottom_right_partition_row_offset[i];
      }
      const uint64_t x0 = x[std::min(left, cols)], y0 = y[std::min(top, rows)];
      const uint64_t x1 = std::max(x0, x[std::min(right + 1, cols)]);
      const uint64_t y1 = std::max(y0, y[std::min(bottom + 1, rows)]);
      out.push_back({x0, y0, x1 - x0, y1 - y0});
    }
    return out;
  }
};

struct AfpsVdmcExtension {
  bool afve_overriden_flag = false;
  bool afve_subdivision_iteration_count_present_flag = false;
  uint8_t afve_subdivision_iteration_count = 0;
  bool afve_transform_method_present_flag = false;
  bool afve_subdivision_method_present_flag = false;
  bool afve_quantization_parameters_present_flag = false;
  bool afve_transform_parameters_present_flag = false;
  bool afve_lod_adaptive_subdivision_flag = false;
  std::vector<uint8_t> afve_subdivision_method;
  bool afve_edge_based_subdivision_flag = false;
  uint16_t afve_subdivision_min_edge_length = 0;
  VdmcQuantizationParameters quantization;
  uint8_t afve_transform_method = 0;
  VdmcLiftingTransformParameters lifting;
  bool afve_consistent_tiling_across_attributes_flag = true;
  uint32_t afve_reference_attribute_idx = 0;
  std::vector<TileLayout> attribute_tiles;  // atlas_frame_tile_attribute_information[i]
  uint8_t afmi_num_submeshes_in_atlas_frame_minus1 = 0;
  bool afmi_signalled_submesh_id_flag = false;
  uint32_t afmi_signalled_submesh_id_delta_length = 0;
  std::vector<uint32_t> afmi_submesh_id;
  std::vector<uint8_t> afve_projection_texcoord_present_flag;
  std::vector<uint32_t> afve_projection_texcoord_width;
  std::vector<uint32_t> afve_projection_texcoord_height;
  std::vector<uint32_t> afve_projection_texcoord_gutter;

  // The submesh index of a submesh id, or -1.
  int submesh_index(uint32_t id) const {
    for (size_t i = 0; i < afmi_submesh_id.size(); ++i)
      if (afmi_submesh_id[i] == id) return static_cast<int>(i);
    return -1;
  }
};

struct AtlasFrameParameterSet {
  uint32_t afps_atlas_frame_parameter_set_id = 0;
  uint32_t afps_atlas_sequence_parameter_set_id = 0;
  TileLayout tiles;  // atlas_frame_tile_information
  bool afps_output_flag_present_flag = false;
  uint32_t afps_num_ref_idx_default_active_minus1 = 0;
  uint32_t afps_additional_lt_afoc_lsb_len = 0;
  bool afps_lod_mode_enabled_flag = false;
  bool afps_raw_3d_offset_bit_count_explicit_mode_flag = false;
  bool afps_extension_present_flag = false;
  bool afps_miv_extension_present_flag = false;
  bool afps_vdmc_extension_present_flag = false;
  uint8_t afps_extension_6bits = 0;
  std::vector<uint8_t> afps_miv_extension_bits;
  AfpsVdmcExtension vdmc;
  std::vector<uint8_t> afps_extension_data_flag;
};

template <class V, class T>
Status atlas_frame_tile_information(V& v, T& t, const AtlasSequenceParameterSet& asps);

template <class V, class E>
Status afps_vdmc_extension(V& v, E& e, const AtlasSequenceParameterSet& asps,
                           const TileLayout& afti);

// `asps_by_id` finds the active ASPS; nullptr when none was received.
template <class V, class F>
Status atlas_frame_parameter_set_rbsp(V& v, F& f,
                                      ParameterSetLookup<AtlasSequenceParameterSet> asps_by_id);

}  // namespace v3c
