#include "v3c/decoder/reconstruction/packed_video.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "../failure.hpp"

namespace v3c::decoder {
namespace {

// The rectangle (0, 0) .. (width, height) of luma samples of `from`, every plane.
Status crop(const video::Picture& from, uint32_t width, uint32_t height, video::Picture& out) {
  if (from.planes.empty() || width > from.width() || height > from.height())
    return failure(stage::packed_video, fmt::format("a {}x{} region does not fit the {}x{} picture",
                                                    width, height, from.width(), from.height()));
  out = video::Picture{};
  out.index = from.index;
  out.chroma_format = from.chroma_format;
  for (size_t k = 0; k < from.planes.size(); ++k) {
    const video::Plane& src = from.planes[k];
    // Chroma planes keep their subsampling.
    const uint32_t w = k == 0 ? width : (width * src.width + from.width() - 1) / from.width();
    const uint32_t h = k == 0 ? height : (height * src.height + from.height() - 1) / from.height();
    out.planes.push_back(video::copy_rows(src, 0, w, h));
  }
  return {};
}

}  // namespace

const PackingInformation* packed_video(const V3cParameterSet& vps, uint32_t atlas_id) {
  const VpsExtension* ext = vps.find_extension(VPS_EXT_PACKED);
  if (!ext || ext->packed.packing.empty() || ext->packed.vps_packed_video_present_flag.empty() ||
      !ext->packed.vps_packed_video_present_flag[0] || !vps.find_atlas(atlas_id))
    return nullptr;
  return &ext->packed.packing[0];
}

Status packed_displacements(const video::Picture& packed, const PackingInformation& info,
                            video::Picture& out) {
  if (info.regions.size() < 2 || packed.planes.empty())
    return failure(stage::packed_video, "no displacement region (region 1)");
  const PackedRegion& r = info.regions[1];
  const uint32_t w = r.pin_region_width_minus1 + 1u, h = r.pin_region_height_minus1 + 1u;
  const video::Plane& luma = packed.planes[0];
  if (w > luma.width || h > luma.height)
    return failure(stage::packed_video,
                   fmt::format("the displacement region {}x{} is larger than the {}x{} picture", w,
                               h, luma.width, luma.height));
  out = video::Picture{};
  out.index = packed.index;
  out.chroma_format = video::ChromaFormat::yuv420;
  out.planes.push_back(video::copy_rows(luma, luma.height - h, w, h));
  return {};
}

Status packed_texture(const video::Picture& packed, const V3cParameterSet& vps, uint32_t atlas_id,
                      video::Picture& out) {
  if (!packed_video(vps, atlas_id))
    return failure(stage::packed_video, "the VPS signals no packed video");
  const VpsExtension* ext = vps.find_extension(VPS_EXT_VDMC);
  const VpsAtlas* atlas = vps.find_atlas(atlas_id);
  const auto k = atlas ? static_cast<size_t>(atlas - vps.atlases.data()) : 0;
  if (!ext || k >= ext->vdmc.atlases.size() ||
      ext->vdmc.atlases[k].vps_ext_attribute_frame_width.empty() ||
      ext->vdmc.atlases[k].vps_ext_attribute_frame_height.empty())
    return failure(stage::packed_video, "the VPS gives no attribute frame size");
  const VdmcAtlasExtension& a = ext->vdmc.atlases[k];
  return crop(packed, a.vps_ext_attribute_frame_width[0], a.vps_ext_attribute_frame_height[0], out);
}

std::string UnpackedComponent::name() const {
  const char* type = unit_type == V3C_OVD ? "ovd" : unit_type == V3C_GVD ? "gvd" : "avd";
  std::string out = unit_type == V3C_AVD
                        ? fmt::format("{}_attr{}_map{}", type, attribute_index, map_index)
                        : fmt::format("{}_map{}", type, map_index);
  if (unit_type == V3C_AVD && partition_index > 0) out += fmt::format("_part{}", partition_index);
  if (auxiliary) out += "_aux";
  return out;
}

Status unpack_regions(const video::Picture& packed, const PackingInformation& info,
                      std::vector<UnpackedComponent>& out) {
  out.clear();
  if (packed.planes.empty()) return failure(stage::packed_video, "an empty picture");
  const uint32_t width = packed.width(), height = packed.height();
  auto same = [](const UnpackedComponent& c, const UnpackedComponent& d) {
    return c.unit_type == d.unit_type && c.map_index == d.map_index &&
           c.attribute_index == d.attribute_index && c.partition_index == d.partition_index &&
           c.auxiliary == d.auxiliary;
  };
  // The components, each with the luma size its regions span.
  std::vector<std::pair<uint32_t, uint32_t>> sizes;
  std::vector<size_t> component_of;
  for (size_t i = 0; i < info.regions.size(); ++i) {
    const PackedRegion& r = info.regions[i];
    UnpackedComponent c;
    c.unit_type = static_cast<uint8_t>(r.pin_region_type_id_minus2 + 2);
    if (c.unit_type < V3C_OVD || c.unit_type > V3C_AVD)
      return failure(stage::packed_video,
                     fmt::format("region {} is of unit type {}, not a video's", i, c.unit_type));
    if (r.pin_region_rotation_flag)
      return failure(stage::packed_video,
                     fmt::format("region {} is rotated: rotated regions are not unpacked", i));
    const uint32_t w = r.pin_region_width_minus1 + 1u, h = r.pin_region_height_minus1 + 1u;
    if (uint64_t{r.pin_region_top_left_x} + w > width ||
        uint64_t{r.pin_region_top_left_y} + h > height)
      return failure(
          stage::packed_video,
          fmt::format("region {} ({}x{} at {}, {}) is outside the {}x{} picture", i, w, h,
                      r.pin_region_top_left_x, r.pin_region_top_left_y, width, height));
    c.map_index = r.pin_region_map_index;
    c.auxiliary = r.pin_region_auxiliary_data_flag;
    if (c.unit_type == V3C_AVD) {
      c.attribute_index = r.pin_region_attr_index;
      c.partition_index = r.pin_region_attr_partition_index;
    }
    size_t k = 0;
    while (k < out.size() && !same(out[k], c)) ++k;
    if (k == out.size()) {
      out.push_back(std::move(c));
      sizes.emplace_back(0, 0);
    }
    sizes[k].first = std::max(sizes[k].first, r.pin_region_unpack_top_left_x + w);
    sizes[k].second = std::max(sizes[k].second, r.pin_region_unpack_top_left_y + h);
    component_of.push_back(k);
  }
  for (size_t k = 0; k < out.size(); ++k) {
    video::Picture& p = out[k].picture;
    p.index = packed.index;
    p.chroma_format = packed.chroma_format;
    for (const video::Plane& src : packed.planes) {
      video::Plane& q = p.planes.emplace_back();
      q.width = (sizes[k].first * src.width + width - 1) / width;
      q.height = (sizes[k].second * src.height + height - 1) / height;
      q.bit_depth = src.bit_depth;
      q.stride = q.row_bytes();
      q.storage.assign(q.stride * q.height, 0);
      q.data = q.storage.data();
    }
  }
  for (size_t i = 0; i < info.regions.size(); ++i) {
    const PackedRegion& r = info.regions[i];
    video::Picture& p = out[component_of[i]].picture;
    for (size_t k = 0; k < packed.planes.size(); ++k) {
      const video::Plane& src = packed.planes[k];
      video::Plane& dst = p.planes[k];
      // Luma coordinates scaled to the plane's subsampling.
      const auto scale_x = [&](uint64_t v) { return static_cast<uint32_t>(v * src.width / width); };
      const auto scale_y = [&](uint64_t v) {
        return static_cast<uint32_t>(v * src.height / height);
      };
      const uint32_t w = scale_x(r.pin_region_width_minus1 + 1u);
      const uint32_t h = scale_y(r.pin_region_height_minus1 + 1u);
      const uint32_t sx = scale_x(r.pin_region_top_left_x), sy = scale_y(r.pin_region_top_left_y);
      const uint32_t dx = scale_x(r.pin_region_unpack_top_left_x);
      const uint32_t dy = scale_y(r.pin_region_unpack_top_left_y);
      const size_t bytes = size_t{w} * src.bytes_per_sample();
      for (uint32_t y = 0; y < h; ++y)
        std::copy_n(
            src.row(sy + y) + size_t{sx} * src.bytes_per_sample(), bytes,
            dst.storage.data() + size_t{dy + y} * dst.stride + size_t{dx} * dst.bytes_per_sample());
    }
  }
  return {};
}

}  // namespace v3c::decoder
