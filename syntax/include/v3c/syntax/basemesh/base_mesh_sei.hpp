// SEI RBSPs of the base-mesh sub-bitstream: sei_rbsp, sei_message and sei_payload framed as in
// the atlas (ISO/IEC 23090-5 8.3.6.4, 8.3.8, F.2.1), with the base-mesh payload table
// (ISO/IEC 23090-29 H.14.1.1): filler, user data and the base-mesh attribute transformation
// parameters (H.14.1.10) are parsed; the other listed types, for which the test model has no
// syntax, and the reserved ones are one bytes element with a diagnostic.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "v3c/syntax/out_of_line_variant.hpp"
#include "v3c/syntax/sei/sei.hpp"
#include "v3c/syntax/sei/sei_basic.hpp"
#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/sei/sei_framing.hpp"
#include "v3c/syntax/v3c/nal_unit_types.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

// Base-mesh SEI payloadType values (../shared/reference/V3C-TABLES.md).
enum BaseMeshSeiPayloadType : uint16_t {
  BMSEI_BUFFERING_PERIOD = 0,
  BMSEI_FRAME_TIMING = 1,
  BMSEI_FILLER_PAYLOAD = 2,
  BMSEI_USER_DATA_REGISTERED_ITU_T_T35 = 3,
  BMSEI_USER_DATA_UNREGISTERED = 4,
  BMSEI_RECOVERY_POINT = 5,
  BMSEI_NO_RECONSTRUCTION = 6,
  BMSEI_TIME_CODE = 7,
  BMSEI_MANIFEST = 8,
  BMSEI_PREFIX_INDICATION = 9,
  BMSEI_COMPONENT_CODEC_MAPPING = 10,
  BMSEI_ATTRIBUTE_TRANSFORMATION_PARAMS = 11,
};

namespace names {
const char* base_mesh_sei_payload_type(uint64_t v);  // nullptr for a reserved type
}  // namespace names

// Whether the base-mesh sei_payload() of the NAL unit kind lists payloadType.
constexpr bool base_mesh_sei_payload_listed(uint64_t t, bool prefix) {
  return prefix ? t <= BMSEI_ATTRIBUTE_TRANSFORMATION_PARAMS
                : (t == BMSEI_FILLER_PAYLOAD || t == BMSEI_USER_DATA_REGISTERED_ITU_T_T35 ||
                   t == BMSEI_USER_DATA_UNREGISTERED);
}

struct BaseMeshAttributeTransformationDimension {
  bool bmatp_scale_params_enabled_flag = false;
  bool bmatp_offset_params_enabled_flag = false;
  uint32_t bmatp_attribute_scale = 0;
  int32_t bmatp_attribute_offset = 0;
  bool operator==(const BaseMeshAttributeTransformationDimension&) const = default;
};

struct BaseMeshAttributeTransformationUpdate {
  uint8_t bmatp_attribute_idx = 0;
  uint8_t bmatp_dimension_minus1 = 0;
  std::vector<BaseMeshAttributeTransformationDimension> dimensions;  // by i
  bool operator==(const BaseMeshAttributeTransformationUpdate&) const = default;
};

struct BaseMeshAttributeTransformationParams {
  bool bmatp_cancel_flag = false;
  uint32_t bmatp_num_attribute_updates = 0;
  std::vector<BaseMeshAttributeTransformationUpdate> updates;  // by j
  bool bmatp_persistence_flag = false;
  bool operator==(const BaseMeshAttributeTransformationParams&) const = default;
};

using BaseMeshSeiPayloadData =
    OutOfLineVariant<ReservedSeiMessage, FillerPayload, UserDataRegisteredItuTT35,
                     UserDataUnregistered, BaseMeshAttributeTransformationParams>;

using BaseMeshSeiPayload = SeiPayloadOf<BaseMeshSeiPayloadData>;
using BaseMeshSeiMessage = SeiMessageOf<BaseMeshSeiPayload>;
using BaseMeshSeiRbsp = SeiRbspOf<BaseMeshSeiMessage>;

// Fills in the framing of messages built by hand from payloadType and the payload (see
// finalize_sei_message()); `nal_unit_type` is that of the SEI NAL unit.
Status finalize_base_mesh_sei_rbsp(BaseMeshSeiRbsp& s, unsigned nal_unit_type);

namespace base_mesh_detail {

template <class V, class P>
Status sei_payload_body(V& v, P& p, uint64_t payloadType, uint64_t payloadSize, bool prefix);

}  // namespace base_mesh_detail

// The base-mesh payload table (H.14.1.1) for the shared framing; the context is whether the
// NAL unit is a prefix SEI one.
struct BaseMeshSeiFamily {
  struct Context {
    bool prefix = true;
  };
  static constexpr const char* kPayloadClause = "ISO/IEC 23090-29 H.14.1.1";
  static constexpr const char* kWhat = "the base-mesh sei_payload";
  static const char* name(uint64_t type) { return names::base_mesh_sei_payload_type(type); }
  template <class V, class P>
  static Status body(V& v, P& p, uint64_t type, uint64_t size, const Context& ctx) {
    return base_mesh_detail::sei_payload_body(v, p, type, size, ctx.prefix);
  }
};

constexpr bool is_base_mesh_prefix_sei(unsigned nal_unit_type) {
  return nal_unit_type == MESH_NAL_PREFIX_NSEI || nal_unit_type == MESH_NAL_PREFIX_ESEI;
}

template <class V, class S>
Status base_mesh_sei_rbsp(V& v, S& s, unsigned nal_unit_type);

}  // namespace v3c
