// Splits streams into seed inputs for every fuzz target:
//
//   v3c_fuzz_seed_extract OUT_DIR FILE...
//
// writes OUT_DIR/<target>/<file stem>_<part>: from a V3C sample stream (any other extension)
// the stream itself when small, and a copy written through the Writer with each video unit
// cut to its first picture (v3c_stream, stats, frames, decoder); the payload of each AD, CAD, BMD
// and ADD unit (atlas_data, ...) and a copy with its first NAL units only; each video unit's
// payload (video_unit), whole when small and cut to its first picture; the mesh-codec payload of
// each intra submesh, written through the Writer (edgebreaker, draco), and the motion buffer of
// each P submesh after its decoding parameters (motion), and the coded data of each displacement
// layer after its header's (ac_displacement). A .drc file is a draco seed,
// an Annex-B .h265 / .265 / .hevc file gives a video_unit seed.
#include <algorithm>
#include <array>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "v3c/decoder/video/annexb_split.hpp"
#include "v3c/parser/stream_parser.hpp"
#include "v3c/parser/stream_writer.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"

namespace v3c::fuzz {
namespace {

namespace fs = std::filesystem;

constexpr size_t kWholeStreamBytes = 128 * 1024;  // larger streams are seeds only when cut
constexpr size_t kWholeVideoBytes = 64 * 1024;
constexpr size_t kFirstNalUnits = 4;
constexpr size_t kMaxSeedBytes = 64 * 1024;  // the longest input scripts/fuzz.sh lets be made

struct Seeds {
  fs::path out;
  int written = 0;

