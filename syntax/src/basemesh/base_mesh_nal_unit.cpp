// The descriptors of base_mesh_nal_unit.hpp and their instantiations.
#include "v3c/syntax/basemesh/base_mesh_nal_unit.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

#include "out_of_line_variant_members.hpp"

namespace v3c {

template <class V, class R>
Status base_mesh_rbsp(V& v, R& rbsp, unsigned nal_unit_type, BaseMeshParameterSets& sets) {
  const auto mismatch = [&] { return v.fail("the NAL unit's content does not match its type"); };
  switch (nal_unit_type) {
    case MESH_NAL_SPS: {
      auto* s = rbsp_alternative<BaseMeshSequenceParameterSet, V>(rbsp);
      if (!s) return mismatch();
      return base_mesh_sequence_parameter_set_rbsp(v, *s);
    }
    case MESH_NAL_FPS: {
      auto* f = rbsp_alternative<BaseMeshFrameParameterSet, V>(rbsp);
      if (!f) return mismatch();
      return base_mesh_frame_parameter_set_rbsp(v, *f,
                                                [&](uint32_t id) { return sets.find_sps(id); });
    }
    case MESH_NAL_AUD: {
      auto* d = rbsp_alternative<AccessUnitDelimiter, V>(rbsp);
      if (!d) return mismatch();
      return access_unit_delimiter_rbsp(v, *d, kBaseMeshNalClause);
    }
    case MESH_NAL_EOS:
    case MESH_NAL_EOB: {
      if (!rbsp_alternative<EmptyRbsp, V>(rbsp)) return mismatch();
      auto scope =
          v.scope(nal_unit_type == MESH_NAL_EOS ? "end_of_sequence_rbsp" : "end_of_bitstream_rbsp",
                  "ISO/IEC 23090-29 Annex H");
      if constexpr (V::reading) {
        if (v.bits_left() != 0)
          v.diagnose(Severity::error, "trailing-data",
                     "an end of sequence or end of bitstream NAL unit has a payload");
      }
      return {};
    }
    case MESH_NAL_FD: {
      auto* f = rbsp_alternative<FillerData, V>(rbsp);
      if (!f) return mismatch();
      return filler_data_rbsp(v, *f, kBaseMeshNalClause);
    }
    case MESH_NAL_PREFIX_NSEI:
    case MESH_NAL_SUFFIX_NSEI:
    case MESH_NAL_PREFIX_ESEI:
    case MESH_NAL_SUFFIX_ESEI: {
      auto* s = rbsp_alternative<BaseMeshSeiRbsp, V>(rbsp);
      if (!s) return mismatch();
      return base_mesh_sei_rbsp(v, *s, nal_unit_type);
    }
    default:
      break;
  }
  if (!is_base_mesh_submesh_layer(nal_unit_type))
    return v.fail("internal: base-mesh NAL unit type " + std::to_string(nal_unit_type) +
                  " is not parsed");
  auto* l = rbsp_alternative<BaseMeshSubmeshLayer, V>(rbsp);
  if (!l) return mismatch();
  return base_mesh_submesh_layer_rbsp(
      v, *l, nal_unit_type, [&](uint32_t id) { return sets.find_sps(id); },
      [&](uint32_t id) { return sets.find_fps(id); }, sets.frames);
}

template Status base_mesh_rbsp(Reader&, BaseMeshRbsp&, unsigned int, BaseMeshParameterSets&);
template Status base_mesh_rbsp(Reader&, NalUnitRbsp&, unsigned int, BaseMeshParameterSets&);
template Status base_mesh_rbsp(Writer&, BaseMeshRbsp&, unsigned int, BaseMeshParameterSets&);
template Status base_mesh_rbsp(Writer&, NalUnitRbsp&, unsigned int, BaseMeshParameterSets&);
template Status base_mesh_rbsp(Writer&, const NalUnitRbsp&, unsigned int, BaseMeshParameterSets&);

// The members of BaseMeshRbsp, compiled here only (out_of_line_variant.hpp).
template class OutOfLineVariant<std::monostate, BaseMeshSequenceParameterSet,
                                BaseMeshFrameParameterSet, BaseMeshSubmeshLayer,
                                AccessUnitDelimiter, FillerData, EmptyRbsp, BaseMeshSeiRbsp>;

}  // namespace v3c
