#include "v3c/decoder/displacement/displacement_decoder.hpp"

#include <fmt/format.h>

#include "../failure.hpp"

namespace v3c::decoder {
namespace {

// The order count of an inter layer's reference: the first short-term entry of its reference
// list that gives a non-negative order count, each entry's delta taken from the one before (only
// the first is used, as in the model); nothing where the list has none.
Status reference_order(const DisplacementHeader& h, const DisplSequenceParameterSet& dsps,
                       int64_t order, int64_t& out) {
  const DisplRefListStruct* list = &h.ref_list;
  if (h.dh_ref_displ_frame_list_dsps_flag) {
    if (h.dh_ref_displ_frame_list_idx >= dsps.ref_lists.size())
      return failure("dh_ref_displ_frame_list_idx names no reference list of the DSPS");
    list = &dsps.ref_lists[h.dh_ref_displ_frame_list_idx];
  }
  int64_t base = order;
  for (uint32_t i = 0; i < list->num_ref_entries && i < list->abs_delta_dfoc_st.size(); ++i) {
    if (i < list->st_ref_displ_frame_flag.size() && !list->st_ref_displ_frame_flag[i])
      return failure("long-term reference displacement frames are not decoded");
    const auto delta = static_cast<int64_t>(list->abs_delta_dfoc_st[i]);
    const bool earlier = i < list->strdf_entry_sign_flag.size() && list->strdf_entry_sign_flag[i];
    base = earlier ? base - delta : base + delta;
    if (base >= 0) {
      out = base;
      return {};
    }
  }
  return failure("the reference list gives no reference frame");
}

}  // namespace

std::vector<std::array<double, 3>> DecodedDisplacement::values() const {
  std::vector<std::array<double, 3>> out(fixed.size());
  const double unit = double(1u << kDisplacementFractionBits);
  for (size_t v = 0; v < fixed.size(); ++v)
    for (size_t k = 0; k < 3; ++k) out[v][k] = double(fixed[v][k]) / unit;
  return out;
}

const DecodedDisplacement* DecodedDisplacementFrame::find(uint32_t displ_id) const {
  for (const DecodedDisplacement& d : displacements)
    if (d.displ_id == displ_id) return &d;
  return nullptr;
}

const DecodedDisplacement* DisplacementDecoder::reference(int64_t order, uint32_t displ_id) const {
  for (auto it = kept_.rbegin(); it != kept_.rend(); ++it)
    if ((*it)->order == order) return (*it)->find(displ_id);
  return nullptr;
}

Status DisplacementDecoder::decode_layer(const FrameLayer& l, int64_t order,
                                         DecodedDisplacement& out) const {
  const auto* layer = std::get_if<DisplacementLayer>(&l.nal().structure);
  if (!layer || !l.displacement.sps || !l.displacement.fps)
    return failure("the displacement layer or its parameter sets were not received");
  const DisplacementHeader& h = layer->header;
  const DisplSequenceParameterSet& dsps = *l.displacement.sps;
  if (h.dh_type == kNoDataDispl) return {};
  if (h.dh_type != kIDispl && h.dh_type != kPDispl)
    return failure(fmt::format("dh_type {} is reserved", h.dh_type));
  const uint64_t max_vertices = limits_.max_memory / kBytesPerVertex;
  DisplacementLevels levels;
  TRY(decode_displacement_levels(layer->data.coded_data.view(), h, dsps.components(), max_vertices,
                                 levels));
  TRY(dequantize_displacement_levels(levels, h, dsps, *l.displacement.fps));
  if (h.dh_type == kPDispl) {
    int64_t ref_order = 0;
    TRY(reference_order(h, dsps, order, ref_order));
    const DecodedDisplacement* ref = reference(ref_order, h.dh_displ_id);
    if (!ref)
      return failure(
          fmt::format("its reference frame (order count {}) was not decoded", ref_order));
    if (!ref->status.ok()) return failure("its reference frame could not be decoded");
    // Predicted levels of detail: every one where dh_layer_inter_disable_flag is 1 (sic: the
    // model's encoder sends 1 when all are predicted), else those dh_lod_inter_flag names.
    uint64_t start = 0;
    for (size_t lod = 0; lod < h.dh_vertex_count_lod.size(); ++lod) {
      const uint64_t end = start + h.dh_vertex_count_lod[lod];
      const bool predicted = h.dh_layer_inter_disable_flag ||
                             (lod < h.dh_lod_inter_flag.size() && h.dh_lod_inter_flag[lod]);
      for (uint64_t v = start; predicted && v < end && v < ref->fixed.size(); ++v)
        for (size_t k = 0; k < 3; ++k) levels[size_t(v)][k] += ref->fixed[size_t(v)][k];
      start = end;
    }
  }
  out.fixed = std::move(levels);
  return {};
}

Status DisplacementDecoder::decode(const MeshFrame& frame,
                                   std::shared_ptr<const DecodedDisplacementFrame>& out) {
  auto decoded = std::make_shared<DecodedDisplacementFrame>();
  decoded->order = frame.order;
  decoded->frame_index = frame.frame_index;
  Status first;
  for (const FrameLayer& l : frame.layers) {
    DecodedDisplacement& d = decoded->displacements.emplace_back();
    d.displ_id = l.id;
    d.type = l.type;
    if (l.displacement.fps) {
      const DisplInformation& info = l.displacement.fps->information;
      decoded->displacement_count = info.displacement_count();
      decoded->signalled_ids =
          info.di_signalled_displ_id_flag ? info.di_displ_id : std::vector<uint32_t>{};
    }
    Status st = decode_layer(l, frame.order, d);
    if (!st.ok()) {
      const uint64_t byte = l.nal().file_offset;
      st = Status(Error{fmt::format("displacement frame {} (order count {}), displacement {} (NAL "
                                    "unit at byte {}): {}",
                                    frame.frame_index, frame.order, l.id, byte, st.error().message),
                        "", 8 * byte});
      if (first.ok()) first = st;
      d.fixed.clear();
      d.status = std::move(st);
    }
  }
  if (kept_.size() == kKeptFrames) kept_.pop_front();
  kept_.push_back(decoded);
  out = std::move(decoded);
  return first;
}

}  // namespace v3c::decoder
