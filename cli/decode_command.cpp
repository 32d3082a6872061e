// v3c decode --video: the video sub-bitstreams decoded to raw YUV (and attribute video to PNG),
// with the per-picture plane hashes; --base-mesh and --conformance-log: frame assembly and the
// mesh decoders (decode_frames.cpp).
#include <fmt/format.h>

#include <unistd.h>
#include <charconv>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "command_line.hpp"
#include "commands.hpp"
#include "decode_frames.hpp"
#include "limit_options.hpp"
#include "output.hpp"
#include "v3c/decoder/reconstruction/packed_video.hpp"
#include "v3c/decoder/video/access_unit.hpp"
#include "v3c/decoder/video/picture_hash.hpp"
#include "v3c/decoder/video/png_writer.hpp"
#include "v3c/decoder/video/video_decoder.hpp"
#include "v3c/decoder/video/yuv_to_rgb.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "work_queue.hpp"

namespace v3c::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDecodeHelp =
    R"(Usage: v3c decode FILE -o DIR [--conformance-log DIR] [options]
       v3c decode FILE --video|--base-mesh -o DIR [options]
       v3c decode FILE --conformance-log DIR [options]

Without --video or --base-mesh, decode reconstructs a V-DMC stream: each frame's mesh (base
mesh, subdivision, displacements from video or arithmetic-coded, inverse lifting, its submeshes
appended, zippered where an SEI message says so) and its texture, as the V-DMC reference
decoder writes them: DIR/<stem>_<frame>_dec.obj, .mtl and .png (<stem> the input's name without
its extension, <frame> the frame's index in output order, 4 digits; --name PATTERN names them
otherwise). The OBJ files print positions, texture coordinates (scaled to the
texture-coordinate bit depth, as the model's conformance configuration) and normals as the
model does, so that they equal its files byte for byte. --format ply writes
DIR/<stem>_<frame>_dec.ply and .png instead: binary PLY with the exact doubles (positions and
normals, per-corner and indexed texture coordinates; docs/hashes.md). A stream needing a tool
not reconstructed yet is reconstructed up to the first frame that needs it; a frame that fails
to reconstruct (a damaged stream) is an error naming it, and the other frames are still written
and logged (exit 3).

--video decodes every video sub-bitstream (occupancy, geometry, attribute, packed video) of a
V3C sample stream with libavcodec. Each unit gives DIR/unit<U>_<type>_..._<W>x<H>_<format>.yuv,
its pictures in output order; attribute video also gives one PNG a picture (BT.709 YUV to RGB
as the V-DMC test model converts its texture). U is the index of the unit in the file, as in
v3c parse. A packed video is also unpacked into its components as its packing information
says (each region at its unpack position, by its signalled type, map and attribute):
DIR/unit<U>_pvd_atlas<A>_<type>[_attr<a>]_map<m>_<W>x<H>_<format>.yuv, attribute components
with their PNGs.

--base-mesh decodes the base-mesh sub-bitstreams (MPEG Edgebreaker, Draco, SKIP and
motion-coded submeshes) and writes each frame's submeshes as they leave the decoder:
DIR/<stem>_basemesh_<frame>_submesh<id>.obj, <stem> the input's name without its extension,
<frame> the frame's index in output order (4 digits), <id> its smh_id; --format ply writes
binary PLY with the exact doubles instead. The meshes are the decoder's before the conversion
to the VPS bit depth: positions at the BMSPS geometry bit depth, texture coordinates in [0, 1].
Each submesh that cannot be decoded is reported and the others are still written.

--conformance-log DIR runs the atlas decoding process, the base-mesh and displacement decoders
and, for V-DMC streams, the video decoder and the reconstruction of each frame, and writes what
the V-DMC reference decoder logs of them, under its names, byte for byte its files (compare
them with cmp): DIR/<stem>_GOF_0_conformance_dec_atlas_log.txt, ..._tile_log.txt,
..._basemesh_log.txt, ..._ac_displacement_log.txt, ..._hls_md5.txt, ..._dscr_bitstr.txt,
..._picture_log.txt, ..._mframe_log.txt and ..._rec_mframe_log.txt (for atlas j > 0,
<stem>_atlas<j>_GOF_0_...), and DIR/<stem>_conformance_dec_bitstream_md5.txt. The mesh-frame
logs are written when every frame reconstructs (a note says which tool a stream needs that is
not reconstructed yet: zippering by cracks, texture coordinates by connected components).
It goes with --base-mesh in the same pass.

Options:
  --video                    decode the video sub-bitstreams
  --base-mesh                decode the base-mesh sub-bitstreams to a mesh file a submesh
  --format obj|ply           the mesh files (default obj)
  --conformance-log DIR      write the reference decoder's conformance logs into DIR
  --lod K                    reconstruct at level of detail K: K subdivision iterations (at
                             most the signalled count; 0: the base mesh's vertices, displaced)
                             and the displacements of those levels, inverse lifting over them
                             only, as the reference decoder's --decTargetLoD=K
  -o, --output DIR           the directory to write to (the meshes, or the files of --video or
                             --base-mesh; created when the first file is written)
  --hashes FILE              write the MD5 of each plane of each picture as JSON:
                             {"pictures": [{"unit": U, "index": N, "planes": [Y, U, V]},
                             ...]}
  --frames N                 --video: decode only the first N pictures of each video unit;
                             -o DIR: reconstruct only the first N frames (their files and
                             mesh-frame log entries; the other logs stay whole)
  --frames A-B               -o DIR: reconstruct only frames A to B (output order, inclusive)
  --name PATTERN             -o DIR: the name of each frame's files, without extension:
                             {stem} (the input's name without extension), {frame} (its
                             index in output order; {frame:N} zero-padded to N digits),
                             {atlas} (the atlas id; without it, atlas j > 0 adds _atlas<j>);
                             default {stem}_{frame:4}_dec, the reference decoder's names
  --precision N              significant digits of the OBJ values (default 6, as the model)
  --dequantize-uv            texture coordinates in [0, 1] instead of the texture-coordinate
                             bit depth's range (the model's dequantizeUV 1)
  --no-png                   do not write PNG files; -o DIR: nor the MTL files that name
                             them, and the attribute video is not decoded
  --png-level N              zlib compression of the PNG files, 0 (none) to 9 (smallest;
                             slowest); default 1, the fastest that compresses
  --threads N                threads writing the files (textures, meshes) while decoding goes
                             on, each texture compressed as soon as it is decoded (logs only:
                             the attribute video decoded on a thread of its own while the
                             frames reconstruct); default 0, one per core; 1: everything on
                             one thread. The files and logs are the same whatever N
)" V3C_LIMIT_OPTIONS_HELP R"(  -h, --help                 this help

Exit codes: 0 ok, 1 usage, 2 input/output error, 3 a unit, frame or submesh failed to decode
or exceeded a limit (the others are still decoded).
)";

