#include "decode_frames.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "args.hpp"
#include "conformance_logs.hpp"
#include "output.hpp"
#include "v3c/conformance/log_files.hpp"
#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/decoder/logs/conformance_logs.hpp"
#include "v3c/decoder/md5.hpp"
#include "v3c/decoder/mesh/mesh_files.hpp"
#include "v3c/decoder/reconstruction/frame_reconstruction.hpp"
#include "v3c/decoder/reconstruction/packed_video.hpp"
#include "v3c/decoder/video/video_decoder.hpp"
#include "v3c/parser/stream.hpp"
#include "work_queue.hpp"

namespace v3c::cli {
namespace {

namespace fs = std::filesystem;

// A texture's PNG file in bytes, or why it could not be made (the error names the file).
struct EncodedPng {
  Status status;
  std::vector<uint8_t> bytes;
};
// A frame's texture: with worker threads, encoded on one as soon as its picture is decoded,
// while the rest of the video decodes (`encoded`: broken, std::future_error, when the encoding
// failed, its error printed); on one thread, the picture, encoded when its frame is written.
struct Texture {
  std::shared_future<EncodedPng> encoded;
  std::shared_ptr<video::Picture> picture;
};

// Reconstruction for the mesh-frame logs and the mesh files: each frame reconstructed as it
// leaves frame assembly, from the geometry (or packed) and texture pictures of its atlas, kept
// until their frame takes them. The logs are written only when every frame reconstructs; mesh
// files up to the first frame that does not reconstruct.
struct MeshFrames {
  std::map<uint32_t, std::map<uint64_t, video::Picture>> geometry;  // atlas -> output index
  std::map<uint32_t, uint64_t> geometry_pictures;                   // per atlas, so far
  std::map<uint32_t, std::map<uint64_t, Texture>> textures;         // attribute 0, map 0
  std::map<uint32_t, uint64_t> texture_pictures;
  bool want_logs = false;  // the mesh-frame logs are wanted
  const FrameOutputs* outputs = nullptr;
  const InputFile* input = nullptr;
  WorkQueue* writers = nullptr;  // where the mesh files are written
  bool directory_made = false, io_failed = false;
  uint64_t files = 0;
  decoder::ReconstructionOptions options;  // max_bytes: --max-memory
  // The first tool a frame needs that is not reconstructed yet: nothing more is reconstructed
  // and the mesh-frame logs are not written.
  std::string why_not;
  // Frames that failed to reconstruct (a damaged stream): reported, the others still decoded
  // and logged.
  uint64_t failed = 0;

