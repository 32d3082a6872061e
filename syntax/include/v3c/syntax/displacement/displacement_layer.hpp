// displacement_layer_rbsp and the displacement data units (ISO/IEC 23090-29 J.7.1.2,
// J.7.1.2.6): the header, then the arithmetic-coded data of an intra or inter layer (its size,
// then one bytes event) or no data.
#pragma once

#include <cstdint>

#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/displacement/displacement_header.hpp"
#include "v3c/syntax/parameter_set_lookup.hpp"
#include "v3c/syntax/v3c/frame_order.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

struct DisplacementDataUnit {
  uint32_t payload_size = 0;  // dduintra_payload_size or dduinter_payload_size, in bytes
  Bytes coded_data;
};

struct DisplacementLayer {
  DisplacementHeader header;
  DisplacementDataUnit data;
};

constexpr const char* displacement_data_unit_word(uint32_t dh_type) {
  return dh_type == kIDispl ? "intra" : dh_type == kPDispl ? "inter" : "no_data";
}

template <class V, class D>
Status displacement_data_unit_intra(V& v, D& d);

template <class V, class L>
Status displacement_layer_rbsp(V& v, L& l, unsigned nal_unit_type,
                               ParameterSetLookup<DisplSequenceParameterSet> find_dsps,
                               ParameterSetLookup<DisplFrameParameterSet> find_dfps,
                               FrameOrderCounter& frames);

}  // namespace v3c