const char* type_name(uint8_t t) {
  switch (t) {
    case V3C_OVD:
      return "ovd";
    case V3C_GVD:
      return "gvd";
    case V3C_AVD:
      return "avd";
    default:
      return "pvd";
  }
}

// `with_map`: the unit's vuh_map_index too (the PNGs name each picture's own map instead).
std::string unit_stem(uint64_t index, const V3cUnitHeader& h, bool with_map = true) {
  std::string s =
      fmt::format("unit{:03}_{}_atlas{}", index, type_name(h.vuh_unit_type), h.vuh_atlas_id);
  if (h.vuh_unit_type == V3C_AVD) s += fmt::format("_attr{}", h.vuh_attribute_index);
  if (with_map && (h.vuh_unit_type == V3C_AVD || h.vuh_unit_type == V3C_GVD))
    s += fmt::format("_map{}", h.vuh_map_index);
  return s;
}

// The output directory, made when the first file goes into it: an input that yields nothing
// leaves no directory behind.
struct OutputDir {
  fs::path path;
  bool made = false;

  bool ensure() {
    if (made) return true;
    std::error_code ec;
    fs::create_directories(path, ec);
    made = !ec && fs::is_directory(path);
    return made;
  }
};

struct UnitWriter {
  OutputDir* dir = nullptr;
  const InputFile* input = nullptr;
  std::string stem;
  WorkQueue* png = nullptr;  // attribute video: one PNG a picture, written there
  int png_level = video::kPngFastest;
  // Maps whose pictures alternate in this video sub-bitstream (vps_map_count_minus1 + 1 where
  // the maps are not streams of their own): picture k is frame k / maps of map k % maps.
  unsigned interleaved_maps = 1;
  std::string png_stem;   // the stem without its map
  unsigned map_base = 0;  // vuh_map_index
  bool progress = false;
  uint64_t unit_index = 0;
  uint64_t pictures = 0, pngs = 0;
  nlohmann::ordered_json* hashes = nullptr;
  Output yuv;
  bool yuv_open = false;
  Status error;
  // Packed video: its components, unpacked as its packing information says, each written as a
  // unit of its own (<stem>_<component>_..., attribute ones with their PNGs).
  const PackingInformation* packing = nullptr;
  WorkQueue* component_png = nullptr;
  std::map<std::string, std::unique_ptr<UnitWriter>> components;
  Status unpack_error;  // why the components are not unpacked (reported once)