  void picture(const V3cUnitHeader& h, const video::Picture& p) {
    if (!why_not.empty()) return;  // nothing more is reconstructed
    const bool geometry_video =
        h.vuh_unit_type == V3C_GVD && h.vuh_map_index == 0 && !h.vuh_auxiliary_video_flag;
    if (!geometry_video && h.vuh_unit_type != V3C_PVD) return;  // packed: its displacements
    const uint64_t k = geometry_pictures[h.vuh_atlas_id]++;
    geometry[h.vuh_atlas_id][k] = video::owned_copy(p);
  }
  void texture(const V3cUnitHeader& h, const V3cParameterSet& vps, const video::Picture& p) {
    if (!outputs->meshes || !outputs->textures || !why_not.empty()) return;
    const bool packed = h.vuh_unit_type == V3C_PVD;
    if (!packed && (h.vuh_unit_type != V3C_AVD || h.vuh_attribute_index != 0 ||
                    h.vuh_map_index != 0 || h.vuh_auxiliary_video_flag))
      return;
    const uint32_t atlas = h.vuh_atlas_id;
    const uint64_t k = texture_pictures[atlas]++;
    if (k < outputs->first_frame || k > outputs->last_frame) return;
    auto picture = std::make_shared<video::Picture>();
    if (packed) {
      // Packed video: its texture, cut out as the model cuts it (docs/deviations.md).
      if (!decoder::packed_texture(p, vps, atlas, *picture).ok()) return;
    } else {
      *picture = video::owned_copy(p);
    }
    if (!writers->parallel()) {
      textures[atlas][k].picture = std::move(picture);
      return;
    }
    auto encoded = std::make_shared<std::promise<EncodedPng>>();
    textures[atlas][k].encoded = encoded->get_future().share();
    const std::string what =
        (*outputs->meshes /
         (frame_file_stem(outputs->name_pattern, outputs->stem, atlas, k) + ".png"))
            .string();
    writers->push([encoded, picture, level = outputs->png_level, what] {
      EncodedPng png;
      png.status = encode_texture_png(
          std::move(*picture), level,
          [&](std::span<const uint8_t> bytes) {
            png.bytes.assign(bytes.begin(), bytes.end());
            return true;
          },
          what);
      encoded->set_value(std::move(png));
      return true;  // a failure is its frame's, reported when the frame writes its texture
    });
  }
  // The frame's OBJ and MTL (or PLY) and PNG files, queued for the writers; false on an I/O
  // error (printed).
  bool write_frame(decoder::ReconstructedFrame&& r) {
    if (!directory_made && !make_output_directory(*outputs->meshes)) return false;
    directory_made = true;
    const std::string stem =
        frame_file_stem(outputs->name_pattern, outputs->stem, r.atlas_id, r.frame_index);
    auto& pictures = textures[r.atlas_id];
    const auto texture = pictures.find(r.frame_index);
    const bool textured = texture != pictures.end() && outputs->textures;
    const fs::path dir = *outputs->meshes;
    const fs::path png = dir / (stem + ".png");
    if (textured) {
      if (auto same = same_file_as_input(png, {input})) {
        print_error(*same);
        return false;
      }
    }
    auto mesh = std::make_shared<decoder::Mesh>(
        r.post_reconstructed ? std::move(*r.post_reconstructed) : std::move(r.mesh));
    const bool ply = outputs->ply;
    const int precision = outputs->precision;
    const InputFile* in = input;
    files += !ply && textured ? 2 : 1;  // the mesh file, and its MTL
    writers->push([=]() mutable {
      std::string bytes =
          ply ? decoder::ply_bytes(*mesh, {.texture_file = textured ? stem + ".png" : ""})
              : decoder::obj_text(*mesh, {.material_library = textured ? stem + ".mtl" : "",
                                          .precision = precision});
      mesh.reset();  // written out in bytes
      if (!write_whole_file(dir / (stem + (ply ? ".ply" : ".obj")), bytes, {in})) return false;
      if (ply) return true;
      // The model's material file, its texture the frame's attribute picture.
      return !textured ||
             write_whole_file(dir / (stem + ".mtl"),
                              fmt::format("newmtl material0000\nKa 1 1 1\nKd 1 1 1\nKs 1 1 1\n"
                                          "Tr 1\nillum 2\nNs 0.1\nmap_Kd {}.png\n\n",
                                          stem),
                              {in});
    });
    if (!textured) return !writers->failed();
    ++files;
    if (texture->second.picture) {
      writers->push([png, in, level = outputs->png_level, picture = texture->second.picture] {
        return write_texture_png(png, std::move(*picture), level, in);
      });
      pictures.erase(texture);
      return !writers->failed();
    }
    // Its encoding was queued before, so it runs (or has run) on another worker.
    writers->push([png, in, pending = texture->second.encoded] {
      try {
        const EncodedPng& encoded = pending.get();
        if (!encoded.status.ok()) {
          print_error(encoded.status.error().message);
          return false;
        }
        return write_whole_file(
            png, {reinterpret_cast<const char*>(encoded.bytes.data()), encoded.bytes.size()}, {in});
      } catch (const std::future_error&) {
        return false;  // the encoding's error is printed
      }
    });
    pictures.erase(texture);
    return !writers->failed();
  }
  void frame(const decoder::AssembledFrame& f, decoder::ConformanceLogCollector& logs) {
    if (!why_not.empty()) {
      geometry.clear();
      textures.clear();
      return;
    }
    auto& pictures = geometry[f.atlas_id];
    const auto it = pictures.find(f.output_index);
    if (f.output_index < outputs->first_frame || f.output_index > outputs->last_frame) {
      if (it != pictures.end()) pictures.erase(it);
      textures[f.atlas_id].erase(f.output_index);
      return;
    }
    decoder::ReconstructedFrame r;
    const Status st =
        decoder::reconstruct_frame(f, it == pictures.end() ? nullptr : &it->second, options, r);
    if (it != pictures.end()) pictures.erase(it);
    if (!st.ok()) {
      textures[f.atlas_id].erase(f.output_index);
      if (r.unsupported) {
        why_not = st.error().message;
      } else {
        ++failed;
        print_error(fmt::format("atlas {}: {}", f.atlas_id, st.error().message));
      }
      return;
    }
    const uint32_t slots = static_cast<uint32_t>(r.submeshes.size());
    if (want_logs) logs.add_mesh_frame(f.atlas_id, f.output_index, slots, r.mesh, r.output());
    if (outputs->meshes && !io_failed && !write_frame(std::move(r))) io_failed = true;
  }
};

std::string atlas_stem(const std::string& stem, uint32_t atlas) {
  return atlas == 0 ? stem : fmt::format("{}_atlas{}", stem, atlas);
}

// The base meshes of a frame, a file a decoded submesh; false on an I/O error (printed).
bool write_base_meshes(const decoder::AssembledFrame& frame, const FrameOutputs& outputs,
                       const InputFile& input, bool& directory_made, uint64_t& files) {
  if (!frame.base_mesh || !frame.base_mesh->decoded) return true;
  for (const decoder::DecodedSubmesh& s : frame.base_mesh->decoded->submeshes) {
    if (!s.mesh) continue;
    if (!directory_made && !make_output_directory(*outputs.base_meshes)) return false;
    directory_made = true;
    const fs::path path =
        *outputs.base_meshes /
        fmt::format("{}_basemesh_{:04}_submesh{}.{}", atlas_stem(outputs.stem, frame.atlas_id),
                    frame.output_index, s.submesh_id, outputs.ply ? "ply" : "obj");
    Output out;
    if (out.open(path.string(), true, {&input}) != kOk) return false;
    const std::string bytes =
        outputs.ply ? decoder::ply_bytes(*s.mesh) : decoder::obj_text(*s.mesh);
    if (std::fwrite(bytes.data(), 1, bytes.size(), out.file()) != bytes.size()) {
      print_error("cannot write " + path.string());
      return false;
    }
    if (!out.commit()) return false;
    ++files;
  }
  return true;
}

}  // namespace

int decode_frames(const InputFile& input, const FrameOutputs& outputs) {
  Stream stream(input.data(), ParseOptions{.depth = Depth::full, .limits = outputs.limits});
  Status fatal = stream.read_header();
  decoder::FrameAssembler::Options options;
  options.limits = outputs.limits;
  options.decode_base_mesh = true;
  options.decode_displacements = true;
  decoder::FrameAssembler assembler(options);
  decoder::ConformanceLogCollector logs;
  MeshFrames mesh_frames;
  mesh_frames.options.max_bytes = outputs.limits.max_memory;
  mesh_frames.options.lod = outputs.lod;
  mesh_frames.options.normalized_texcoords = outputs.dequantize_uv;
  const bool logging = outputs.conformance_logs || outputs.collected;
  mesh_frames.want_logs = logging;
  mesh_frames.outputs = &outputs;
  mesh_frames.input = &input;
  WorkQueue writers(outputs.meshes ? worker_threads(outputs.threads) : 0);
  mesh_frames.writers = &writers;
  const bool reconstruct = logging || outputs.meshes;
  bool vdmc = false;
  const bool progress = ::isatty(::fileno(stderr)) != 0;
  bool directory_made = false, io_failed = false, base_mesh_frames = false;
  uint64_t frames = 0, files = 0;
  auto take = [&] {
    while (auto f = assembler.pop()) {
      ++frames;
      base_mesh_frames = base_mesh_frames || f->base_mesh.has_value();
      if (logging) logs.add(*f);
      if (reconstruct && vdmc) mesh_frames.frame(*f, logs);
      if (outputs.base_meshes && !io_failed &&
          !write_base_meshes(*f, outputs, input, directory_made, files))
        io_failed = true;
      if (progress) fmt::print(stderr, "\rv3c: {} frames", frames);
    }
  };
  int code = kOk;
  const auto video_failed = [&](const Status& st, uint64_t unit_index, uint64_t unit_offset) {
    if (st.ok()) return;
    print_error(
        fmt::format("unit {} at byte {}: {} (the picture log has its pictures up to the failure)",
                    unit_index, unit_offset, st.error().message));
    code = kInvalid;
    if (outputs.not_supported && video::is_not_supported(st))
      outputs.not_supported->push_back(st.error().message);
  };
  // Logs only (no mesh files, whose writers take the other cores), a V-DMC stream's attribute
  // video, which only the picture log needs, decodes on a thread of its own while the frames
  // reconstruct: one such unit at a time, its pictures in a collector of its own until it ends.
  struct AttributeDecoding {
    decoder::ConformanceLogCollector logs;
    Status status;
    uint64_t unit_index = 0, unit_offset = 0;
    std::jthread thread;  // last: joined first on every way out
  };
  std::optional<AttributeDecoding> attribute;
  const auto finish_attribute = [&] {
    if (!attribute) return;
    attribute->thread.join();
    logs.add_pictures(std::move(attribute->logs));
    video_failed(attribute->status, attribute->unit_index, attribute->unit_offset);
    attribute.reset();
  };
  const bool attribute_thread = !outputs.meshes && worker_threads(outputs.threads) > 0;
  for (UnitRef unit; fatal.ok() && !io_failed && stream.next(unit, fatal);) {
    if (!unit->payload_status.ok()) {
      print_error(fmt::format("unit {} at byte {}: {}", stream.unit_index(), stream.unit_offset(),
                              unit->payload_status.describe()));
      code = kInvalid;
    }
    const V3cParameterSet* vps = stream.vps_of(unit->unit.header);
    vdmc = vdmc || (vps && vps->find_extension(VPS_EXT_VDMC));
    // The attribute video of a V-DMC stream is only for the picture log and the textures.
    const bool unneeded = vdmc && unit->unit.header.vuh_unit_type == V3C_AVD && !logging &&
                          !(outputs.meshes && outputs.textures);
    // The picture log (the V-DMC model's, or TMC2's of a V-PCC stream) and, of V-DMC streams,
    // the geometry and texture pictures of the reconstruction.
    if (vps && (vdmc ? reconstruct : logging) && is_video_unit(unit->unit.header.vuh_unit_type) &&
        unit->payload_status.ok() && !unneeded) {
      finish_attribute();
      if (vdmc && logging && attribute_thread && unit->unit.header.vuh_unit_type == V3C_AVD) {
        attribute.emplace();
        attribute->unit_index = stream.unit_index();
        attribute->unit_offset = stream.unit_offset();
        // The unit and its VPS as they are now: the stream goes on meanwhile.
        attribute->thread = std::jthread(
            [unit, vps = std::make_shared<V3cParameterSet>(*vps), a = &*attribute, &outputs] {
              try {
                a->status = video::decode_unit(
                    unit->unit,
                    [&](const video::Picture& p) {
                      a->logs.add_picture(unit->unit.header, *vps, p);
                      return true;
                    },
                    video::DecodeOptions{.limits = outputs.limits});
              } catch (const std::bad_alloc&) {
                a->status = Status(Error{"out of memory decoding the attribute video", "", 0});
              }
            });
        assembler.add(unit, vps);
        take();
        continue;
      }
      const Status st = video::decode_unit(
          unit->unit,
          [&](const video::Picture& p) {
            if (logging) logs.add_picture(unit->unit.header, *vps, p);
            if (vdmc) {
              mesh_frames.picture(unit->unit.header, p);
              mesh_frames.texture(unit->unit.header, *vps, p);
            }
            return true;
          },
          video::DecodeOptions{.limits = outputs.limits});
      video_failed(st, stream.unit_index(), stream.unit_offset());
    }
    assembler.add(unit, vps);
    take();
  }
  assembler.finish();
  take();
  finish_attribute();
  if (!writers.finish()) mesh_frames.io_failed = true;
  if (progress && frames) fmt::print(stderr, "\n");
  if (io_failed || mesh_frames.io_failed) return kIo;
  if (!fatal.ok()) {
    print_error(fatal.describe());
    code = kInvalid;
  }
  for (const decoder::FrameDiagnostic& d : assembler.diagnostics()) {
    if (d.kind == decoder::FrameDiagnostic::Kind::decoding) {
      print_error(d.message);
      code = kInvalid;
    } else {
      print_note(d.message);
    }
  }
  if (reconstruct && vdmc && mesh_frames.failed) code = kInvalid;
  if (reconstruct && vdmc && mesh_frames.failed && mesh_frames.why_not.empty())
    print_note(fmt::format("{} frame{} did not reconstruct: {} from the mesh files and logs",
                           mesh_frames.failed, mesh_frames.failed == 1 ? "" : "s",
                           mesh_frames.failed == 1 ? "it is missing" : "they are missing"));
  if (outputs.meshes) {
    if (!vdmc) {
      print_error("the stream is not a V-DMC stream: there are no meshes to reconstruct");
      code = kInvalid;
    } else if (!mesh_frames.why_not.empty()) {
      print_note("meshes are written up to the first frame that does not reconstruct: " +
                 mesh_frames.why_not);
    }
  }
  if (outputs.base_meshes && !base_mesh_frames) {
    print_error("the stream has no base-mesh sub-bitstream");
    code = kInvalid;
  }
  if (outputs.not_supported && !mesh_frames.why_not.empty())
    outputs.not_supported->push_back(mesh_frames.why_not);
  if (logging) {
    logs.add_stream_md5(decoder::md5_hex(input.data()));
    if (!vdmc && outputs.not_supported)
      outputs.not_supported->push_back(
          "not supported: V-PCC point-cloud reconstruction (TMC2's pcframe_log and "
          "rec_pcframe_log)");
    for (const std::string& why : logs.unsupported()) {
      print_note(why);
      if (outputs.not_supported) outputs.not_supported->push_back(why);
    }
    std::vector<decoder::ConformanceLog> all = logs.logs();
    if (vdmc && !mesh_frames.why_not.empty()) {
      std::erase_if(all, [](const auto& l) { return l.kind.ends_with("mframe_log"); });
      print_note("the mesh-frame logs are not written: " + mesh_frames.why_not);
    }
    if (all.empty()) {
      print_error("the stream has no atlas frame to log");
      return kInvalid;
    }
    if (outputs.collected) {
      *outputs.collected = std::move(all);
      return code;
    }
    if (!make_output_directory(*outputs.conformance_logs)) return kIo;
    for (const decoder::ConformanceLog& log : all)
      if (!write_log(*outputs.conformance_logs / conformance_log_name(outputs.stem, log), log.text,
                     input))
        return kIo;
  }
  if (!progress && !outputs.collected)
    fmt::print(stderr, "v3c: {} frames decoded{}{}\n", frames,
               outputs.base_meshes ? fmt::format(", {} base-mesh files written", files) : "",
               outputs.meshes
                   ? fmt::format(", {} mesh and texture files written", mesh_frames.files)
                   : "");
  return code;
}

std::string frame_file_stem(const std::string& pattern, const std::string& stem, uint32_t atlas,
                            uint64_t frame) {
  if (pattern.empty())
    return fmt::format("{}_{:04}_dec", atlas == 0 ? stem : fmt::format("{}_atlas{}", stem, atlas),
                       frame);
  std::string out;
  for (size_t i = 0; i < pattern.size();) {
    const size_t close = pattern[i] == '{' ? pattern.find('}', i) : std::string::npos;
    const std::string field =
        close == std::string::npos ? "" : pattern.substr(i + 1, close - i - 1);
    if (field == "stem") {
      out += stem;
    } else if (field == "atlas") {
      out += std::to_string(atlas);
    } else if (field == "frame") {
      out += std::to_string(frame);
    } else if (field.starts_with("frame:") && field.size() > 6 &&
               field.find_first_not_of("0123456789", 6) == std::string::npos && field.size() <= 8) {
      out += fmt::format("{:0{}}", frame, std::stoi(field.substr(6)));
    } else {
      out += pattern[i++];
      continue;
    }
    i = close + 1;
  }
  // Another atlas's files may not take this atlas's names.
  if (atlas != 0 && pattern.find("{atlas}") == std::string::npos)
    out += fmt::format("_atlas{}", atlas);
  return out;
}

std::string name_pattern_error(const std::string& pattern) {
  if (pattern.find("{frame}") == std::string::npos && pattern.find("{frame:") == std::string::npos)
    return "--name needs {frame} (or {frame:N}), else every frame writes the same file";
  if (pattern.find('/') != std::string::npos || pattern == "." || pattern == "..")
    return "--name is a file name in the output directory, not a path";
  if (frame_file_stem(pattern, "x", 0, 0) == frame_file_stem(pattern, "x", 0, 1))
    return "--name's {frame:N} takes a digit count of 1 to 99";
  return "";
}

std::string conformance_log_name(const std::string& stem, const decoder::ConformanceLog& log) {
  return conformance::log_file_name({stem, log.atlas_id, log.kind, log.whole_stream, log.tmc2});
}

}  // namespace v3c::cli
