#include "v3c/decoder/video/raw_video.hpp"

#include <fmt/format.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "v3c/decoder/md5.hpp"

extern "C" {
#include <libavutil/imgutils.h>
#include <libavutil/pixdesc.h>
}

namespace v3c::video {
namespace {

std::optional<uint32_t> number(std::string_view s) {
  uint32_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v == 0) return std::nullopt;
  return v;
}

}  // namespace

size_t RawVideoLayout::picture_bytes() const {
  return std::accumulate(plane_bytes.begin(), plane_bytes.end(), size_t{0});
}

std::optional<RawVideoLayout> raw_video_layout(std::string_view name) {
  if (!name.ends_with(".yuv")) return std::nullopt;
  const std::string_view base = name.substr(0, name.size() - 4);
  const size_t format_at = base.rfind('_');
  if (format_at == std::string_view::npos || format_at == 0) return std::nullopt;
  const size_t size_at = base.rfind('_', format_at - 1);
  if (size_at == std::string_view::npos) return std::nullopt;
  const std::string_view size = base.substr(size_at + 1, format_at - size_at - 1);
  const size_t x = size.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  const auto width = number(size.substr(0, x)), height = number(size.substr(x + 1));
  if (!width || !height || *width > 65536 || *height > 65536) return std::nullopt;

  RawVideoLayout l;
  l.format = std::string(base.substr(format_at + 1));
  l.stem = std::string(base.substr(0, size_at));
  l.width = *width;
  l.height = *height;
  const AVPixelFormat f = av_get_pix_fmt(l.format.c_str());
  const AVPixFmtDescriptor* d = f == AV_PIX_FMT_NONE ? nullptr : av_pix_fmt_desc_get(f);
  if (!d || (d->flags & (AV_PIX_FMT_FLAG_RGB | AV_PIX_FMT_FLAG_ALPHA | AV_PIX_FMT_FLAG_PAL |
                         AV_PIX_FMT_FLAG_BITSTREAM | AV_PIX_FMT_FLAG_HWACCEL)))
    return std::nullopt;
  for (int i = 0; i < d->nb_components; ++i)  // one plane a component (not NV12's)
    if (d->comp[i].plane != i) return std::nullopt;
  if (d->comp[0].depth > 16 || (d->comp[0].depth > 8 && (d->flags & AV_PIX_FMT_FLAG_BE)))
    return std::nullopt;
  l.bit_depth = static_cast<uint8_t>(d->comp[0].depth);
  if (d->nb_components == 1)
    l.chroma_format = ChromaFormat::yuv400;
  else if (d->log2_chroma_w == 1 && d->log2_chroma_h == 1)
    l.chroma_format = ChromaFormat::yuv420;
  else if (d->log2_chroma_w == 1 && d->log2_chroma_h == 0)
    l.chroma_format = ChromaFormat::yuv422;
  else if (d->log2_chroma_w == 0 && d->log2_chroma_h == 0)
    l.chroma_format = ChromaFormat::yuv444;
  else
    return std::nullopt;
  int lines[4] = {};
  ptrdiff_t line_sizes[4] = {};
  size_t sizes[4] = {};
  if (av_image_fill_linesizes(lines, f, static_cast<int>(l.width)) < 0) return std::nullopt;
  for (int i = 0; i < 4; ++i) line_sizes[i] = lines[i];
  if (av_image_fill_plane_sizes(sizes, f, static_cast<int>(l.height), line_sizes) < 0)
    return std::nullopt;
  for (int i = 0; i < d->nb_components; ++i) l.plane_bytes.push_back(sizes[i]);
  return l;
}

Status raw_video_hashes(const std::string& path, const RawVideoLayout& layout,
                        std::vector<RawPictureHashes>& out) {
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  const size_t picture = layout.picture_bytes();
  if (ec) return Status(Error{"cannot be read: " + ec.message(), path, 0});
  if (picture == 0 || size % picture != 0)
    return Status(Error{fmt::format("its {} bytes are not a whole number of {}-byte {}x{} {} "
                                    "pictures",
                                    size, picture, layout.width, layout.height, layout.format),
                        path, 0});
  std::ifstream in(path, std::ios::binary);
  std::vector<uint8_t> plane, words;
  for (uint64_t k = 0; k < size / picture; ++k) {
    RawPictureHashes& h = out.emplace_back();
    for (const size_t bytes : layout.plane_bytes) {
      plane.resize(bytes);
      if (!in.read(reinterpret_cast<char*>(plane.data()), static_cast<std::streamsize>(bytes)))
        return Status(Error{"cannot be read", path, 0});
      h.planes.push_back(decoder::md5_hex(plane));
      if (layout.bit_depth > 8) continue;
      words.assign(plane.size() * 2, 0);
      for (size_t i = 0; i < plane.size(); ++i) words[2 * i] = plane[i];
      h.planes_as_words.push_back(decoder::md5_hex(words));
    }
  }
  return {};
}

}  // namespace v3c::video
