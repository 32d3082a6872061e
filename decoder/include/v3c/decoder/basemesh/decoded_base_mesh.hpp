// A decoded base-mesh frame: its submeshes' meshes as the base-mesh decoder leaves them.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "v3c/decoder/mesh/mesh.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

struct DecodedSubmesh {
  uint32_t submesh_id = 0;           // smh_id
  uint32_t submesh_index = 0;        // its position in the BMFPS's submesh list
  uint32_t type = 0;                 // smh_type
  std::shared_ptr<const Mesh> mesh;  // nullptr where the submesh could not be decoded
  Status status;                     // why not
};

struct DecodedBaseMeshFrame {
  int64_t order = 0;  // the base-mesh frame order count
  uint64_t frame_index = 0;
  uint32_t submesh_count = 0;             // bmsi_num_submeshes_minus1 + 1 of the frame's BMFPS
  std::vector<uint32_t> submesh_ids;      // its bmsi_submesh_id, by submesh index
  std::vector<DecodedSubmesh> submeshes;  // in decoding order
};

}  // namespace v3c::decoder
