// The descriptors of hevc_st_ref_pic_set.hpp and their instantiations.
#include "v3c/syntax/video/hevc_st_ref_pic_set.hpp"

namespace v3c {

namespace {

// 7.4.8, equations 7-61 and 7-62: the set predicted from `ref` with deltaRps.
HevcRpsDeltas predict_rps(const HevcRpsDeltas& ref, int32_t delta_rps,
                          const std::vector<uint8_t>& used_by_curr_pic_flag,
                          const std::vector<uint8_t>& use_delta_flag) {
  HevcRpsDeltas out;
  const size_t neg = ref.s0.size();
  const size_t all = ref.num_delta_pocs();
  auto to_s0 = [&](int32_t d, size_t j) {
    out.s0.push_back(d);
    out.used_s0.push_back(used_by_curr_pic_flag[j]);
  };
  auto to_s1 = [&](int32_t d, size_t j) {
    out.s1.push_back(d);
    out.used_s1.push_back(used_by_curr_pic_flag[j]);
  };
  for (size_t j = ref.s1.size(); j-- > 0;) {
    const int32_t d = ref.s1[j] + delta_rps;
    if (d < 0 && use_delta_flag[neg + j]) to_s0(d, neg + j);
  }
  if (delta_rps < 0 && use_delta_flag[all]) to_s0(delta_rps, all);
  for (size_t j = 0; j < neg; ++j) {
    const int32_t d = ref.s0[j] + delta_rps;
    if (d < 0 && use_delta_flag[j]) to_s0(d, j);
  }
  for (size_t j = neg; j-- > 0;) {
    const int32_t d = ref.s0[j] + delta_rps;
    if (d > 0 && use_delta_flag[j]) to_s1(d, j);
  }
  if (delta_rps > 0 && use_delta_flag[all]) to_s1(delta_rps, all);
  for (size_t j = 0; j < ref.s1.size(); ++j) {
    const int32_t d = ref.s1[j] + delta_rps;
    if (d > 0 && use_delta_flag[neg + j]) to_s1(d, neg + j);
  }
  return out;
}

}  // namespace

template <class V, class R>
Status hevc_st_ref_pic_set(V& v, R& r, unsigned st_rps_idx, unsigned num_short_term_ref_pic_sets,
                           std::vector<HevcRpsDeltas>& deltas) {
  auto scope = v.scope(Name("st_ref_pic_set", st_rps_idx), "ITU-T H.265 7.3.7");
  if (st_rps_idx != 0)
    TRY(v.u(1, "inter_ref_pic_set_prediction_flag", r.inter_ref_pic_set_prediction_flag));
  if (r.inter_ref_pic_set_prediction_flag) {
    if (st_rps_idx == num_short_term_ref_pic_sets) {
      TRY(v.ue("delta_idx_minus1", r.delta_idx_minus1));
      if (r.delta_idx_minus1 >= st_rps_idx)
        return v.fail("delta_idx_minus1 shall be in 0..stRpsIdx - 1");
    }
    TRY(v.u(1, "delta_rps_sign", r.delta_rps_sign));
    TRY(v.ue("abs_delta_rps_minus1", r.abs_delta_rps_minus1));
    if (r.abs_delta_rps_minus1 > 32767) return v.fail("abs_delta_rps_minus1 shall be in 0..32767");
    const unsigned ref_idx = st_rps_idx - (r.delta_idx_minus1 + 1);
    if (ref_idx >= deltas.size()) return v.fail("the reference set of this one is unknown");
    const HevcRpsDeltas& ref = deltas[ref_idx];
    const size_t n = ref.num_delta_pocs() + 1;
    TRY(v.resize(r.used_by_curr_pic_flag, n, 1, "NumDeltaPocs[RefRpsIdx]"));
    TRY(v.resize(r.use_delta_flag, n, 0, "NumDeltaPocs[RefRpsIdx]"));
    for (size_t j = 0; j < n; ++j) {
      TRY(v.u(1, Name("used_by_curr_pic_flag", j), r.used_by_curr_pic_flag[j]));
      if (!r.used_by_curr_pic_flag[j]) {
        TRY(v.u(1, Name("use_delta_flag", j), r.use_delta_flag[j]));
      } else {
        TRY(v.infer(Name("use_delta_flag", j), r.use_delta_flag[j], 1));
      }
    }
    const int32_t magnitude = static_cast<int32_t>(r.abs_delta_rps_minus1) + 1;
    const int32_t delta_rps = r.delta_rps_sign ? -magnitude : magnitude;
    deltas.push_back(predict_rps(ref, delta_rps, r.used_by_curr_pic_flag, r.use_delta_flag));
    if (deltas.back().num_delta_pocs() > kHevcMaxRpsPictures)
      return v.fail("the predicted set holds more than 16 pictures");
    return {};
  }
  TRY(v.ue("num_negative_pics", r.num_negative_pics));
  if (r.num_negative_pics > kHevcMaxRpsPictures) return v.fail("num_negative_pics exceeds 16");
  TRY(v.ue("num_positive_pics", r.num_positive_pics));
  if (r.num_negative_pics + r.num_positive_pics > kHevcMaxRpsPictures)
    return v.fail("num_negative_pics + num_positive_pics exceeds 16");
  TRY(v.resize(r.delta_poc_s0_minus1, r.num_negative_pics, 2, "num_negative_pics"));
  TRY(v.resize(r.used_by_curr_pic_s0_flag, r.num_negative_pics, 0, "num_negative_pics"));
  TRY(v.resize(r.delta_poc_s1_minus1, r.num_positive_pics, 2, "num_positive_pics"));
  TRY(v.resize(r.used_by_curr_pic_s1_flag, r.num_positive_pics, 0, "num_positive_pics"));
  HevcRpsDeltas d;
  int32_t poc = 0;
  for (unsigned i = 0; i < r.num_negative_pics; ++i) {
    TRY(v.ue(Name("delta_poc_s0_minus1", i), r.delta_poc_s0_minus1[i]));
    if (r.delta_poc_s0_minus1[i] > 32767) return v.fail("delta_poc_s0_minus1 shall be < 32768");
    TRY(v.u(1, Name("used_by_curr_pic_s0_flag", i), r.used_by_curr_pic_s0_flag[i]));
    poc -= static_cast<int32_t>(r.delta_poc_s0_minus1[i]) + 1;
    d.s0.push_back(poc);
    d.used_s0.push_back(r.used_by_curr_pic_s0_flag[i]);
  }
  poc = 0;
  for (unsigned i = 0; i < r.num_positive_pics; ++i) {
    TRY(v.ue(Name("delta_poc_s1_minus1", i), r.delta_poc_s1_minus1[i]));
    if (r.delta_poc_s1_minus1[i] > 32767) return v.fail("delta_poc_s1_minus1 shall be < 32768");
    TRY(v.u(1, Name("used_by_curr_pic_s1_flag", i), r.used_by_curr_pic_s1_flag[i]));
    poc += static_cast<int32_t>(r.delta_poc_s1_minus1[i]) + 1;
    d.s1.push_back(poc);
    d.used_s1.push_back(r.used_by_curr_pic_s1_flag[i]);
  }
  deltas.push_back(std::move(d));
  return {};
}

template Status hevc_st_ref_pic_set(Measurer&, HevcStRefPicSet&, unsigned int, unsigned int,
                                    std::vector<HevcRpsDeltas, std::allocator<HevcRpsDeltas> >&);
template Status hevc_st_ref_pic_set(Reader&, HevcStRefPicSet&, unsigned int, unsigned int,
                                    std::vector<HevcRpsDeltas, std::allocator<HevcRpsDeltas> >&);
template Status hevc_st_ref_pic_set(Writer&, HevcStRefPicSet&, unsigned int, unsigned int,
                                    std::vector<HevcRpsDeltas, std::allocator<HevcRpsDeltas> >&);
template Status hevc_st_ref_pic_set(Writer&, const HevcStRefPicSet&, unsigned int, unsigned int,
                                    std::vector<HevcRpsDeltas, std::allocator<HevcRpsDeltas> >&);

}  // namespace v3c