  bool picture(const video::Picture& p) {
    if (!yuv_open) {
      if (!dir->ensure()) return io_error("cannot create the directory " + dir->path.string());
      const fs::path path = dir->path / fmt::format("{}_{}x{}_{}.yuv", stem, p.width(), p.height(),
                                                    video::raw_format_name(p));
      if (yuv.open(path.string(), true, {input}) != kOk)
        return io_error("cannot write " + path.string());
      yuv_open = true;
    }
    for (const video::Plane& plane : p.planes) {
      for (uint32_t y = 0; y < plane.height; ++y)
        if (std::fwrite(plane.row(y), 1, plane.row_bytes(), yuv.file()) != plane.row_bytes())
          return io_error("cannot write " + yuv.name());
    }
    if (hashes) {
      (*hashes)["pictures"].push_back(nlohmann::ordered_json{
          {"unit", unit_index}, {"index", p.index}, {"planes", video::picture_md5s(p)}});
    }
    if (png) {
      if (error = video::yuv_to_rgb_supported(p.chroma_format); !error.ok()) return false;
      const fs::path path = dir->path / fmt::format("{}_map{}_{:04}.png", png_stem,
                                                    map_base + p.index % interleaved_maps,
                                                    p.index / interleaved_maps);
      if (auto same = same_file_as_input(path, {input})) return io_error(*same);
      png->push([path, picture = video::owned_copy(p), level = png_level, in = input]() mutable {
        return write_texture_png(path, std::move(picture), level, in);
      });
      ++pngs;
    }
    ++pictures;
    if (progress) fmt::print(stderr, "\rv3c: unit {}: {} pictures", unit_index, p.index + 1);
    return !packing || !unpack_error.ok() || unpack(p);
  }

  bool unpack(const video::Picture& p) {
    std::vector<decoder::UnpackedComponent> parts;
    unpack_error = decoder::unpack_regions(p, *packing, parts);
    for (const decoder::UnpackedComponent& c : parts) {
      std::unique_ptr<UnitWriter>& w = components[c.name()];
      if (!w) {
        w = std::make_unique<UnitWriter>();
        w->dir = dir;
        w->input = input;
        w->stem = stem + "_" + c.name();
        w->png = c.unit_type == V3C_AVD ? component_png : nullptr;
        w->png_level = png_level;
        w->png_stem = w->stem.substr(0, w->stem.rfind("_map"));
        w->map_base = c.map_index;
        w->unit_index = unit_index;
      }
      if (!w->picture(c.picture)) {
        error = w->error;
        return false;
      }
    }
    return true;
  }

  bool io_error(const std::string& message) {
    error = Status(Error{message, {}, 0});
    return false;
  }

  // Keeps the pictures decoded (a unit that fails part way keeps those before the failure),
  // unless writing them failed.
  bool finish() {
    for (auto& [name, w] : components)
      if (!w->finish()) return false;
    if (!yuv_open) return true;
    if (!error.ok()) {
      yuv.discard();
      return true;
    }
    return yuv.commit();
  }
};

}  // namespace

