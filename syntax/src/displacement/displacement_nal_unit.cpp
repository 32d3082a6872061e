// The descriptors of displacement_nal_unit.hpp and their instantiations.
#include "v3c/syntax/displacement/displacement_nal_unit.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

#include "out_of_line_variant_members.hpp"

namespace v3c {

template <class V, class R>
Status displacement_rbsp(V& v, R& rbsp, unsigned nal_unit_type, DisplacementParameterSets& sets) {
  const auto mismatch = [&] { return v.fail("the NAL unit's content does not match its type"); };
  const auto find_dsps = [&](uint32_t id) { return sets.find_dsps(id); };
  const auto find_dfps = [&](uint32_t id) { return sets.find_dfps(id); };
  if (nal_unit_type == MESH_NAL_SPS) {
    auto* s = rbsp_alternative<DisplSequenceParameterSet, V>(rbsp);
    if (!s) return mismatch();
    return displ_sequence_parameter_set_rbsp(v, *s);
  }
  if (nal_unit_type == MESH_NAL_FPS) {
    auto* f = rbsp_alternative<DisplFrameParameterSet, V>(rbsp);
    if (!f) return mismatch();
    return displ_frame_parameter_set_rbsp(v, *f, find_dsps);
  }
  if (nal_unit_type == MESH_NAL_EOS || nal_unit_type == MESH_NAL_EOB) {
    if (!rbsp_alternative<EmptyRbsp, V>(rbsp)) return mismatch();
    return empty_rbsp(v);
  }
  if (nal_unit_type == MESH_NAL_FD) {
    auto* f = rbsp_alternative<FillerData, V>(rbsp);
    if (!f) return mismatch();
    return filler_data_rbsp(v, *f);
  }
  if (!is_displacement_layer(nal_unit_type))
    return v.fail("internal: no RBSP syntax for displacement NAL unit type " +
                  std::to_string(nal_unit_type));
  auto* l = rbsp_alternative<DisplacementLayer, V>(rbsp);
  if (!l) return mismatch();
  return displacement_layer_rbsp(v, *l, nal_unit_type, find_dsps, find_dfps, sets.frames);
}

template Status displacement_rbsp(Measurer&, const DisplacementRbsp&, unsigned int,
                                  DisplacementParameterSets&);
template Status displacement_rbsp(Reader&, DisplacementRbsp&, unsigned int,
                                  DisplacementParameterSets&);
template Status displacement_rbsp(Reader&, NalUnitRbsp&, unsigned int, DisplacementParameterSets&);
template Status displacement_rbsp(Writer&, NalUnitRbsp&, unsigned int, DisplacementParameterSets&);
template Status displacement_rbsp(Writer&, const DisplacementRbsp&, unsigned int,
                                  DisplacementParameterSets&);
template Status displacement_rbsp(Writer&, const NalUnitRbsp&, unsigned int,
                                  DisplacementParameterSets&);

// The members of DisplacementRbsp, compiled here only (out_of_line_variant.hpp).
template class OutOfLineVariant<std::monostate, DisplSequenceParameterSet, DisplFrameParameterSet,
                                DisplacementLayer, FillerData, EmptyRbsp>;

}  // namespace v3c
