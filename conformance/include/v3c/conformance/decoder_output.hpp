// What a decoder under test gave for one stream: how it ended, what it said, its conformance logs,
// and its decoded meshes with their hashes (and their differences from reference meshes).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "v3c/syntax/status.hpp"

namespace v3c::conformance {

struct DecodedLog {
  uint32_t atlas_id = 0;
  std::string kind;  // "rec_mframe_log", ...
  std::string text;
};

// A decoded mesh against the reference mesh of its frame.
struct MeshDifference {
  bool same_triangles = false;           // the same triangles, vertex by vertex
  bool same_texcoord_triangles = false;  // and the same texture-coordinate triangles
  uint64_t vertices = 0, reference_vertices = 0;
  uint64_t texcoords = 0, reference_texcoords = 0;
  // The largest difference of one coordinate, over vertices paired by index; none when the
  // counts differ.
  std::optional<double> max_position_error, max_texcoord_error;
};

struct DecodedMesh {
  uint32_t atlas_id = 0;
  uint64_t frame = 0;
  std::string file;  // its name in the output directory; empty: a reference frame it did not give
  std::map<int, std::string> rounded;  // digits -> rounded hash (docs/hashes.md)
  std::optional<MeshDifference> difference;
  std::string error;  // the file cannot be read as a mesh, or is missing
};

// What the stream's first VPS signals (read by the runner, not the decoder).
struct StreamLevel {
  uint32_t level_idc = 0;            // ptl_level_idc: 30 times the level (1.0, 2.0, 2.1, 2.2)
  uint32_t attribute_level_idc = 0;  // ptl_attribute_level_idc (1.0, 2.0, 3.0)
  bool vdmc = false;                 // a V-DMC toolset
};

// A decoded texture (a PNG file): the MD5 of each of its R, G and B planes (docs/hashes.md).
struct DecodedTexture {
  uint32_t atlas_id = 0;
  uint64_t frame = 0;
  std::string file;
  uint32_t width = 0, height = 0;
  std::array<std::string, 3> planes;
  std::string error;  // the file cannot be read as an image
};

// A picture of a raw video file (.yuv, named as video::raw_video_layout reads) a decoder wrote:
// the MD5 of each plane as the picture logs hash them (docs/hashes.md). The file's name says
// which video: "_gvd"/"_avd"/"_ovd"/"_pvd" with "_map<m>" and "_attr<a>" (as `v3c decode --video`
// writes them), none for a texture (attribute 0); its frame is the number the name ends with,
// else the picture's place in the file (output order).
struct DecodedPicture {
  uint32_t atlas_id = 0;
  uint64_t frame = 0;
  std::string component;  // the picture log's: "picture.attribute.map0.attr0.part0", ...
  std::string file;
  uint32_t width = 0, height = 0;
  std::vector<std::string> planes;
  // 8-bit samples hashed as 16-bit words, as TMC2 hashes geometry and attribute pictures.
  std::vector<std::string> planes_as_words;
  std::string error;  // the file cannot be read, or is not a whole number of pictures
};

// A hash of a decoded atlas information hash SEI message of the stream, recomputed from the
// atlas frame it follows (read by the runner, not the decoder).
struct HashSeiCheck {
  uint32_t atlas_id = 0;
  uint64_t frame = 0;
  std::string unit;  // "high_level", "atlas", "atlas_b2p", "tile 3", "tile_b2p 3"
  std::string type;  // "MD5", "CRC", "checksum"
  std::string signalled, computed;
  std::string not_computed;  // why v3c does not compute it
};

struct DecoderOutput {
  std::optional<int> exit_code;  // none when it did not exit
  std::optional<int> signal;     // the signal that ended it
  bool timed_out = false;
  double seconds = 0;
  std::string messages;       // what it wrote on standard error (the first 64 KiB)
  std::string stream_sha256;  // of the stream file it was given, where the suite has one
  std::optional<StreamLevel> level;
  // The stream's own checks (RunOptions::stream_checks): its parse (the error count, the codes
  // of its errors, the first one) and whether writing it back gives its bytes ("byte for byte",
  // "differs at byte N", or why it could not be written).
  std::optional<uint64_t> parse_errors;
  std::vector<std::string> parse_error_codes;
  std::string first_parse_error;
  std::string rewrite;
  std::vector<HashSeiCheck> hash_sei;
  std::vector<DecodedLog> logs;
  std::vector<DecodedMesh> meshes;
  std::vector<DecodedTexture> textures;
  std::vector<DecodedPicture> pictures;
  bool vpcc = false;  // a V-PCC stream (its first VPS's toolset): TMC2's picture layout
  // Components the decoder knows it cannot decode (an HEVC tool the linked libavcodec lacks):
  // a value it does not give of them is not supported, not wrong.
  std::vector<std::string> not_supported;
};

// What is wanted of the decoded meshes: rounded hashes with these digits, and the comparison
// with the reference meshes in this directory (files named with their frame numbers).
struct MeshRequest {
  std::vector<int> digits;
  std::optional<std::filesystem::path> reference_meshes;
  std::string reference_prefix;  // the reference files of this stream start with it ("s1_")
  bool textures = false;         // the plane MD5s of the PNG textures
  bool wanted() const { return !digits.empty() || reference_meshes || textures; }
};

// The conformance logs (<...>_conformance_dec_<kind>.txt), mesh files (.obj, .ply), textures
// (.png) and raw video files (.yuv) a decoder wrote into `dir` or below it, hashed and compared as
// `request` asks (raw video files always).
void collect_outputs(const std::filesystem::path& dir, const MeshRequest& request,
                     DecoderOutput& out);

// The plane MD5s and size of a PNG file (or why it cannot be read).
void texture_hashes(const std::filesystem::path& png, DecodedTexture& out);

// A decoded mesh's frame and atlas, from its file name: the last number in it (s1_0003_dec.obj
// is frame 3), "_atlas<j>" for atlas j.
std::optional<uint64_t> frame_of_file_name(std::string_view file_name);
uint32_t atlas_of_file_name(std::string_view file_name);

std::string output_json(const DecoderOutput& output);
Status read_output_json(std::string_view json, DecoderOutput& out);

}  // namespace v3c::conformance
