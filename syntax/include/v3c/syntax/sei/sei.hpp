// SEI RBSPs of the atlas sub-bitstream: sei_rbsp (ISO/IEC 23090-5 8.3.6.4), sei_message (8.3.8)
// and sei_payload (F.2.1) with every payload type of the atlas SEI table: parsed where the
// syntax is specified (ISO/IEC 23090-5 Annex F and H, ISO/IEC 23090-29 Annex F), one bytes
// element with an info diagnostic for the others (MIV 128..135, reserved types).
//
// The byte codes of payloadType and payloadSize, the more_rbsp_data() answers and the trailing
// bits of each payload (sp_reserved_payload_extension_data, sp_payload_bit_equal_to_one and
// zero) are kept in the structures, so that writing what was read gives the same bytes.
// finalize_sei_message() fills them in for a structure built by hand.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "v3c/syntax/out_of_line_variant.hpp"
#include "v3c/syntax/sei/decoded_atlas_information_hash.hpp"
#include "v3c/syntax/sei/sei_basic.hpp"
#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/sei/sei_framing.hpp"
#include "v3c/syntax/sei/vdmc_sei.hpp"
#include "v3c/syntax/sei/viewport.hpp"
#include "v3c/syntax/sei/volumetric_annotation.hpp"
#include "v3c/syntax/sei/vpcc_sei.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// One alternative per payload type; ReservedSeiMessage for every type kept as bytes.
using SeiPayloadData =
    OutOfLineVariant<ReservedSeiMessage, BufferingPeriod, AtlasFrameTiming, FillerPayload,
                     UserDataRegisteredItuTT35, UserDataUnregistered, RecoveryPoint,
                     NoReconstruction, TimeCode, SeiManifest, SeiPrefixIndication,
                     ActiveSubBitstreams, ComponentCodecMapping, SceneObjectInformation,
                     ObjectLabelInformation, PatchInformation, VolumetricRectangleInformation,
                     AtlasObjectInformation, ViewportCameraParameters, ViewportPosition,
                     DecodedAtlasInformationHash, AttributeTransformationParams, OccupancySynthesis,
                     GeometrySmoothing, AttributeSmoothing, VpccRegisteredSei, VdmcRegisteredSei>;

using SeiPayload = SeiPayloadOf<SeiPayloadData>;
using SeiMessage = SeiMessageOf<SeiPayload>;
using SeiRbsp = SeiRbspOf<SeiMessage>;

// Fills in the derived and framing fields of a message built by hand from payloadType and the
// payload: sm_payload_type_byte, payloadSize, sm_payload_size_byte, more_data_in_payload (set
// when the payload does not end on a byte boundary or carries extension data).
Status finalize_sei_message(SeiMessage& m, const SeiContext& ctx);
// The same for every message, and the more_rbsp_data answers.
Status finalize_sei_rbsp(SeiRbsp& s, const SeiContext& ctx);

namespace sei_detail {

// The body of sei_payload(): the payload structure of payloadType, by the list of its NAL kind.
template <class V, class P>
Status sei_payload_body(V& v, P& p, uint64_t payloadType, uint64_t payloadSize,
                        const SeiContext& ctx);

}  // namespace sei_detail

// The atlas's payload table (F.2.1) for the shared framing.
struct AtlasSeiFamily {
  using Context = SeiContext;
  static constexpr const char* kPayloadClause = "ISO/IEC 23090-5 F.2.1";
  static constexpr const char* kWhat = "the sei_payload";
  static const char* name(uint64_t type) { return names::sei_payload_type(type); }
  template <class V, class P>
  static Status body(V& v, P& p, uint64_t type, uint64_t size, const SeiContext& ctx) {
    return sei_detail::sei_payload_body(v, p, type, size, ctx);
  }
};

template <class V, class S>
Status sei_rbsp(V& v, S& s, const SeiContext& ctx);

}  // namespace v3c
