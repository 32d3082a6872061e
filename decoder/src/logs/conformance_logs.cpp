#include "v3c/decoder/logs/conformance_logs.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "v3c/decoder/logs/atlas_logs.hpp"
#include "v3c/decoder/video/picture_hash.hpp"

namespace v3c::decoder {
namespace {

void append_lines(std::string& text, const std::vector<std::string>& lines) {
  for (const std::string& line : lines) text += line + "\n";
}

// The section of pictures of this kind (and, of an attribute, this attribute index), added
// empty at the end when there is none yet.
PictureLogSection& section_of(std::vector<PictureLogSection>& sections,
                              PictureLogSection::Kind kind, uint32_t attribute_index,
                              uint32_t attribute_type) {
  auto it = std::find_if(sections.begin(), sections.end(), [&](const PictureLogSection& s) {
    return s.kind == kind &&
           (kind != PictureLogSection::Kind::attribute || s.attribute_index == attribute_index);
  });
  if (it != sections.end()) return *it;
  return sections.emplace_back(PictureLogSection{kind, attribute_index, attribute_type, {}, 0, 0});
}

}  // namespace

void ConformanceLogCollector::add(const AssembledFrame& frame) {
  Atlas& a = atlases_[frame.atlas_id];
  if (frame.vps && !frame.vps->find_extension(VPS_EXT_VDMC)) {
    a.tmc2 = true;
    if (!frame.atlas || !a.tmc2_unsupported.empty()) return;
    const std::string why = tmc2_unsupported(*frame.atlas);
    if (!why.empty()) {
      a.tmc2_unsupported =
          fmt::format("{} (atlas {}, frame {})", why, frame.atlas_id, frame.atlas->order);
      return;
    }
    const uint64_t at = frame.atlas->decode_index;  // TMC2 writes them in decoding order
    a.tmc2_hls[at] = tmc2_hls_lines(*frame.atlas);
    a.tmc2_atlas[at] = tmc2_atlas_lines(*frame.atlas, *frame.vps);
    a.tmc2_tile[at] = tmc2_tile_lines(*frame.atlas);
    return;
  }
  if (frame.atlas) {
    const uint64_t index = frame.atlas->frame_index;
    if (frame.vps) a.atlas_lines[index] = atlas_log_lines(*frame.atlas, *frame.vps);
    a.tile_lines[index] = tile_log_lines(*frame.atlas);
    if (frame.atlas->asps && frame.atlas->asps->asps_vdmc_extension_present_flag)
      a.hls[frame.atlas->decode_index] = hls_log_frame(*frame.atlas);
  }
  if (frame.base_mesh && frame.base_mesh->decoded)
    a.base_mesh.push_back(base_mesh_log_frame(*frame.base_mesh->decoded));
  if (frame.displacement && frame.displacement->displacements)
    a.displacements.push_back(ac_displacement_log_frame(*frame.displacement->displacements));
}

void ConformanceLogCollector::add_picture(const V3cUnitHeader& unit, const V3cParameterSet& vps,
                                          const video::Picture& picture) {
  if (!vps.find_extension(VPS_EXT_VDMC)) {
    add_tmc2_picture(unit, vps, picture);
    return;
  }
  using Kind = PictureLogSection::Kind;
  Kind kind = Kind::geometry;
  uint32_t type = 0;
  if (unit.vuh_unit_type == V3C_PVD) {
    kind = Kind::packed;
  } else if (unit.vuh_unit_type == V3C_GVD) {
    if (unit.vuh_map_index != 0 || unit.vuh_auxiliary_video_flag) return;
  } else if (unit.vuh_unit_type == V3C_AVD) {
    const VpsAtlas* atlas = vps.find_atlas(unit.vuh_atlas_id);
    if (!atlas || unit.vuh_map_index != 0 || unit.vuh_auxiliary_video_flag ||
        unit.vuh_attribute_index >= atlas->attribute.attributes.size())
      return;
    type = atlas->attribute.attributes[unit.vuh_attribute_index].ai_attribute_type_id;
    if (type != ATTR_TEXTURE) return;  // the model logs texture attributes only
    kind = Kind::attribute;
  } else {
    return;  // occupancy: no V-DMC stream has one
  }
  PictureLogSection& section =
      section_of(atlases_[unit.vuh_atlas_id].pictures, kind, unit.vuh_attribute_index, type);
  const std::vector<std::string> md5s = video::picture_md5s(picture);
  std::array<std::string, 3> planes;
  for (size_t k = 0; k < planes.size() && k < md5s.size(); ++k) planes[k] = md5s[k];
  section.pictures.push_back(std::move(planes));
  section.width = picture.width();
  section.height = picture.height();
}

void ConformanceLogCollector::add_pictures(ConformanceLogCollector&& other) {
  for (auto& [id, from] : other.atlases_) {
    for (PictureLogSection& s : from.pictures) {
      PictureLogSection& to =
          section_of(atlases_[id].pictures, s.kind, s.attribute_index, s.attribute_type);
      to.pictures.insert(to.pictures.end(), std::make_move_iterator(s.pictures.begin()),
                         std::make_move_iterator(s.pictures.end()));
      to.width = s.width;
      to.height = s.height;
    }
  }
}

void ConformanceLogCollector::add_mesh_frame(uint32_t atlas_id, uint64_t frame_index,
                                             uint32_t submeshes, const Mesh& mesh,
                                             const Mesh& reconstructed) {
  const std::string md5 = conformance_md5(mesh);
  // Without post-reconstruction both are the one mesh: hashed once.
  atlases_[atlas_id].mesh_frames.push_back(
      {frame_index, submeshes, mesh.positions.size(), md5, reconstructed.positions.size(),
       &reconstructed == &mesh ? md5 : conformance_md5(reconstructed)});
}

void ConformanceLogCollector::add_tmc2_picture(const V3cUnitHeader& unit,
                                               const V3cParameterSet& vps,
                                               const video::Picture& picture) {
  using Kind = Tmc2PictureSection::Kind;
  const VpsAtlas* atlas = vps.find_atlas(unit.vuh_atlas_id);
  if (!atlas) return;
  Tmc2PictureSection s;
  unsigned bits = 8;
  s.multiple_map_streams = atlas->vps_multiple_map_streams_present_flag;
  s.map_index = s.multiple_map_streams ? unit.vuh_map_index : 0;
  s.auxiliary = unit.vuh_auxiliary_video_flag;
  if (unit.vuh_unit_type == V3C_OVD) {
    s.kind = Kind::occupancy;
  } else if (unit.vuh_unit_type == V3C_GVD) {
    s.kind = Kind::geometry;
    bits = atlas->geometry.gi_geometry_2d_bit_depth_minus1 + 1u;
  } else if (unit.vuh_unit_type == V3C_AVD &&
             unit.vuh_attribute_index < atlas->attribute.attributes.size()) {
    const AttributeEntry& e = atlas->attribute.attributes[unit.vuh_attribute_index];
    s.kind = Kind::attribute;
    s.attribute_index = unit.vuh_attribute_index;
    s.attribute_type = e.ai_attribute_type_id;
    bits = e.ai_attribute_2d_bit_depth_minus1 + 1u;
  } else {
    return;  // packed video: TMC2 v24 has none
  }
  auto& sections = atlases_[unit.vuh_atlas_id].tmc2_pictures;
  auto it = std::find_if(sections.begin(), sections.end(), [&](const Tmc2PictureSection& o) {
    return o.kind == s.kind && o.map_index == s.map_index && o.auxiliary == s.auxiliary &&
           o.attribute_index == s.attribute_index;
  });
  if (it == sections.end()) it = sections.insert(sections.end(), s);
  it->pictures.push_back(tmc2_picture_md5s(picture, s.kind, bits));
  it->width = picture.width();
  it->height = picture.height();
}

std::vector<std::string> ConformanceLogCollector::unsupported() const {
  std::vector<std::string> out;
  for (const auto& [id, a] : atlases_)
    if (!a.tmc2_unsupported.empty())
      out.push_back("not supported: " + a.tmc2_unsupported +
                    ": its atlas, tile and HLS logs are not written");
  return out;
}

std::vector<ConformanceLog> ConformanceLogCollector::logs() const {
  std::vector<ConformanceLog> out;
  bool tmc2 = false;
  for (const auto& [id, a] : atlases_) {
    if (a.tmc2) {
      tmc2 = true;
      const uint32_t atlas_id = id;  // a structured binding cannot be captured (before C++20's)
      auto log = [&](const char* kind, const std::map<uint64_t, std::string>& lines) {
        ConformanceLog l{atlas_id, kind, "", false, true};
        for (const auto& [at, text] : lines) l.text += text;
        out.push_back(std::move(l));
      };
      if (a.tmc2_unsupported.empty() && !a.tmc2_atlas.empty()) {
        log("atlas_log", a.tmc2_atlas);
        log("tile_log", a.tmc2_tile);
        log("hls_md5", a.tmc2_hls);
      }
      if (!a.tmc2_pictures.empty())
        out.push_back({id, "picture_log", tmc2_picture_log(a.tmc2_pictures), false, true});
      continue;
    }
    if (!a.tile_lines.empty()) {
      ConformanceLog atlas{id, "atlas_log", "**********ATLAS**********\n"};
      ConformanceLog tile{id, "tile_log", "**********TILE**********\n"};
      for (const auto& [index, lines] : a.atlas_lines) append_lines(atlas.text, lines);
      for (const auto& [index, lines] : a.tile_lines) append_lines(tile.text, lines);
      out.push_back(std::move(atlas));
      out.push_back(std::move(tile));
    }
    if (!a.base_mesh.empty()) {
      ConformanceLog log{id, "basemesh_log", std::string(kBaseMeshLogHeader) + "\n"};
      append_lines(log.text, base_mesh_log_lines(a.base_mesh));
      out.push_back(std::move(log));
    }
    // As the model: a V-DMC stream has the log even without arithmetic-coded displacements.
    if (!a.base_mesh.empty() || !a.displacements.empty()) {
      ConformanceLog log{id, "ac_displacement_log", std::string(kAcDisplacementLogHeader) + "\n"};
      append_lines(log.text, ac_displacement_log_lines(a.displacements));
      out.push_back(std::move(log));
    }
    if (!a.mesh_frames.empty()) {
      out.push_back({id, "mframe_log", mesh_frame_log_text(a.mesh_frames)});
      out.push_back({id, "rec_mframe_log", reconstructed_mesh_frame_log_text(a.mesh_frames)});
    }
    // Only where every frame's SEI messages are hashed: the log is whole or not written.
    const bool hls_whole = std::none_of(a.hls.begin(), a.hls.end(),
                                        [](const auto& f) { return f.second.unsupported; });
    // The model's bitstream description: a placeholder, the same for every stream.
    if (!a.hls.empty())
      out.push_back({id, "dscr_bitstr",
                     "**********BITSTREAM DESCRIPTION**********\n"
                     " (add description of conformance bitstream here)"});
    if (!a.hls.empty() && hls_whole) {
      ConformanceLog log{id, "hls_md5", std::string(kHlsLogHeader) + "\n"};
      for (const auto& [index, f] : a.hls) append_lines(log.text, f.lines);
      out.push_back(std::move(log));
    }
    if (!a.pictures.empty()) {
      ConformanceLog log{id, "picture_log", std::string(kPictureLogHeader) + "\n"};
      append_lines(log.text, picture_log_lines(a.pictures));
      out.push_back(std::move(log));
    }
  }
  // As the models: the MD5 without a newline after it.
  if (!stream_md5_.empty() && tmc2)
    out.push_back({0, "bitstream_md5", "BITSTRMD5 = " + stream_md5_, true, true});
  else if (!stream_md5_.empty())
    out.push_back({0, "bitstream_md5",
                   "**********VDMC BITSTREAM**********\nBITSTRMD5 = " + stream_md5_, true});
  return out;
}

}  // namespace v3c::decoder
