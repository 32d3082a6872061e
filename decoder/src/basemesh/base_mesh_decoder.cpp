#include "v3c/decoder/basemesh/base_mesh_decoder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "v3c/decoder/basemesh/draco.hpp"
#include "v3c/decoder/basemesh/edgebreaker/mesh_decoding.hpp"
#include "v3c/decoder/basemesh/edgebreaker/symbols.hpp"
#include "v3c/decoder/basemesh/motion_decoding.hpp"
#include "v3c/syntax/bit_writer.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/meshcodec/mesh_codec_payload.hpp"
#include "v3c/syntax/visitor.hpp"

#include "../failure.hpp"

namespace v3c::decoder {
namespace {

const BaseMeshAttribute* find_attribute(const BaseMeshSequenceParameterSet& sps, uint8_t type) {
  for (const BaseMeshAttribute& a : sps.attributes)
    if (a.bmsps_mesh_attribute_type_id == type) return &a;
  return nullptr;
}

// Values from the codec's bit depth to the BMSPS's, where they differ: as the model, a multiply by
// the reciprocal of the ratio.
void rescale(std::vector<std::array<double, 3>>& values, unsigned coded, unsigned target) {
  if (coded == target) return;
  const double scale = double((uint64_t{1} << coded) - 1) / double((uint64_t{1} << target) - 1);
  const double inverse = 1.0 / scale;
  for (auto& v : values)
    for (double& x : v) x = x * inverse;
}

// Decoded normals from the codec's bit depth to the BMSPS's, as the positions.
Status rescale_normals(const MeshCodingHeader& h, const BaseMeshSequenceParameterSet& sps,
                       Mesh& mesh) {
  if (mesh.normals.empty()) return {};
  const BaseMeshAttribute* a = find_attribute(sps, MESH_ATTR_NORMAL);
  if (!a)
    return failure("the submesh has normals and the BMSPS no NORMAL attribute for their bit depth");
  const auto coded = std::find_if(h.attributes.begin(), h.attributes.end(), [](const auto& x) {
    return x.mesh_attribute_type == MEB_ATTR_NORMAL;
  });
  if (coded == h.attributes.end()) return {};
  rescale(mesh.normals, coded->encoding.mesh_attribute_bit_depth_minus1 + 1u,
          a->bmsps_attribute_bit_depth_minus1 + 1u);
  return {};
}

// The Draco bitstream of a submesh: the payload as coded (written back from its parsed form,
// which reproduces it byte for byte), after the test model's option byte.
Status draco_bitstream(const DracoPayload& payload, uint64_t bytes, std::vector<uint8_t>& out) {
  const TmDracoOptions& o = payload.tm_options;
  if (payload.tm_options_present &&
      (o.tm_draco_use_position_flag || o.tm_draco_use_uv_flag || o.tm_draco_mesh_lossless_flag))
    return failure(
        "the Draco payload sets the test model's options (use_position, use_uv, mesh_lossless), "
        "which need the model's patched Draco; stock libdraco decodes only payloads without them");
  DracoPayload copy = payload;
  BitWriter bits;
  Writer w(&bits);
  TRY(draco_payload(w, copy, bytes));
  out = bits.buffer();
  if (payload.tm_options_present) out.erase(out.begin());
  return {};
}

}  // namespace

Status BaseMeshDecoder::decode_intra(const BaseMeshSubmeshLayer& layer,
                                     const BaseMeshSequenceParameterSet& sps, Mesh& mesh) {
  if (sps.bmsps_codec_specific_parameters_present_flag)
    return failure("the BMSPS carries mesh codec prefix data, which is not supported yet");
  const uint64_t codec = sps.bmsps_intra_mesh_codec_id;
  if (codec == kMeshCodecDraco) {
    std::vector<uint8_t> bitstream;
    TRY(draco_bitstream(layer.intra.payload.draco, layer.intra.payload_bytes, bitstream));
    TRY(decode_draco_mesh(bitstream, mesh));
    // Draco positions are not rescaled: they are coded at the BMSPS geometry bit depth (the test
    // model rescales them by an uninitialised bit depth, docs/deviations.md).
  } else if (codec == kMeshCodecMpegEdgebreaker) {
    const MeshCoding& coding = layer.intra.payload.meb;
    edgebreaker::Symbols& symbols = symbols_;
    TRY(edgebreaker::decode_symbols(coding, limits_.max_count, symbols));
    const uint64_t elements = symbols.clers.size() + symbols.position_fine.size() / 3 +
                              symbols.position_coarse.size() / 3;
    if (elements > limits_.max_memory / kBytesPerElement)
      return failure(fmt::format(
          "its {} triangles and {} vertices need about {} to decode, more than the {} {} allows",
          symbols.clers.size(), (symbols.position_fine.size() + symbols.position_coarse.size()) / 3,
          describe_bytes(elements * kBytesPerElement), describe_bytes(limits_.max_memory),
          kMaxMemoryOption));
    TRY(mesh_decoder_.decode(coding, symbols, mesh));
    rescale(mesh.positions, coding.header.position_encoding.mesh_position_bit_depth_minus1 + 1u,
            sps.bmsps_geometry_3d_bit_depth_minus1 + 1u);
    TRY(rescale_normals(coding.header, sps, mesh));
  } else {
    return failure(fmt::format("bmsps_intra_mesh_codec_id {} names no known mesh codec", codec));
  }
  if (!mesh.texcoords.empty()) {
    const BaseMeshAttribute* a = find_attribute(sps, MESH_ATTR_TEXCOORD);
    if (!a)
      return failure(
          "the submesh has texture coordinates and the BMSPS no TEXCOORD attribute for their bit "
          "depth");
    // As the model: a reciprocal multiply, not a division.
    const double scale = std::pow(2.0, a->bmsps_attribute_bit_depth_minus1 + 1) - 1.0;
    const double inverse = 1.0 / scale;
    for (auto& uv : mesh.texcoords) {
      uv[0] = uv[0] * inverse;
      uv[1] = uv[1] * inverse;
    }
  }
  return {};
}

namespace {

// The order counts of the reference frame list of a submesh (equation 26: each short-term entry
// a delta from the entry before it, long-term entries by their LSBs, resolved against the frames
// kept); entries before order count 0 are dropped, as the model drops them.
std::vector<int64_t> reference_orders(const BaseMeshSubmeshHeader& h,
                                      const BaseMeshSequenceParameterSet& sps, int64_t order) {
  const BaseMeshRefListStruct& list = h.active_ref_list(sps);
  std::vector<int64_t> out;
  int64_t base = order;
  for (uint32_t i = 0; i < list.num_ref_entries && i < list.st_ref_mesh_frame_flag.size(); ++i) {
    int64_t delta = 0;
    if (list.st_ref_mesh_frame_flag[i])
      delta = (2 * int64_t{list.strmf_entry_sign_flag[i]} - 1) * int64_t{list.abs_delta_mfoc_st[i]};
    const int64_t ref = base - delta;
    if (ref >= 0) out.push_back(ref);
    base = ref;
  }
  return out;
}

}  // namespace

Status BaseMeshDecoder::reference_submesh(const BaseMeshSubmeshLayer& layer,
                                          const BaseMeshSequenceParameterSet& sps, int64_t order,
                                          uint32_t entry, uint32_t index,
                                          const DecodedSubmesh*& out) const {
  const auto refs = reference_orders(layer.header, sps, order);
  if (refs.empty()) return failure("the submesh has no reference frame");
  if (entry >= refs.size())
    return failure(fmt::format("bmsdu_reference_frame_index {} is past its {} reference frames",
                               entry, refs.size()));
  out = reference(refs[entry], index);
  if (!out)
    return failure(fmt::format(
        "its reference frame (order count {}) has not been decoded before it", refs[entry]));
  if (!out->mesh)
    return failure(fmt::format(
        "the submesh of its reference frame (order count {}) could not be decoded", refs[entry]));
  return {};
}

Status BaseMeshDecoder::decode_inter(const BaseMeshSubmeshLayer& layer,
                                     const BaseMeshSequenceParameterSet& sps, int64_t order,
                                     DecodedSubmesh& s) {
  const DecodedSubmesh* ref = nullptr;
  TRY(reference_submesh(layer, sps, order, layer.inter.bmsdu_reference_frame_index, s.submesh_index,
                        ref));
  auto known = std::find_if(motion_.begin(), motion_.end(),
                            [&](const MeshMotion& m) { return m.mesh == ref->mesh; });
  if (known == motion_.end()) {
    const bool derivation = !(sps.ptl.bmptl_toolset_constraints_present_flag &&
                              sps.ptl.bmptc.bmptc_motion_vector_derivation_disable_flag);
    motion_.push_back(
        {ref->mesh,
         std::make_shared<const MotionTables>(motion_tables(
             *ref->mesh, sps.bmsps_inter_mesh_max_num_neighbours_minus1 + 1u, derivation))});
    known = motion_.end() - 1;
  }
  const std::shared_ptr<const MotionTables> tables = known->tables;
  std::vector<uint8_t> payload;
  if (sps.bmsps_motion_codec_specific_parameters_present_flag)
    payload = sps.bmsps_motion_codec_prefix_data;
  const auto bytes = layer.inter.bmsdu_motion_payload.view();
  payload.insert(payload.end(), bytes.begin(), bytes.end());
  auto mesh = std::make_shared<Mesh>();
  TRY(decode_motion(payload, *ref->mesh, *tables, sps.bmsps_geometry_3d_bit_depth_minus1 + 1u,
                    *mesh));
  s.mesh = std::move(mesh);
  motion_.push_back({s.mesh, tables});
  return {};
}

const DecodedSubmesh* BaseMeshDecoder::reference(int64_t order, uint32_t index) const {
  for (auto it = kept_.rbegin(); it != kept_.rend(); ++it) {
    if ((*it)->order != order) continue;
    for (const DecodedSubmesh& s : (*it)->submeshes)
      if (s.submesh_index == index) return &s;
  }
  return nullptr;
}

Status BaseMeshDecoder::decode(const MeshFrame& frame,
                               std::shared_ptr<const DecodedBaseMeshFrame>& out) {
  auto decoded = std::make_shared<DecodedBaseMeshFrame>();
  decoded->order = frame.order;
  decoded->frame_index = frame.frame_index;
  Status first;
  for (const FrameLayer& l : frame.layers) {
    DecodedSubmesh& s = decoded->submeshes.emplace_back();
    s.submesh_id = l.id;
    s.type = l.type;
    const auto* layer = std::get_if<BaseMeshSubmeshLayer>(&l.nal().structure);
    Status st;
    if (!layer || !l.base_mesh.sps || !l.base_mesh.fps) {
      st = failure("the submesh layer or its parameter sets were not received");
    } else {
      const BaseMeshSubmeshInformation& info = l.base_mesh.fps->submeshes;
      decoded->submesh_count = info.bmsi_num_submeshes_minus1 + 1u;
      decoded->submesh_ids = info.bmsi_submesh_id;
      bool found = false;
      for (uint32_t i = 0; i < info.bmsi_submesh_id.size() && !found; ++i)
        if (info.bmsi_submesh_id[i] == l.id) s.submesh_index = i, found = true;
      if (!found) {
        st = failure(fmt::format("smh_id {} is not a submesh of its BMFPS", l.id));
      } else if (l.type == I_BASEMESH) {
        auto mesh = std::make_shared<Mesh>();
        const BaseMeshSequenceParameterSet& sps = *l.base_mesh.sps;
        st = decode_intra(*layer, sps, *mesh);
        if (st.ok()) s.mesh = std::move(mesh);
      } else if (l.type == SKIP_BASEMESH) {
        const DecodedSubmesh* ref = nullptr;
        st = reference_submesh(*layer, *l.base_mesh.sps, frame.order, 0, s.submesh_index, ref);
        if (st.ok()) s.mesh = ref->mesh;  // the same mesh, shared
      } else if (l.type == P_BASEMESH) {
        st = decode_inter(*layer, *l.base_mesh.sps, frame.order, s);
      } else {
        st = failure(fmt::format("smh_type {} is reserved", l.type));
      }
    }
    if (!st.ok()) {
      const uint64_t byte = l.nal().file_offset;
      st = Status(Error{fmt::format("base-mesh frame {} (order count {}), submesh {} (NAL unit at "
                                    "byte {}): {}",
                                    frame.frame_index, frame.order, l.id, byte, st.error().message),
                        "", 8 * byte});
      if (first.ok()) first = st;
      s.status = std::move(st);
    }
  }
  if (kept_.size() == kKeptFrames) kept_.pop_front();
  kept_.push_back(decoded);
  std::erase_if(motion_, [&](const MeshMotion& m) {
    for (const auto& f : kept_)
      for (const DecodedSubmesh& k : f->submeshes)
        if (k.mesh == m.mesh) return false;
    return true;
  });
  out = std::move(decoded);
  return first;
}

}  // namespace v3c::decoder
