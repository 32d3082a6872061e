// scaling_list_data of HEVC (ITU-T H.265 7.3.4), as coded: the syntax elements, not the
// derived ScalingFactor arrays.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct HevcScalingList {
  bool scaling_list_pred_mode_flag = false;
  uint32_t scaling_list_pred_matrix_id_delta = 0;
  int16_t scaling_list_dc_coef_minus8 = 8;
  std::vector<int16_t> scaling_list_delta_coef;  // coefNum of them when pred_mode_flag
};

struct HevcScalingListData {
  std::array<std::array<HevcScalingList, 6>, 4> lists;  // [sizeId][matrixId]
};

template <class V, class D>
Status hevc_scaling_list_data(V& v, D& d);

}  // namespace v3c
