// The descriptors of atlas_nal_unit.hpp and their instantiations.
#include "v3c/syntax/atlas/atlas_nal_unit.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c {

template <class V, class R>
Status access_unit_delimiter_rbsp(V& v, R& r, const char* clause) {
  auto scope = v.scope("access_unit_delimiter_rbsp", clause);
  TRY(v.u(3, "aframe_type", r.aframe_type));
  return v.rbsp_trailing_bits();
}

template <class V, class R>
Status filler_data_rbsp(V& v, R& r, const char* clause) {
  auto scope = v.scope("filler_data_rbsp", clause);
  if constexpr (V::reading) {
    while (v.bits_left() >= 8 && v.bits().peek(8) == 0xFF) {
      uint8_t ff = 0;
      TRY(v.fixed(8, Name("fd_ff_byte", r.ff_bytes), ff, 0xFF));
      ++r.ff_bytes;
    }
  } else {
    for (uint32_t i = 0; i < r.ff_bytes; ++i) TRY(v.fixed(8, Name("fd_ff_byte", i), 0xFFu, 0xFF));
  }
  return v.rbsp_trailing_bits();
}

template <class V>
Status empty_rbsp(V& v) {
  if constexpr (V::reading) {
    if (v.bits_left() != 0)
      v.diagnose(Severity::error, "trailing-data",
                 "an end of sequence or end of sub-bitstream NAL unit has a payload");
  }
  return {};
}

template <class V, class R>
Status atlas_rbsp(V& v, R& rbsp, unsigned nal_unit_type, AtlasParameterSets& sets) {
  const auto mismatch = [&] { return v.fail("the NAL unit's content does not match its type"); };
  if (nal_unit_type == NAL_ASPS) {
    auto* a = rbsp_alternative<AtlasSequenceParameterSet, V>(rbsp);
    if (!a) return mismatch();
    return atlas_sequence_parameter_set_rbsp(v, *a);
  }
  if (nal_unit_type == NAL_AFPS) {
    auto* f = rbsp_alternative<AtlasFrameParameterSet, V>(rbsp);
    if (!f) return mismatch();
    return atlas_frame_parameter_set_rbsp(v, *f, [&](uint32_t id) { return sets.find_asps(id); });
  }
  if (nal_unit_type == NAL_AUD || nal_unit_type == NAL_V3C_AUD) {
    auto* d = rbsp_alternative<AccessUnitDelimiter, V>(rbsp);
    if (!d) return mismatch();
    return access_unit_delimiter_rbsp(v, *d);
  }
  if (nal_unit_type == NAL_EOS || nal_unit_type == NAL_EOB) {
    if (!rbsp_alternative<EmptyRbsp, V>(rbsp)) return mismatch();
    return empty_rbsp(v);
  }
  if (nal_unit_type == NAL_AAPS) {
    auto* a = rbsp_alternative<AtlasAdaptationParameterSet, V>(rbsp);
    if (!a) return mismatch();
    return atlas_adaptation_parameter_set_rbsp(v, *a);
  }
  if (is_atlas_sei_nal_unit(nal_unit_type)) {
    auto* s = rbsp_alternative<SeiRbsp, V>(rbsp);
    if (!s) return mismatch();
    SeiContext ctx;
    ctx.nal_unit_type = static_cast<uint8_t>(nal_unit_type);
    return sei_rbsp(v, *s, ctx);
  }
  if (nal_unit_type == NAL_FD) {
    auto* f = rbsp_alternative<FillerData, V>(rbsp);
    if (!f) return mismatch();
    return filler_data_rbsp(v, *f);
  }
  auto* l = rbsp_alternative<AtlasTileLayer, V>(rbsp);
  if (!l) return mismatch();
  return atlas_tile_layer_rbsp(
      v, *l, nal_unit_type, [&](uint32_t id) { return sets.find_asps(id); },
      [&](uint32_t id) { return sets.find_afps(id); }, sets.frames);
}

template Status access_unit_delimiter_rbsp(Reader&, AccessUnitDelimiter&, const char*);
template Status access_unit_delimiter_rbsp(Writer&, AccessUnitDelimiter&, const char*);
template Status access_unit_delimiter_rbsp(Writer&, const AccessUnitDelimiter&, const char*);
template Status atlas_rbsp(Reader&, NalUnitRbsp&, unsigned int, AtlasParameterSets&);
template Status atlas_rbsp(Writer&, NalUnitRbsp&, unsigned int, AtlasParameterSets&);
template Status atlas_rbsp(Writer&, const NalUnitRbsp&, unsigned int, AtlasParameterSets&);
template Status empty_rbsp(Measurer&);
template Status empty_rbsp(Reader&);
template Status empty_rbsp(Writer&);
template Status filler_data_rbsp(Measurer&, const FillerData&, const char*);
template Status filler_data_rbsp(Reader&, FillerData&, const char*);
template Status filler_data_rbsp(Writer&, FillerData&, const char*);
template Status filler_data_rbsp(Writer&, const FillerData&, const char*);

}  // namespace v3c
