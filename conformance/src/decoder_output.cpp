#include "v3c/conformance/decoder_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "v3c/conformance/log_files.hpp"
#include "v3c/decoder/md5.hpp"
#include "v3c/decoder/mesh/mesh_hash.hpp"
#include "v3c/decoder/mesh/mesh_reading.hpp"
#include "v3c/decoder/video/png_writer.hpp"
#include "v3c/decoder/video/raw_video.hpp"

namespace v3c::conformance {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

std::string read_all(const fs::path& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  ok = static_cast<bool>(in);
  return s.str();
}

Status read_mesh(const fs::path& path, decoder::Mesh& mesh) {
  bool ok = false;
  const std::string bytes = read_all(path, ok);
  if (!ok) return Status(Error{"cannot read " + path.string(), path.string(), 0});
  return decoder::read_mesh_file(path.filename().string(),
                                 {reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()},
                                 mesh);
}

template <size_t N>
std::optional<double> largest_error(const std::vector<std::array<double, N>>& a,
                                    const std::vector<std::array<double, N>>& b) {
  if (a.size() != b.size()) return std::nullopt;
  double e = 0;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t k = 0; k < N; ++k) e = std::max(e, std::fabs(a[i][k] - b[i][k]));
  return e;
}

MeshDifference difference(const decoder::Mesh& m, const decoder::Mesh& r) {
  MeshDifference d;
  d.same_triangles = m.triangles == r.triangles;
  d.same_texcoord_triangles = m.texcoord_triangles == r.texcoord_triangles;
  d.vertices = m.positions.size();
  d.reference_vertices = r.positions.size();
  d.texcoords = m.texcoords.size();
  d.reference_texcoords = r.texcoords.size();
  d.max_position_error = largest_error(m.positions, r.positions);
  d.max_texcoord_error = largest_error(m.texcoords, r.texcoords);
  return d;
}

using MeshFiles = std::map<std::pair<uint32_t, uint64_t>, fs::path>;  // (atlas, frame) -> file

// What a decoder wrote, by kind, in one walk of its directory.
struct OutputFiles {
  std::vector<fs::path> logs, pngs, raw_videos;
  MeshFiles meshes;
};

void add_mesh(MeshFiles& files, const fs::path& path, const std::string& prefix = "") {
  const std::string name = path.filename().string();
  if (!decoder::is_mesh_file_name(name) || !name.starts_with(prefix)) return;
  // The reference decoder's base-mesh files are not the decoded meshes.
  if (name.find("basemesh") != std::string::npos) return;
  if (const auto frame = frame_of_file_name(name))
    files.emplace(std::pair{atlas_of_file_name(name), *frame}, path);
}

OutputFiles output_files(const fs::path& dir) {
  OutputFiles out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string name = it->path().filename().string();
    if (parse_log_file_name(name))
      out.logs.push_back(it->path());
    else if (name.ends_with(".png"))
      out.pngs.push_back(it->path());
    else if (name.ends_with(".yuv"))
      out.raw_videos.push_back(it->path());
    else
      add_mesh(out.meshes, it->path());
  }
  for (auto* list : {&out.logs, &out.pngs, &out.raw_videos}) std::sort(list->begin(), list->end());
  return out;
}

MeshFiles mesh_files(const fs::path& dir, const std::string& prefix) {
  MeshFiles files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec))
    if (it->is_regular_file(ec)) add_mesh(files, it->path(), prefix);
  return files;
}

