#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"

namespace v3c {

const char* mesh_codec_name(uint64_t) { return nullptr; }

}  // namespace v3c
