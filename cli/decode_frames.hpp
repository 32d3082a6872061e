// v3c decode --conformance-log and --base-mesh: the stream through frame assembly and the
// decoders, in one pass; each frame's base meshes written as it leaves, the reference decoder's
// conformance logs at the end (docs/hashes.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "v3c/decoder/logs/conformance_logs.hpp"
#include "v3c/decoder/video/png_writer.hpp"
#include "v3c/parser/input_file.hpp"
#include "v3c/syntax/limits.hpp"

namespace v3c::cli {

struct FrameOutputs {
  // DIR/<stem>_GOF_0_conformance_dec_<kind>.txt for atlas 0, <stem>_atlas<j>_GOF_0_... for atlas
  // j: the atlas, tile, base-mesh and, of V-DMC streams, picture and mesh-frame logs.
  std::optional<std::filesystem::path> conformance_logs;
  // DIR/<stem>_basemesh_<frame>_submesh<smh_id>.obj (or .ply), <frame> the frame's output index
  // in 4 digits (<stem>_atlas<j>_basemesh_... for atlas j).
  std::optional<std::filesystem::path> base_meshes;
  // DIR/<stem>_<frame>_dec.obj, .mtl and .png: each frame's reconstructed mesh and its texture,
  // named and written as the reference decoder writes them (<stem>_atlas<j>_... for atlas j);
  // with `ply`, .ply and .png.
  std::optional<std::filesystem::path> meshes;
  bool ply = false;             // PLY mesh files (of meshes and base_meshes)
  std::optional<uint32_t> lod;  // the level of detail reconstructed (default: the signalled)
  bool dequantize_uv = false;   // texture coordinates left in [0, 1] (the model's dequantizeUV)
  int precision = 6;            // of the OBJ values
  // The frames reconstructed, in output order (first, last), inclusive: their mesh files and
  // mesh-frame log entries.
  uint64_t first_frame = 0, last_frame = UINT64_MAX;
  std::string stem;  // the input's name without its extension
  // The name of a frame's mesh files without extension (frame_file_stem); empty: the reference
  // decoder's, <stem>_<frame>_dec.
  std::string name_pattern;
  Limits limits;
  // The logs collected here instead of written (v3c conform); no summary line is printed.
  std::vector<decoder::ConformanceLog>* collected = nullptr;
  bool textures = true;                // the PNG of each mesh file
  int png_level = video::kPngFastest;  // their zlib compression level
  unsigned threads = 0;                // writing the mesh files: worker_threads(threads)
  // Where set, what could not be decoded because this decoder lacks a tool (an HEVC tool of
  // libavcodec, a reconstruction tool), a line each.
  std::vector<std::string>* not_supported = nullptr;
};

// A frame's file name without extension from a --name pattern: {stem} the input's name without
// its extension, {frame} the frame's output index ({frame:N}: zero-padded to N digits), {atlas}
// the atlas id ("_atlas<j>" is appended for atlas j > 0 when the pattern has no {atlas});
// empty `pattern`: the reference decoder's "{stem}_{frame:4}_dec" ("_atlas<j>" after the stem).
std::string frame_file_stem(const std::string& pattern, const std::string& stem, uint32_t atlas,
                            uint64_t frame);
// Why a --name pattern cannot be used ("" when it can): it must hold {frame}, and name a file in
// the output directory.
std::string name_pattern_error(const std::string& pattern);

// The file name the reference decoder gives a log.
std::string conformance_log_name(const std::string& stem, const decoder::ConformanceLog& log);

// An exit code: kOk, kIo, or kInvalid when a unit, an atlas frame or a submesh could not be
// decoded (the error printed; everything else is still decoded and written).
int decode_frames(const InputFile& input, const FrameOutputs& outputs);

}  // namespace v3c::cli
