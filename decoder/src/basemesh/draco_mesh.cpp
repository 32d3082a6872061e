#include "draco_mesh.hpp"

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>

#include <string>

namespace v3c::decoder {
namespace {

Status failure(const std::string& what) { return Status(Error{"Draco: " + what, "", 0}); }

}  // namespace

Status decode_draco_mesh(std::span<const uint8_t> bitstream, Mesh& out) {
  out = Mesh{};
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bitstream.data()), bitstream.size());
  const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!type.ok()) return failure(type.status().error_msg_string());
  if (type.value() != draco::TRIANGULAR_MESH)
    return failure("the bitstream codes a point cloud, not a triangle mesh");
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) return failure(decoded.status().error_msg_string());
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();

  const draco::PointAttribute* position =
      mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (!position || position->num_components() != 3)
    return failure("the mesh has no 3-component position attribute");
  const draco::PointAttribute* texcoord =
      mesh->GetNamedAttribute(draco::GeometryAttribute::TEX_COORD);
  if (texcoord && texcoord->num_components() != 2)
    return failure("the texture coordinate attribute has " +
                   std::to_string(texcoord->num_components()) + " components, not 2");

  out.positions.reserve(position->size());
  for (draco::AttributeValueIndex i(0); i < static_cast<uint32_t>(position->size()); ++i) {
    std::array<int32_t, 3> v{};
    if (!position->ConvertValue<int32_t, 3>(i, v.data()))
      return failure("a position value does not convert to int32");
    out.positions.push_back({double(v[0]), double(v[1]), double(v[2])});
  }
  if (texcoord) {
    out.texcoords.reserve(texcoord->size());
    for (draco::AttributeValueIndex i(0); i < static_cast<uint32_t>(texcoord->size()); ++i) {
      std::array<int32_t, 2> v{};
      if (!texcoord->ConvertValue<int32_t, 2>(i, v.data()))
        return failure("a texture coordinate value does not convert to int32");
      out.texcoords.push_back({double(v[0]), double(v[1])});
    }
  }
  out.triangles.reserve(mesh->num_faces());
  if (texcoord) out.texcoord_triangles.reserve(mesh->num_faces());
  for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh->face(f);
    std::array<int32_t, 3> t{}, tt{};
    for (size_t c = 0; c < 3; ++c) {
      t[c] = static_cast<int32_t>(position->mapped_index(face[c]).value());
      if (texcoord) tt[c] = static_cast<int32_t>(texcoord->mapped_index(face[c]).value());
    }
    out.triangles.push_back(t);
    if (texcoord) out.texcoord_triangles.push_back(tt);
  }
  return {};
}

}  // namespace v3c::decoder
