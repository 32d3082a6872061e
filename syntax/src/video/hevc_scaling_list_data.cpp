// The descriptors of hevc_scaling_list_data.hpp and their instantiations.
#include "v3c/syntax/video/hevc_scaling_list_data.hpp"

namespace v3c {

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

template Status hevc_scaling_list_data(Measurer&, HevcScalingListData&);
template Status hevc_scaling_list_data(Reader&, HevcScalingListData&);
template Status hevc_scaling_list_data(Writer&, HevcScalingListData&);
template Status hevc_scaling_list_data(Writer&, const HevcScalingListData&);

}  // namespace v3c
