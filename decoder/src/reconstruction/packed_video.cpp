#include "v3c/decoder/reconstruction/packed_video.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

namespace v3c::decoder {
namespace {

Status failure(const std::string& what) { return Status(Error{"packed video: " + what, "", 0}); }

// The rectangle (0, 0) .. (width, height) of luma samples of `from`, every plane.
Status crop(const video::Picture& from, uint32_t width, uint32_t height, video::Picture& out) {
  if (from.planes.empty() || width > from.width() || height > from.height())
    return failure(fmt::format("a {}x{} region does not fit the {}x{} picture", width, height,
                               from.width(), from.height()));
  out = video::Picture{};
  out.index = from.index;
  out.chroma_format = from.chroma_format;
  for (size_t k = 0; k < from.planes.size(); ++k) {
    const video::Plane& src = from.planes[k];
    // Chroma planes keep their subsampling.
    const uint32_t w = k == 0 ? width : (width * src.width + from.width() - 1) / from.width();
    const uint32_t h = k == 0 ? height : (height * src.height + from.height() - 1) / from.height();
    video::Plane& p = out.planes.emplace_back();
    p.width = w;
    p.height = h;
    p.bit_depth = src.bit_depth;
    p.stride = p.row_bytes();
    p.storage.resize(p.stride * h);
    for (uint32_t y = 0; y < h; ++y)
      std::copy_n(src.row(y), p.stride, p.storage.data() + size_t{y} * p.stride);
    p.data = p.storage.data();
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
    return failure("no displacement region (region 1)");
  const PackedRegion& r = info.regions[1];
  const uint32_t w = r.pin_region_width_minus1 + 1u, h = r.pin_region_height_minus1 + 1u;
  const video::Plane& luma = packed.planes[0];
  if (w > luma.width || h > luma.height)
    return failure(fmt::format("the displacement region {}x{} is larger than the {}x{} picture", w,
                               h, luma.width, luma.height));
  out = video::Picture{};
  out.index = packed.index;
  out.chroma_format = video::ChromaFormat::yuv420;
  video::Plane& p = out.planes.emplace_back();
  p.width = w;
  p.height = h;
  p.bit_depth = luma.bit_depth;
  p.stride = p.row_bytes();
  p.storage.resize(p.stride * h);
  for (uint32_t y = 0; y < h; ++y)
    std::copy_n(luma.row(luma.height - h + y), p.stride, p.storage.data() + size_t{y} * p.stride);
  p.data = p.storage.data();
  return {};
}

Status packed_texture(const video::Picture& packed, const V3cParameterSet& vps, uint32_t atlas_id,
                      video::Picture& out) {
  if (!packed_video(vps, atlas_id)) return failure("the VPS signals no packed video");
  const VpsExtension* ext = vps.find_extension(VPS_EXT_VDMC);
  const VpsAtlas* atlas = vps.find_atlas(atlas_id);
  const auto k = atlas ? static_cast<size_t>(atlas - vps.atlases.data()) : 0;
  if (!ext || k >= ext->vdmc.atlases.size() ||
      ext->vdmc.atlases[k].vps_ext_attribute_frame_width.empty() ||
      ext->vdmc.atlases[k].vps_ext_attribute_frame_height.empty())
    return failure("the VPS gives no attribute frame size");
  const VdmcAtlasExtension& a = ext->vdmc.atlases[k];
  return crop(packed, a.vps_ext_attribute_frame_width[0], a.vps_ext_attribute_frame_height[0], out);
}

}  // namespace v3c::decoder
