// The descriptors of displacement_layer.hpp and their instantiations.
#include "v3c/syntax/displacement/displacement_layer.hpp"

namespace v3c {

template <class V, class D>
Status displacement_data_unit_intra(V& v, D& d) {
  auto scope = v.scope("displacement_data_unit_intra", "ISO/IEC 23090-29 J.7.1.2.6");
  TRY(v.ue("dduintra_payload_size", d.payload_size));
  return v.bytes("dduintra_coded_data", d.coded_data, d.payload_size);
}

template <class V, class D>
Status displacement_data_unit_inter(V& v, D& d) {
  auto scope = v.scope("displacement_data_unit_inter", "ISO/IEC 23090-29 J.7.1.2.6");
  TRY(v.ue("dduinter_payload_size", d.payload_size));
  return v.bytes("dduinter_coded_data", d.coded_data, d.payload_size);
}

template <class V, class D>
Status displacement_data_unit(V& v, D& d, uint32_t dh_type) {
  auto scope = v.scope("displacement_data_unit", "ISO/IEC 23090-29 J.7.1.2.6");
  if (dh_type == kIDispl) return displacement_data_unit_intra(v, d);
  if (dh_type == kPDispl) return displacement_data_unit_inter(v, d);
  auto none = v.scope("displacement_no_data_unit", "ISO/IEC 23090-29 J.7.1.2.6");
  return {};
}

template <class V, class L>
Status displacement_layer_rbsp(V& v, L& l, unsigned nal_unit_type,
                               ParameterSetLookup<DisplSequenceParameterSet> find_dsps,
                               ParameterSetLookup<DisplFrameParameterSet> find_dfps,
                               FrameOrderCounter& frames) {
  auto scope = v.scope("displacement_layer_rbsp", "ISO/IEC 23090-29 J.7.1.2");
  DisplacementActiveSets active;
  TRY(displacement_header(v, l.header, nal_unit_type, find_dsps, find_dfps, active));
  v.attribute("displacement_frame_index",
              frames
                  .frame_of(l.header.dh_displ_frm_order_cnt_lsb, active.dsps->dfoc_bits(),
                            mesh_restarts_order_count(nal_unit_type),
                            active.dsps->dsps_sequence_parameter_set_id)
                  .decode_index);
  v.attribute("data_unit_type", displacement_data_unit_word(l.header.dh_type));
  TRY(displacement_data_unit(v, l.data, l.header.dh_type));
  return v.rbsp_trailing_bits();
}

template Status displacement_data_unit_intra(Measurer&, const DisplacementDataUnit&);
template Status displacement_data_unit_intra(Reader&, DisplacementDataUnit&);
template Status displacement_data_unit_intra(Writer&, DisplacementDataUnit&);
template Status displacement_data_unit_intra(Writer&, const DisplacementDataUnit&);
template Status displacement_layer_rbsp(Measurer&, const DisplacementLayer&, unsigned int,
                                        ParameterSetLookup<DisplSequenceParameterSet>,
                                        ParameterSetLookup<DisplFrameParameterSet>,
                                        FrameOrderCounter&);
template Status displacement_layer_rbsp(Reader&, DisplacementLayer&, unsigned int,
                                        ParameterSetLookup<DisplSequenceParameterSet>,
                                        ParameterSetLookup<DisplFrameParameterSet>,
                                        FrameOrderCounter&);
template Status displacement_layer_rbsp(Writer&, DisplacementLayer&, unsigned int,
                                        ParameterSetLookup<DisplSequenceParameterSet>,
                                        ParameterSetLookup<DisplFrameParameterSet>,
                                        FrameOrderCounter&);
template Status displacement_layer_rbsp(Writer&, const DisplacementLayer&, unsigned int,
                                        ParameterSetLookup<DisplSequenceParameterSet>,
                                        ParameterSetLookup<DisplFrameParameterSet>,
                                        FrameOrderCounter&);

}  // namespace v3c
