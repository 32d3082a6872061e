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
Status hevc_scaling_list_data(V& v, D& d) {
  auto scope = v.scope("scaling_list_data", "ITU-T H.265 7.3.4");
  for (unsigned size_id = 0; size_id < 4; ++size_id) {
    for (unsigned matrix_id = 0; matrix_id < 6; matrix_id += size_id == 3 ? 3 : 1) {
      auto& l = d.lists[size_id][matrix_id];
      TRY(v.u(1, Name("scaling_list_pred_mode_flag", size_id, matrix_id),
              l.scaling_list_pred_mode_flag));
      if (!l.scaling_list_pred_mode_flag) {
        TRY(v.ue(Name("scaling_list_pred_matrix_id_delta", size_id, matrix_id),
                 l.scaling_list_pred_matrix_id_delta));
        if (l.scaling_list_pred_matrix_id_delta > (size_id == 3 ? matrix_id / 3 : matrix_id))
          return v.fail("scaling_list_pred_matrix_id_delta refers to a matrix before the first");
        continue;
      }
      const unsigned coef_num = std::min(64u, 1u << (4 + (size_id << 1)));
      if (size_id > 1) {
        TRY(v.se(Name("scaling_list_dc_coef_minus8", size_id - 2, matrix_id),
                 l.scaling_list_dc_coef_minus8));
        if (l.scaling_list_dc_coef_minus8 < -7 || l.scaling_list_dc_coef_minus8 > 247)
          return v.fail("scaling_list_dc_coef_minus8 shall be in -7..247");
      }
      TRY(v.resize(l.scaling_list_delta_coef, coef_num, 1, "coefNum"));
      for (unsigned i = 0; i < coef_num; ++i) {
        TRY(v.se(Name("scaling_list_delta_coef", size_id, matrix_id, i),
                 l.scaling_list_delta_coef[i]));
        if (l.scaling_list_delta_coef[i] < -128 || l.scaling_list_delta_coef[i] > 127)
          return v.fail("scaling_list_delta_coef shall be in -128..127");
      }
    }
  }
  return {};
}

}  // namespace v3c