  void put(const char* target, const std::string& name, std::span<const uint8_t> bytes) {
    if (bytes.size() > kMaxSeedBytes) return;
    const fs::path dir = out / target;
    fs::create_directories(dir);
    std::ofstream f(dir / name, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
    ++written;
  }
};

std::vector<uint8_t> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Whether an HEVC NAL unit (from its header on) starts a picture: a VCL NAL unit with
// first_slice_segment_in_pic_flag.
bool starts_picture(std::span<const uint8_t> nal) {
  return nal.size() >= 3 && ((nal[0] >> 1) & 0x3f) < 32 && (nal[2] & 0x80) != 0;
}

std::span<const uint8_t> nal_bytes(const VideoNalUnit& n, std::vector<uint8_t>& scratch) {
  scratch.assign(
      {static_cast<uint8_t>((n.header.nal_unit_type << 1) | (n.header.nuh_layer_id >> 5)),
       static_cast<uint8_t>(((n.header.nuh_layer_id & 31) << 3) | n.header.nuh_temporal_id_plus1)});
  scratch.insert(scratch.end(), n.payload.view().begin(), n.payload.view().end());
  return scratch;
}

// The NAL units up to the second picture.
void cut_to_first_picture(VideoSubBitstream& video) {
  std::vector<uint8_t> scratch;
  size_t pictures = 0;
  for (size_t k = 0; k < video.nal_units.size(); ++k) {
    if (starts_picture(nal_bytes(video.nal_units[k], scratch)) && ++pictures == 2) {
      video.nal_units.resize(k);
      return;
    }
  }
}

template <class Payload>
std::vector<uint8_t> written(const Payload& write) {
  BitWriter bits;
  Writer w(&bits);
  if (!write(w).ok()) return {};
  return bits.take();
}

// The intra submesh payloads of a base-mesh unit, with the codec of their BMSPS.
void mesh_seeds(Seeds& seeds, const std::string& stem, const NalSampleStream& s) {
  std::array<const BaseMeshSequenceParameterSet*, 16> sps_by_id{};  // nullptr: not received
  std::array<int, 64> sps_of_fps{};
  sps_of_fps.fill(-1);
  for (size_t k = 0; k < s.nal_units.size(); ++k) {
    const NalUnit& n = s.nal_units[k];
    if (!n.rbsp_parsed) continue;
    if (const auto* set = std::get_if<BaseMeshSequenceParameterSet>(&n.structure)) {
      sps_by_id[set->bmsps_sequence_parameter_set_id & 15] = set;
    } else if (const auto* fps = std::get_if<BaseMeshFrameParameterSet>(&n.structure)) {
      // bfps_mesh_frame_parameter_set_id is 0..63.
      sps_of_fps[fps->bfps_mesh_frame_parameter_set_id & 63] =
          static_cast<int>(fps->bfps_mesh_sequence_parameter_set_id & 15);
    } else if (const auto* layer = std::get_if<BaseMeshSubmeshLayer>(&n.structure)) {
      const int sps_id = sps_of_fps[layer->header.smh_submesh_frame_parameter_set_id & 63];
      const BaseMeshSequenceParameterSet* sps =
          sps_id < 0 ? nullptr : sps_by_id[static_cast<size_t>(sps_id)];
      if (!sps) continue;
      if (layer->header.smh_type == P_BASEMESH) {
        // The motion target's parameter byte, then the motion buffer.
        const bool derivation = !(sps->ptl.bmptl_toolset_constraints_present_flag &&
                                  sps->ptl.bmptc.bmptc_motion_vector_derivation_disable_flag);
        const unsigned depth = sps->bmsps_geometry_3d_bit_depth_minus1 + 1u;
        std::vector<uint8_t> bytes{static_cast<uint8_t>(
            (sps->bmsps_inter_mesh_max_num_neighbours_minus1 & 7u) | (derivation ? 8u : 0u) |
            ((depth >= 8 ? std::min(depth - 8, 15u) : 0u) << 4))};
        if (sps->bmsps_motion_codec_specific_parameters_present_flag)
          bytes.insert(bytes.end(), sps->bmsps_motion_codec_prefix_data.begin(),
                       sps->bmsps_motion_codec_prefix_data.end());
        const auto motion = layer->inter.bmsdu_motion_payload.view();
        bytes.insert(bytes.end(), motion.begin(), motion.end());
        seeds.put("motion", stem + "_nal" + std::to_string(k), bytes);
        continue;
      }
      if (layer->header.smh_type != I_BASEMESH) continue;
      const uint64_t id = sps->bmsps_intra_mesh_codec_id;
      const std::vector<uint8_t> bytes = written([&](Writer& w) {
        return mesh_codec_payload(w, layer->intra.payload, id, layer->intra.payload_bytes);
      });
      const char* target = id == kMeshCodecDraco             ? "draco"
                           : id == kMeshCodecMpegEdgebreaker ? "edgebreaker"
                                                             : nullptr;
      if (target && !bytes.empty()) seeds.put(target, stem + "_nal" + std::to_string(k), bytes);
    }
  }
}

// The coded data of each intra or inter displacement layer, after the ac_displacement target's
// header bytes made from its header and DSPS (layers of more than 4 levels of detail or 65535
// vertices a level are left out).
void displacement_seeds(Seeds& seeds, const std::string& stem, const NalSampleStream& s) {
  std::array<const DisplSequenceParameterSet*, 16> sps_by_id{};
  std::array<int, 64> sps_of_fps{};
  sps_of_fps.fill(-1);
  for (size_t k = 0; k < s.nal_units.size(); ++k) {
    const NalUnit& n = s.nal_units[k];
    if (!n.rbsp_parsed) continue;
    if (const auto* set = std::get_if<DisplSequenceParameterSet>(&n.structure)) {
      sps_by_id[set->dsps_sequence_parameter_set_id & 15] = set;
    } else if (const auto* fps = std::get_if<DisplFrameParameterSet>(&n.structure)) {
      sps_of_fps[fps->dfps_displ_frame_parameter_set_id & 63] =
          static_cast<int>(fps->dfps_displ_sequence_parameter_set_id & 15);
    } else if (const auto* layer = std::get_if<DisplacementLayer>(&n.structure)) {
      const DisplacementHeader& h = layer->header;
      const int sps_id = sps_of_fps[h.dh_displ_frame_parameter_set_id & 63];
      const DisplSequenceParameterSet* sps =
          sps_id < 0 ? nullptr : sps_by_id[static_cast<size_t>(sps_id)];
      const size_t lods = h.dh_vertex_count_lod.size();
      if (!sps || h.dh_type == kNoDataDispl || lods == 0 || lods > 4) continue;
      const auto& qps = sps->quantization.dqp_quantization_parameters;
      const unsigned qp = qps.empty() ? 10u : std::max(10u, unsigned{qps[0]});
      std::vector<uint8_t> bytes{static_cast<uint8_t>(
          (lods - 1) | (sps->components() == 3 ? 4u : 0u) |
          (sps->dsps_inverse_quantization_offset_present_flag && h.dh_iq_offset_flag ? 8u : 0u) |
          (std::min((qp - 10) / 6, 15u) << 4))};
      bool fits = true;
      for (size_t l = 0; l < lods; ++l) {
        const uint32_t count = h.dh_vertex_count_lod[l];
        fits = fits && count <= 0xFFFF;
        const uint8_t subblocks =
            l < h.dh_num_subblock_lod_minus1.size() ? h.dh_num_subblock_lod_minus1[l] : 0;
        uint8_t precisions = 0;
        if (l < h.iq_offsets.size() && !h.iq_offsets[l].empty()) {
          const DisplIqOffset& o = h.iq_offsets[l][0][0];
          precisions = static_cast<uint8_t>((o.dh_iq_offset_first_precision & 15) |
                                            (o.dh_iq_offset_second_precision & 15) << 4);
        }
        bytes.insert(bytes.end(), {static_cast<uint8_t>(count), static_cast<uint8_t>(count >> 8),
                                   subblocks, precisions});
      }
      if (!fits) continue;
      const auto coded = layer->data.coded_data.view();
      bytes.insert(bytes.end(), coded.begin(), coded.end());
      seeds.put("ac_displacement", stem + "_nal" + std::to_string(k), bytes);
    }
  }
}

const char* nal_target(uint64_t unit_type) {
  switch (unit_type) {
    case V3C_AD:
      return "atlas_data";
    case V3C_CAD:
      return "common_atlas_data";
    case V3C_BMD:
      return "base_mesh_data";
    default:
      return "displacement_data";
  }
}

void unit_seeds(Seeds& seeds, const std::string& stem, SampleStreamV3cUnit& s,
                std::span<const uint8_t> payload) {
  V3cUnit& u = s.unit;
  const uint64_t type = u.header.vuh_unit_type;
  if (is_nal_sample_stream_unit(type)) {
    seeds.put(nal_target(type), stem + ".bin", payload);
    if (type == V3C_BMD) mesh_seeds(seeds, stem, u.nal_stream);
    if (type == V3C_ADD) displacement_seeds(seeds, stem, u.nal_stream);
    if (u.nal_stream.nal_units.size() > kFirstNalUnits) {
      SampleStreamV3cUnit first;
      first.unit.header = u.header;
      first.unit.nal_stream.header = u.nal_stream.header;
      for (size_t k = 0; k < kFirstNalUnits; ++k)
        first.unit.nal_stream.nal_units.push_back(std::move(u.nal_stream.nal_units[k]));
      ParameterSetStore sets;
      if (!finalize_sizes(first, &sets).ok()) return;
      ParameterSetStore written_sets;
      const std::vector<uint8_t> bytes = written([&](Writer& w) {
        return nal_sub_bitstream(w, first.unit.nal_stream, type, Depth::full, &written_sets[0]);
      });
      if (!bytes.empty()) seeds.put(nal_target(type), stem + "_first.bin", bytes);
    }
  } else if (is_video_unit(type)) {
    if (payload.size() <= kWholeVideoBytes) seeds.put("video_unit", stem + ".bin", payload);
    cut_to_first_picture(u.video);
    if (!finalize_sizes(s).ok()) return;
    const std::vector<uint8_t> bytes =
        written([&](Writer& w) { return video_sub_bitstream(w, u.video); });
    if (!bytes.empty()) seeds.put("video_unit", stem + "_first.bin", bytes);
  }
}

void stream_seeds(Seeds& seeds, const fs::path& path, std::span<const uint8_t> file) {
  const std::string stem = path.stem().string();
  if (file.size() <= kWholeStreamBytes)
    for (const char* t : {"v3c_stream", "stats", "frames"}) seeds.put(t, stem + ".v3c", file);
  StreamParser parser(file, ParseOptions{Depth::full});
  if (!parser.read_header().ok()) return;
  std::deque<SampleStreamV3cUnit> units;
  Status st;
  for (;;) {
    units.emplace_back();
    if (!parser.next(units.back(), st) || !st.ok()) break;
    SampleStreamV3cUnit& s = units.back();
    if (!s.payload_status.ok()) continue;
    const uint64_t at = parser.unit_offset() + 4;
    unit_seeds(seeds, stem + "_u" + std::to_string(parser.unit_index()), s,
               file.subspan(at, s.ssvu_v3c_unit_size - 4));
  }
  units.pop_back();
  // The stream written back with each video unit cut to its first picture. unit_seeds() moved
  // the first NAL units of long NAL sample streams away, so those units are read again.
  StreamParser again(file, ParseOptions{Depth::full});
  if (!again.read_header().ok()) return;
  BitWriter bits;
  Writer w(&bits);
  if (!sample_stream_v3c_header(w, again.header()).ok()) return;
  ParameterSetStore sets;
  ParameterSetStore written_sets;
  UnitContext ctx;
  ctx.parameter_sets = &written_sets;
  SampleStreamV3cUnit s;
  while (again.next(s, st) && st.ok()) {
    if (!s.payload_status.ok()) return;
    if (is_video_unit(s.unit.header.vuh_unit_type)) cut_to_first_picture(s.unit.video);
    if (!finalize_sizes(s, &sets).ok()) return;
    if (!sample_stream_v3c_unit(w, s, again.header(), ctx).ok()) return;
  }
  const std::vector<uint8_t> cut = bits.take();
  for (const char* t : {"v3c_stream", "stats", "decoder", "frames"})
    seeds.put(t, stem + "_first.v3c", cut);
}

// An Annex-B stream as the payload of a video unit: NAL units with 4-byte lengths.
void annex_b_seeds(Seeds& seeds, const fs::path& path, std::span<const uint8_t> file) {
  std::vector<uint8_t> all;
  std::vector<uint8_t> first;
  size_t pictures = 0;
  for (const auto nal : video::split_annex_b(file)) {
    if (starts_picture(nal)) ++pictures;
    for (std::vector<uint8_t>* out : {&all, &first}) {
      if (out == &first && pictures >= 2) continue;
      for (int shift = 24; shift >= 0; shift -= 8)
        out->push_back(static_cast<uint8_t>(nal.size() >> shift));
      out->insert(out->end(), nal.begin(), nal.end());
    }
  }
  const std::string stem = path.stem().string();
  if (all.size() <= kWholeVideoBytes) seeds.put("video_unit", stem + ".bin", all);
  seeds.put("video_unit", stem + "_first.bin", first);
}

// Seeds built in code and written through the Writer, for targets the bundled example does not
// cover: a common-atlas NAL sample stream (its RBSPs are bytes), a Draco payload with the test
// model's option byte and metadata, and an arithmetic-coded displacement layer.
void built_in_seeds(Seeds& seeds) {
  SampleStreamV3cUnit cad;
  cad.unit.header.vuh_unit_type = V3C_CAD;
  cad.unit.nal_stream.header.ssnh_unit_size_precision_bytes_minus1 = 1;
  for (const uint8_t type : {uint8_t{36}, uint8_t{10}, uint8_t{41}}) {
    NalUnit n;
    n.header.nal_unit_type = type;
    n.payload = Bytes(std::vector<uint8_t>{0x40, 0x80});
    cad.unit.nal_stream.nal_units.push_back(std::move(n));
  }
  if (finalize_sizes(cad).ok()) {
    const std::vector<uint8_t> bytes = written([&](Writer& w) {
      return nal_sub_bitstream(w, cad.unit.nal_stream, V3C_CAD, Depth::full, nullptr);
    });
    if (!bytes.empty()) seeds.put("common_atlas_data", "built_in.bin", bytes);
  }
  MeshCodecPayload draco;
  draco.draco.tm_options_present = true;
  draco.draco.tm_options.tm_draco_use_position_flag = true;
  draco.draco.header.major_version = 2;
  draco.draco.header.minor_version = 2;
  draco.draco.header.encoder_type = 1;  // triangular mesh
  draco.draco.header.encoder_method = 1;
  draco.draco.header.flags = kDracoMetadataFlagMask;
  draco.draco.metadata.file_metadata.num_entries = 1;
  DracoMetadataEntry entry;
  entry.key_size = 4;
  entry.key = Bytes(std::vector<uint8_t>{'n', 'a', 'm', 'e'});
  entry.value_size = 3;
  entry.value = Bytes(std::vector<uint8_t>{'v', '3', 'c'});
  draco.draco.metadata.file_metadata.entries.push_back(std::move(entry));
  draco.draco.geometry_data = Bytes(std::vector<uint8_t>(16, 0));
  // The payload size is the one that leaves the geometry data its 16 bytes.
  for (uint64_t bytes = 16; bytes < 256; ++bytes) {
    const std::vector<uint8_t> out =
        written([&](Writer& w) { return mesh_codec_payload(w, draco, kMeshCodecDraco, bytes); });
    if (!out.empty()) {
      seeds.put("draco", "built_in.bin", out);
      break;
    }
  }
  // ac_displacement: two levels of detail of 8 and 24 vertices (the second in 2 sub-blocks),
  // three components with offsets, and coded data of every bin pattern.
  std::vector<uint8_t> displacement{0x2D, 8, 0, 0, 0x21, 24, 0, 1, 0x32};
  for (unsigned b = 0; b < 48; ++b) displacement.push_back(static_cast<uint8_t>(b * 37 + 11));
  seeds.put("ac_displacement", "built_in.bin", displacement);
}

}  // namespace
}  // namespace v3c::fuzz

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: v3c_fuzz_seed_extract OUT_DIR FILE...\n");
    return 1;
  }
  v3c::fuzz::Seeds seeds{argv[1]};
  // A folder for every target, seeds or none, for the replay tests.
  for (const char* t :
       {"v3c_stream", "atlas_data", "common_atlas_data", "base_mesh_data", "displacement_data",
        "edgebreaker", "draco", "motion", "video_unit", "decoder", "stats", "frames"})
    std::filesystem::create_directories(seeds.out / t);
  v3c::fuzz::built_in_seeds(seeds);
  for (int i = 2; i < argc; ++i) {
    const std::filesystem::path p(argv[i]);
    const std::vector<uint8_t> file = v3c::fuzz::slurp(p);
    const std::string ext = p.extension().string();
    if (ext == ".drc") {
      seeds.put("draco", p.filename().string(), file);
    } else if (ext == ".h265" || ext == ".265" || ext == ".hevc") {
      v3c::fuzz::annex_b_seeds(seeds, p, file);
    } else {
      v3c::fuzz::stream_seeds(seeds, p, file);
    }
  }
  std::printf("%d seeds in %s\n", seeds.written, argv[1]);
  return 0;
}
