// Code-point names of the base-mesh sub-bitstream (../shared/reference/V3C-TABLES.md), and the
// framing of base-mesh SEI messages built by hand.
#include <array>

#include "v3c/syntax/basemesh/base_mesh_nal_unit.hpp"

namespace v3c {
namespace names {
namespace {

constexpr std::array<const char*, 7> kAttributeType = {
    "COLOR", "MATERIALID", "TRANSPARENCY", "REFLECTANCE", "NORMAL", "TEXCOORD", "FACEGROUPID"};
constexpr std::array<const char*, 3> kSubmeshType = {"P_BASEMESH", "I_BASEMESH", "SKIP_BASEMESH"};

}  // namespace

const char* base_mesh_attribute_type(uint64_t v) {
  if (v < kAttributeType.size()) return kAttributeType[v];
  return v == 15 ? "UNSPECIFIED" : nullptr;
}

const char* base_mesh_submesh_type(uint64_t v) {
  return v < kSubmeshType.size() ? kSubmeshType[v] : nullptr;
}

const char* base_mesh_sei_payload_type(uint64_t v) {
  switch (v) {
    case BMSEI_FRAME_TIMING:
      return "basemesh_frame_timing";
    case BMSEI_COMPONENT_CODEC_MAPPING:
      return "component_codec_mapping";
    case BMSEI_ATTRIBUTE_TRANSFORMATION_PARAMS:
      return "basemesh_attribute_transformation_params";
    default:
      return v <= BMSEI_PREFIX_INDICATION ? sei_payload_type(v) : nullptr;
  }
}

}  // namespace names

Status finalize_base_mesh_sei_rbsp(BaseMeshSeiRbsp& s, unsigned nal_unit_type) {
  const BaseMeshSeiFamily::Context ctx{is_base_mesh_prefix_sei(nal_unit_type)};
  for (size_t i = 0; i < s.messages.size(); ++i) {
    TRY(finalize_sei_message_of<BaseMeshSeiFamily>(s.messages[i], ctx));
    s.messages[i].more_rbsp_data = i + 1 < s.messages.size();
  }
  return {};
}

}  // namespace v3c