int decode_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line = read_command_line(
      argv,
      {.name = "decode",
       .help = kDecodeHelp,
       .with_value =
           with_limit_options({"--output", "--hashes", "--frames", "--png-level", "--format",
                               "--conformance-log", "--lod", "--precision", "--name", "--threads"}),
       .switches = {"--video", "--base-mesh", "--no-png", "--dequantize-uv"},
       .inputs = 1,
       .required = {},
       .usage = "one input file and -o DIR or --conformance-log DIR"},
      exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  const bool video = args.has("--video"), base_mesh = args.has("--base-mesh");
  // Without --video or --base-mesh, -o DIR is for the reconstructed meshes.
  const bool meshes = !video && !base_mesh && args.has("--output");
  if (!video && !base_mesh && !meshes && !args.has("--conformance-log")) {
    print_error("decode needs -o DIR (the meshes), --video, --base-mesh or --conformance-log DIR");
    return kUsage;
  }
  if ((video || base_mesh) && !args.has("--output")) {
    print_error(std::string(video ? "--video" : "--base-mesh") + " needs -o DIR");
    return kUsage;
  }
  const auto format = format_option(args, {"obj", "ply"});
  if (!format) return kUsage;
  if (const auto name = args.value("--name")) {
    std::string error = meshes ? name_pattern_error(*name) : "--name names the files of -o DIR";
    if (!error.empty()) {
      print_error(error);
      return kUsage;
    }
  }
  if (args.has("--format") && !base_mesh && !meshes) {
    print_error("--format chooses the mesh files of -o DIR or --base-mesh");
    return kUsage;
  }
  video::DecodeOptions options;
  // --frames N, or A-B for the reconstruction.
  std::optional<uint64_t> frames;
  uint64_t first_frame = 0, last_frame = UINT64_MAX;
  if (const auto range = args.value("--frames"); range && range->find('-') != std::string::npos) {
    const size_t dash = range->find('-');
    uint64_t a = 0, b = 0;
    const auto [pa, ea] = std::from_chars(range->data(), range->data() + dash, a);
    const auto [pb, eb] =
        std::from_chars(range->data() + dash + 1, range->data() + range->size(), b);
    if (ea != std::errc{} || eb != std::errc{} || pa != range->data() + dash ||
        pb != range->data() + range->size() || a > b || video) {
      print_error("--frames takes N, or A-B (A <= B) for -o DIR, not " + *range);
      return kUsage;
    }
    first_frame = a;
    last_frame = b;
  } else {
    if (!number_option(args, "--frames", 1, UINT64_MAX, frames)) return kUsage;
    if (frames) last_frame = *frames - 1;
  }
  options.max_pictures = video ? frames.value_or(0) : 0;
  std::optional<uint64_t> precision;
  if (!number_option(args, "--precision", 1, 17, precision)) return kUsage;
  if ((precision || args.has("--dequantize-uv")) && !meshes) {
    print_error("--precision and --dequantize-uv choose the meshes of -o DIR");
    return kUsage;
  }
  if (!read_limits(args, options.limits)) return kUsage;
  std::optional<uint64_t> lod;
  if (!number_option(args, "--lod", 0, 7, lod)) return kUsage;
  if (lod && !meshes && !args.has("--conformance-log")) {
    print_error("--lod chooses the level of detail of -o DIR or --conformance-log DIR");
    return kUsage;
  }
  std::optional<uint64_t> png_level = video::kPngFastest;
  if (!number_option(args, "--png-level", 0, 9, png_level)) return kUsage;
  std::optional<uint64_t> thread_count = 0;
  if (!number_option(args, "--threads", 0, 256, thread_count)) return kUsage;
  const auto threads = static_cast<unsigned>(*thread_count);

  InputFile input;
  if (!open_input(args.positional()[0], input)) return kIo;
  for (const char* name : {"--output", "--conformance-log"}) {
    const auto path = args.value(name);
    if (std::error_code ec; path && fs::exists(*path, ec) && !fs::is_directory(*path, ec)) {
      print_error(*path + " exists and is not a directory");
      return kIo;
    }
  }
  int frames_code = kOk;
  if (base_mesh || meshes || args.has("--conformance-log")) {
    FrameOutputs outputs;
    if (auto dir = args.value("--conformance-log")) outputs.conformance_logs = *dir;
    if (base_mesh) outputs.base_meshes = *args.value("--output");
    if (meshes) outputs.meshes = *args.value("--output");
    outputs.ply = *format == "ply";
    if (lod) outputs.lod = static_cast<uint32_t>(*lod);
    outputs.dequantize_uv = args.has("--dequantize-uv");
    outputs.precision = static_cast<int>(precision.value_or(6));
    outputs.first_frame = first_frame;
    outputs.last_frame = last_frame;
    outputs.stem = fs::path(args.positional()[0]).stem().string();
    outputs.name_pattern = args.value("--name").value_or("");
    outputs.limits = options.limits;
    outputs.textures = !args.has("--no-png");
    outputs.png_level = static_cast<int>(*png_level);
    outputs.threads = threads;
    frames_code = decode_frames(input, outputs);
    if (frames_code == kIo) return frames_code;
  }
  if (!video) return frames_code;
  OutputDir dir{*args.value("--output")};
  if (auto path = args.value("--hashes")) {
    if (auto same = same_file_as_input(*path, {&input})) {
      print_error(*same);
      return kUsage;
    }
  }
  nlohmann::ordered_json hashes = {{"pictures", nlohmann::ordered_json::array()}};
  const bool progress = ::isatty(::fileno(stderr)) != 0;
  const auto start = std::chrono::steady_clock::now();
  uint64_t video_units = 0, pictures = 0, png_files = 0, unpacked = 0;
  std::optional<WorkQueue> pngs;  // its threads only when PNGs are written
  if (!args.has("--no-png")) pngs.emplace(worker_threads(threads));

  StreamParser parser(
      input.data(),
      ParseOptions{.depth = Depth::nal, .limits = options.limits, .salvage_cut_unit = true});
  Status fatal = parser.read_header();
  SampleStreamV3cUnit unit;
  int code = kOk;
  size_t failed = 0;
  while (fatal.ok() && parser.next(unit, fatal)) {
    // A video unit the end of the file cuts: its whole access units but the last are decoded
    // (the last may miss slices: nothing tells it whole).
    const bool cut = !fatal.ok() && unit.cut_by_end_of_file;
    if (!fatal.ok() && !cut) break;
    const V3cUnitHeader& h = unit.unit.header;
    if (!is_video_unit(h.vuh_unit_type)) continue;
    const uint64_t index = parser.unit_index();
    const std::string where = fmt::format("unit {} at byte {}", index, parser.unit_offset());
    if (cut) {
      auto& nals = unit.unit.video.nal_units;
      const size_t whole = nals.size();
      nals.resize(video::last_access_unit_start(unit.unit.video));
      print_error(cut_unit(where, unit) +
                  fmt::format(": the access units of its first {} NAL units are decoded, the "
                              "last access unit and what follows it are lost",
                              nals.size()) +
                  (whole > nals.size()
                       ? fmt::format(" (and {} whole NAL unit{} with it)", whole - nals.size(),
                                     whole - nals.size() == 1 ? "" : "s")
                       : ""));
      fatal = {};  // reported
      ++failed;
      if (nals.empty()) break;
    } else if (!unit.payload_status.ok()) {
      print_error(where + ": " + unit.payload_status.describe());
      ++failed;
      continue;
    }
    UnitWriter writer;
    writer.dir = &dir;
    writer.input = &input;
    writer.stem = unit_stem(index, h);
    writer.png = h.vuh_unit_type == V3C_AVD && pngs ? &*pngs : nullptr;
    writer.component_png = pngs ? &*pngs : nullptr;
    writer.png_level = static_cast<int>(*png_level);
    writer.png_stem = unit_stem(index, h, false);
    writer.map_base = h.vuh_map_index;
    if (const V3cParameterSet* vps = parser.vps_store().get(h.vuh_v3c_parameter_set_id)) {
      const VpsAtlas* atlas = vps->find_atlas(h.vuh_atlas_id);
      if (atlas && !atlas->vps_multiple_map_streams_present_flag)
        writer.interleaved_maps = atlas->vps_map_count_minus1 + 1u;
      if (h.vuh_unit_type == V3C_PVD) writer.packing = decoder::packed_video(*vps, h.vuh_atlas_id);
    }
    writer.progress = progress;
    writer.unit_index = index;
    writer.hashes = args.has("--hashes") ? &hashes : nullptr;
    Status st = video::decode_unit(
        unit.unit, [&](const video::Picture& p) { return writer.picture(p); }, options);
    ++video_units;
    pictures += writer.pictures;
    png_files += writer.pngs;
    for (const auto& [name, component] : writer.components) {
      unpacked += component->pictures;
      png_files += component->pngs;
    }
    if (progress) fmt::print(stderr, "\n");
    if (!writer.finish()) writer.error = Status(Error{"cannot write " + writer.yuv.name(), {}, 0});
    if (!writer.error.ok()) {
      print_error(where + ": " + writer.error.error().message);
      code = kIo;
    } else if (!st.ok()) {
      print_error(where + ": " + st.error().message);
      ++failed;
    }
    if (!writer.unpack_error.ok())
      print_note(where +
                 ": its components are not unpacked: " + writer.unpack_error.error().message);
    input.release_before(parser.position());
  }
  if (!fatal.ok()) {
    print_error(fatal);
    ++failed;
  }
  if (pngs && !pngs->finish()) code = kIo;
  if (auto path = args.value("--hashes")) {
    Output out;
    if (const int e = out.open(path, false, {&input}); e != kOk) return e;
    fmt::print(out.file(), "{}\n", hashes.dump(2));
    if (!out.commit()) return kIo;
  }
  // One line of summary where no progress was shown (standard error is not a terminal).
  if (!progress)
    fmt::print(stderr,
               "v3c: decoded {} pictures of {} video units{} ({} PNG files) in {:.2f} s{}\n",
               pictures, video_units,
               unpacked ? fmt::format(", {} unpacked component pictures", unpacked) : "", png_files,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
               failed ? fmt::format(", {} failed", failed) : "");
  if (code != kOk) return code;
  return failed > 0 ? kInvalid : frames_code;
}

}  // namespace v3c::cli
