// The reference decoder's conformance logs of a stream, collected from its assembled frames:
// what `v3c decode --conformance-log` writes and what the conformance runner compares.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "v3c/decoder/frames/frame_assembler.hpp"
#include "v3c/decoder/logs/ac_displacement_log.hpp"
#include "v3c/decoder/logs/base_mesh_log.hpp"
#include "v3c/decoder/logs/hls_log.hpp"
#include "v3c/decoder/logs/mesh_frame_log.hpp"
#include "v3c/decoder/logs/picture_log.hpp"
#include "v3c/decoder/logs/tmc2_logs.hpp"
#include "v3c/decoder/video/picture.hpp"

namespace v3c::decoder {

struct ConformanceLog {
  uint32_t atlas_id = 0;
  // The model's name: "atlas_log", "tile_log", "basemesh_log", "ac_displacement_log",
  // "picture_log", "mframe_log", "rec_mframe_log", "hls_md5", "dscr_bitstr"; "bitstream_md5", of
  // the whole stream (the model names it without the GOF and the atlas).
  std::string kind;
  std::string text;  // the whole file: its header line, then a line each, every line ended
  bool whole_stream = false;
  // A V-PCC stream's log, in the V-PCC reference decoder's (TMC2's) format and named as it names
  // them (<stem>_dec_<kind>.txt); else the V-DMC reference decoder's.
  bool tmc2 = false;
};

class ConformanceLogCollector {
 public:
  // Every frame the assembler gives, in the order it gives them. V-DMC frames go to the V-DMC
  // reference decoder's logs, V-PCC frames to TMC2's (tmc2_logs.hpp).
  void add(const AssembledFrame& frame);
  // The MD5 of the whole stream file (its bitstream_md5 log).
  void add_stream_md5(const std::string& md5) { stream_md5_ = md5; }
  // Every decoded picture of the stream's video units, in output order within each unit, with
  // the unit's header and its VPS: those the model logs (packed video, geometry map 0, texture
  // attributes) go to the picture log.
  void add_picture(const V3cUnitHeader& unit, const V3cParameterSet& vps,
                   const video::Picture& picture);
  // The V-DMC pictures `other` was given, after those given here: a video unit decoded on
  // another thread, with a collector of its own.
  void add_pictures(ConformanceLogCollector&& other);
  // A reconstructed frame's mesh-frame log entry, `mesh` the frame before post-reconstruction
  // and `reconstructed` after it, `submeshes` the base mesh's submesh slots.
  void add_mesh_frame(uint32_t atlas_id, uint64_t frame_index, uint32_t submeshes, const Mesh& mesh,
                      const Mesh& reconstructed);
  // Per atlas, by atlas id: the atlas and tile logs of its decoded atlas frames (by frame index,
  // as the model writes them), the base-mesh and arithmetic-coded displacement logs where base
  // meshes or displacements were decoded, and the picture log where pictures were given.
  std::vector<ConformanceLog> logs() const;
  // What the logs lack because they are not written for it yet (TMC2's logs of inter patches,
  // of several tiles), a line each.
  std::vector<std::string> unsupported() const;

 private:
  void add_tmc2_picture(const V3cUnitHeader& unit, const V3cParameterSet& vps,
                        const video::Picture& picture);
  struct Atlas {
    std::map<uint64_t, std::vector<std::string>> atlas_lines, tile_lines;  // by frame index
    std::vector<BaseMeshLogFrame> base_mesh;  // a frame's hashes, not its meshes
    std::vector<AcDisplacementLogFrame> displacements;
    std::map<uint64_t, HlsLogFrame> hls;  // by decode index
    std::vector<PictureLogSection> pictures;
    std::vector<MeshFrameLogEntry> mesh_frames;
    // V-PCC: TMC2's logs, by decode index, and why they are not written where they are not.
    bool tmc2 = false;
    std::map<uint64_t, std::string> tmc2_hls, tmc2_atlas, tmc2_tile;
    std::vector<Tmc2PictureSection> tmc2_pictures;
    std::string tmc2_unsupported;
  };
  std::map<uint32_t, Atlas> atlases_;
  std::string stream_md5_;
};

}  // namespace v3c::decoder
