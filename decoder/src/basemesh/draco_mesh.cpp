#include "v3c/decoder/basemesh/draco.hpp"

#include <draco/compression/decode.h>
#include <draco/core/draco_version.h>
#include <draco/mesh/mesh.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "../failure.hpp"

namespace v3c::decoder {
namespace {

template <size_t N>
Status read_attribute(const draco::PointCloud& pc, const draco::PointAttribute& a, const char* what,
                      std::vector<std::array<double, N>>& values,
                      std::vector<uint32_t>& per_point) {
  if (a.num_components() != N)
    return failure(stage::draco, std::string("the ") + what + " attribute has " +
                                     std::to_string(a.num_components()) + " components, not " +
                                     std::to_string(N));
  values.resize(a.size());
  for (draco::AttributeValueIndex i(0); i < static_cast<uint32_t>(a.size()); ++i)
    if (!a.ConvertValue<double, N>(i, values[i.value()].data()))
      return failure(stage::draco,
                     std::string("a ") + what + " value does not convert to a number");
  per_point.resize(pc.num_points());
  for (draco::PointIndex p(0); p < pc.num_points(); ++p)
    per_point[p.value()] = a.mapped_index(p).value();
  return {};
}

// As the model: each value as an int32 (truncated toward zero), then as a double.
template <size_t N>
Status as_int32(std::vector<std::array<double, N>>& values, const char* what) {
  for (auto& value : values)
    for (double& v : value) {
      if (!(v >= -2147483648.0 && v < 2147483648.0))
        return failure(stage::draco, std::string("a ") + what + " value does not convert to int32");
      v = std::trunc(v);
    }
  return {};
}

}  // namespace

Status decode_draco(std::span<const uint8_t> bitstream, DracoGeometry& out) {
  out = DracoGeometry{};
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bitstream.data()), bitstream.size());
  const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!type.ok()) return failure(stage::draco, type.status().error_msg_string());
  draco::Decoder decoder;
  std::unique_ptr<draco::PointCloud> pc;
  if (type.value() == draco::TRIANGULAR_MESH) {
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) return failure(stage::draco, decoded.status().error_msg_string());
    std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    out.mesh = true;
    out.faces.resize(mesh->num_faces());
    for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
      for (size_t c = 0; c < 3; ++c) out.faces[f.value()][c] = mesh->face(f)[c].value();
    pc = std::move(mesh);
  } else if (type.value() == draco::POINT_CLOUD) {
    auto decoded = decoder.DecodePointCloudFromBuffer(&buffer);
    if (!decoded.ok()) return failure(stage::draco, decoded.status().error_msg_string());
    pc = std::move(decoded).value();
  } else {
    return failure(stage::draco, "the bitstream codes no geometry type libdraco knows");
  }
  out.points = pc->num_points();
  const draco::PointAttribute* position = pc->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (!position) return failure(stage::draco, "the geometry has no position attribute");
  TRY(read_attribute<3>(*pc, *position, "position", out.positions, out.point_positions));
  if (const draco::PointAttribute* t = pc->GetNamedAttribute(draco::GeometryAttribute::TEX_COORD))
    TRY(read_attribute<2>(*pc, *t, "texture coordinate", out.texcoords, out.point_texcoords));
  return {};
}

Status decode_draco_mesh(std::span<const uint8_t> bitstream, Mesh& out) {
  out = Mesh{};
  DracoGeometry g;
  TRY(decode_draco(bitstream, g));
  if (!g.mesh)
    return failure(stage::draco, "the bitstream codes a point cloud, not a triangle mesh");
  TRY(as_int32(g.positions, "position"));
  TRY(as_int32(g.texcoords, "texture coordinate"));
  out.positions = std::move(g.positions);
  out.texcoords = std::move(g.texcoords);
  const bool uv = !out.texcoords.empty();
  out.triangles.reserve(g.faces.size());
  if (uv) out.texcoord_triangles.reserve(g.faces.size());
  for (const auto& face : g.faces) {
    std::array<int32_t, 3> t{}, tt{};
    for (size_t c = 0; c < 3; ++c) {
      t[c] = static_cast<int32_t>(g.point_positions[face[c]]);
      if (uv) tt[c] = static_cast<int32_t>(g.point_texcoords[face[c]]);
    }
    out.triangles.push_back(t);
    if (uv) out.texcoord_triangles.push_back(tt);
  }
  return {};
}

const char* draco_version() { return draco::kDracoVersion; }

}  // namespace v3c::decoder