// The '_'-separated tags of a file name's stem.
std::vector<std::string> tags_of(const std::string& stem) {
  std::vector<std::string> out;
  for (size_t at = 0; at <= stem.size();) {
    const size_t end = std::min(stem.find('_', at), stem.size());
    out.push_back(stem.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

// The picture log's component of a raw video file, from the tags of its name.
std::string picture_component(const std::string& stem) {
  std::string kind = "attribute";
  unsigned map = 0, attribute = 0;
  for (const std::string& tag : tags_of(stem)) {
    if (tag == "ovd") kind = "occupancy";
    if (tag == "gvd") kind = "geometry";
    if (tag == "avd") kind = "attribute";
    if (tag == "pvd") kind = "packedvideo";
    if (tag.starts_with("map") && all_digits(tag.substr(3)) && tag.size() < 12)
      map = static_cast<unsigned>(std::stoul(tag.substr(3)));
    if (tag.starts_with("attr") && all_digits(tag.substr(4)) && tag.size() < 13)
      attribute = static_cast<unsigned>(std::stoul(tag.substr(4)));
  }
  if (kind == "packedvideo") return "picture.packedvideo";
  if (kind == "attribute")
    return fmt::format("picture.attribute.map{}.attr{}.part0", map, attribute);
  return fmt::format("picture.{}.map{}", kind, map);
}

// The frame number of a raw video file of one picture: the last tag of its stem that is a
// number (the unit, atlas, map and attr tags are not).
std::optional<uint64_t> raw_video_frame(const std::string& stem) {
  std::optional<uint64_t> frame;
  for (const std::string& tag : tags_of(stem))
    if (all_digits(tag) && tag.size() < 10) frame = std::stoull(tag);
  return frame;
}

void raw_video_pictures(const fs::path& path, const fs::path& dir, DecoderOutput& out) {
  std::error_code ec;
  const std::string name = path.filename().string();
  const auto layout = video::raw_video_layout(name);
  if (!layout) return;  // not a raw video file v3c reads
  DecodedPicture base;
  base.atlas_id = atlas_of_file_name(name);
  base.component = picture_component(layout->stem);
  base.file = fs::relative(path, dir, ec).string();
  base.width = layout->width;
  base.height = layout->height;
  std::vector<video::RawPictureHashes> hashes;
  if (const Status st = video::raw_video_hashes(path.string(), *layout, hashes); !st.ok()) {
    base.error = st.error().message;
    out.pictures.push_back(std::move(base));
    return;
  }
  const std::optional<uint64_t> numbered =
      hashes.size() == 1 ? raw_video_frame(layout->stem) : std::nullopt;
  for (size_t k = 0; k < hashes.size(); ++k) {
    DecodedPicture p = base;
    p.frame = numbered.value_or(k);
    p.planes = std::move(hashes[k].planes);
    p.planes_as_words = std::move(hashes[k].planes_as_words);
    out.pictures.push_back(std::move(p));
  }
}

}  // namespace

void texture_hashes(const fs::path& png, DecodedTexture& out) {
  video::RgbImage image;
  if (const Status st = video::read_rgb(png.string(), image); !st.ok()) {
    out.error = st.error().message;
    return;
  }
  std::array<std::vector<uint8_t>, 3> planes;
  for (auto& p : planes) p.reserve(image.pixels.size() / 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) planes[i % 3].push_back(image.pixels[i]);
  out.width = image.width;
  out.height = image.height;
  for (size_t k = 0; k < 3; ++k) out.planes[k] = decoder::md5_hex(planes[k]);
}

std::optional<uint64_t> frame_of_file_name(std::string_view name) {
  const size_t dot = name.rfind('.');
  const std::string_view stem = name.substr(0, dot);
  size_t end = stem.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
  size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  if (begin == end || end - begin > 9) return std::nullopt;
  // "_atlas1" alone is not a frame number.
  if (begin >= 6 && stem.substr(begin - 6, 6) == "_atlas") return std::nullopt;
  return std::stoull(std::string(stem.substr(begin, end - begin)));
}

uint32_t atlas_of_file_name(std::string_view name) {
  const size_t at = name.find("_atlas");
  if (at == std::string_view::npos) return 0;
  uint32_t id = 0;
  for (size_t i = at + 6; i < name.size() && std::isdigit(static_cast<unsigned char>(name[i])); ++i)
    id = id * 10 + static_cast<uint32_t>(name[i] - '0');
  return id;
}

void collect_outputs(const fs::path& dir, const MeshRequest& request, DecoderOutput& out) {
  std::error_code ec;
  const OutputFiles files = output_files(dir);
  for (const fs::path& p : files.logs) {
    const auto name = parse_log_file_name(p.filename().string());
    bool ok = false;
    std::string text = read_all(p, ok);
    out.logs.push_back({name->atlas_id, name->kind, std::move(text)});
  }
  for (const fs::path& p : files.raw_videos) raw_video_pictures(p, dir, out);
  if (request.textures) {
    std::map<std::pair<uint32_t, uint64_t>, fs::path> pngs;
    for (const fs::path& p : files.pngs) {
      const std::string name = p.filename().string();
      if (const auto frame = frame_of_file_name(name))
        pngs.emplace(std::pair{atlas_of_file_name(name), *frame}, p);
    }
    for (const auto& [where, path] : pngs) {
      DecodedTexture t;
      t.atlas_id = where.first;
      t.frame = where.second;
      t.file = fs::relative(path, dir, ec).string();
      texture_hashes(path, t);
      out.textures.push_back(std::move(t));
    }
  }
  if (request.digits.empty() && !request.reference_meshes) return;
  const MeshFiles& decoded = files.meshes;
  const MeshFiles reference = request.reference_meshes
                                  ? mesh_files(*request.reference_meshes, request.reference_prefix)
                                  : MeshFiles{};
  for (const auto& [where, path] : decoded) {
    DecodedMesh m;
    m.atlas_id = where.first;
    m.frame = where.second;
    m.file = fs::relative(path, dir, ec).string();
    decoder::Mesh mesh;
    if (const Status st = read_mesh(path, mesh); !st.ok()) {
      m.error = st.error().message;
      out.meshes.push_back(std::move(m));
      continue;
    }
    for (int digits : request.digits) m.rounded[digits] = decoder::rounded_md5(mesh, digits);
    if (const auto r = reference.find(where); r != reference.end()) {
      decoder::Mesh expected;
      if (const Status st = read_mesh(r->second, expected); st.ok())
        m.difference = difference(mesh, expected);
      else
        m.error = "reference mesh " + r->second.filename().string() + ": " + st.error().message;
    }
    out.meshes.push_back(std::move(m));
  }
  for (const auto& [where, path] : reference)
    if (!decoded.count(where)) {
      DecodedMesh m;
      m.atlas_id = where.first;
      m.frame = where.second;
      m.error =
          "no decoded mesh of this frame (the reference has " + path.filename().string() + ")";
      out.meshes.push_back(std::move(m));
    }
}

std::string output_json(const DecoderOutput& o) {
  Json j;
  if (o.exit_code) j["exit_code"] = *o.exit_code;
  if (o.signal) j["signal"] = *o.signal;
  j["timed_out"] = o.timed_out;
  j["seconds"] = o.seconds;
  j["messages"] = o.messages;
  j["stream_sha256"] = o.stream_sha256;
  if (o.parse_errors) {
    j["parse_errors"] = *o.parse_errors;
    j["parse_error_codes"] = o.parse_error_codes;
    j["first_parse_error"] = o.first_parse_error;
  }
  j["rewrite"] = o.rewrite;
  j["hash_sei"] = Json::array();
  for (const HashSeiCheck& h : o.hash_sei)
    j["hash_sei"].push_back({{"atlas_id", h.atlas_id},
                             {"frame", h.frame},
                             {"unit", h.unit},
                             {"type", h.type},
                             {"signalled", h.signalled},
                             {"computed", h.computed},
                             {"not_computed", h.not_computed}});
  if (o.level)
    j["level"] = {{"level_idc", o.level->level_idc},
                  {"attribute_level_idc", o.level->attribute_level_idc},
                  {"vdmc", o.level->vdmc}};
  j["logs"] = Json::array();
  for (const DecodedLog& l : o.logs)
    j["logs"].push_back({{"atlas_id", l.atlas_id}, {"kind", l.kind}, {"text", l.text}});
  j["meshes"] = Json::array();
  for (const DecodedMesh& m : o.meshes) {
    Json e{{"atlas_id", m.atlas_id}, {"frame", m.frame}, {"file", m.file}, {"error", m.error}};
    for (const auto& [digits, hash] : m.rounded) e["rounded"][std::to_string(digits)] = hash;
    if (const auto& d = m.difference) {
      Json x{{"same_triangles", d->same_triangles},
             {"same_texcoord_triangles", d->same_texcoord_triangles},
             {"vertices", d->vertices},
             {"reference_vertices", d->reference_vertices},
             {"texcoords", d->texcoords},
             {"reference_texcoords", d->reference_texcoords}};
      if (d->max_position_error) x["max_position_error"] = *d->max_position_error;
      if (d->max_texcoord_error) x["max_texcoord_error"] = *d->max_texcoord_error;
      e["difference"] = std::move(x);
    }
    j["meshes"].push_back(std::move(e));
  }
  j["textures"] = Json::array();
  for (const DecodedTexture& t : o.textures)
    j["textures"].push_back({{"atlas_id", t.atlas_id},
                             {"frame", t.frame},
                             {"file", t.file},
                             {"width", t.width},
                             {"height", t.height},
                             {"planes", t.planes},
                             {"error", t.error}});
  j["pictures"] = Json::array();
  for (const DecodedPicture& p : o.pictures)
    j["pictures"].push_back({{"atlas_id", p.atlas_id},
                             {"frame", p.frame},
                             {"component", p.component},
                             {"file", p.file},
                             {"width", p.width},
                             {"height", p.height},
                             {"planes", p.planes},
                             {"planes_as_words", p.planes_as_words},
                             {"error", p.error}});
  j["vpcc"] = o.vpcc;
  j["not_supported"] = o.not_supported;
  return j.dump();
}

Status read_output_json(std::string_view text, DecoderOutput& o) {
  const Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return Status(Error{"the decoder's result is not readable", "", 0});
  try {
    if (j.contains("exit_code")) o.exit_code = j["exit_code"].get<int>();
    if (j.contains("signal")) o.signal = j["signal"].get<int>();
    o.timed_out = j.value("timed_out", false);
    o.seconds = j.value("seconds", 0.0);
    o.messages = j.value("messages", "");
    o.stream_sha256 = j.value("stream_sha256", "");
    if (j.contains("parse_errors")) {
      o.parse_errors = j["parse_errors"].get<uint64_t>();
      o.parse_error_codes = j.at("parse_error_codes").get<std::vector<std::string>>();
      o.first_parse_error = j.at("first_parse_error").get<std::string>();
    }
    o.rewrite = j.value("rewrite", "");
    if (j.contains("hash_sei"))
      for (const Json& h : j["hash_sei"])
        o.hash_sei.push_back({h.at("atlas_id").get<uint32_t>(), h.at("frame").get<uint64_t>(),
                              h.at("unit").get<std::string>(), h.at("type").get<std::string>(),
                              h.at("signalled").get<std::string>(),
                              h.at("computed").get<std::string>(),
                              h.at("not_computed").get<std::string>()});
    if (j.contains("level"))
      o.level = StreamLevel{j["level"].at("level_idc").get<uint32_t>(),
                            j["level"].at("attribute_level_idc").get<uint32_t>(),
                            j["level"].at("vdmc").get<bool>()};
    for (const Json& l : j.at("logs"))
      o.logs.push_back({l.at("atlas_id").get<uint32_t>(), l.at("kind").get<std::string>(),
                        l.at("text").get<std::string>()});
    for (const Json& e : j.at("meshes")) {
      DecodedMesh m;
      m.atlas_id = e.at("atlas_id").get<uint32_t>();
      m.file = e.at("file").get<std::string>();
      m.error = e.at("error").get<std::string>();
      m.frame = e.at("frame").get<uint64_t>();
      if (e.contains("rounded"))
        for (const auto& [digits, hash] : e["rounded"].items())
          m.rounded[std::stoi(digits)] = hash.get<std::string>();
      if (e.contains("difference")) {
        const Json& x = e["difference"];
        MeshDifference d;
        d.same_triangles = x.at("same_triangles").get<bool>();
        d.same_texcoord_triangles = x.at("same_texcoord_triangles").get<bool>();
        d.vertices = x.at("vertices").get<uint64_t>();
        d.reference_vertices = x.at("reference_vertices").get<uint64_t>();
        d.texcoords = x.at("texcoords").get<uint64_t>();
        d.reference_texcoords = x.at("reference_texcoords").get<uint64_t>();
        if (x.contains("max_position_error"))
          d.max_position_error = x["max_position_error"].get<double>();
        if (x.contains("max_texcoord_error"))
          d.max_texcoord_error = x["max_texcoord_error"].get<double>();
        m.difference = d;
      }
      o.meshes.push_back(std::move(m));
    }
    for (const Json& e : j.at("textures")) {
      DecodedTexture t;
      t.atlas_id = e.at("atlas_id").get<uint32_t>();
      t.frame = e.at("frame").get<uint64_t>();
      t.file = e.at("file").get<std::string>();
      t.width = e.at("width").get<uint32_t>();
      t.height = e.at("height").get<uint32_t>();
      t.planes = e.at("planes").get<std::array<std::string, 3>>();
      t.error = e.at("error").get<std::string>();
      o.textures.push_back(std::move(t));
    }
    if (j.contains("pictures"))
      for (const Json& e : j["pictures"]) {
        DecodedPicture p;
        p.atlas_id = e.at("atlas_id").get<uint32_t>();
        p.frame = e.at("frame").get<uint64_t>();
        p.component = e.at("component").get<std::string>();
        p.file = e.at("file").get<std::string>();
        p.width = e.at("width").get<uint32_t>();
        p.height = e.at("height").get<uint32_t>();
        p.planes = e.at("planes").get<std::vector<std::string>>();
        p.planes_as_words = e.at("planes_as_words").get<std::vector<std::string>>();
        p.error = e.at("error").get<std::string>();
        o.pictures.push_back(std::move(p));
      }
    o.vpcc = j.value("vpcc", false);
    o.not_supported = j.at("not_supported").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    return Status(Error{std::string("the decoder's result is not readable: ") + e.what(), "", 0});
  }
  return {};
}

}  // namespace v3c::conformance
