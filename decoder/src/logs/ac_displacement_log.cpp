#include "v3c/decoder/logs/ac_displacement_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "v3c/decoder/logs/base_mesh_log.hpp"
#include "v3c/decoder/mesh/mesh.hpp"

namespace v3c::decoder {
namespace {

// The displacement index of an id: its position among the signalled ids, else the id itself.
uint64_t index_of(const std::vector<uint32_t>& signalled_ids, uint32_t id) {
  if (signalled_ids.empty()) return id;
  const auto it = std::find(signalled_ids.begin(), signalled_ids.end(), id);
  return static_cast<uint64_t>(it - signalled_ids.begin());
}

}  // namespace

AcDisplacementLogFrame ac_displacement_log_frame(const DecodedDisplacementFrame& frame) {
  AcDisplacementLogFrame out{frame.order, frame.displacement_count, frame.signalled_ids, {}};
  for (const DecodedDisplacement& d : frame.displacements) {
    if (!d.status.ok()) continue;
    // The values hash as a mesh of positions alone does.
    Mesh values;
    values.positions = d.values();
    out.displacements.push_back({d.displ_id, values.positions.size(), conformance_md5(values)});
  }
  return out;
}

std::vector<std::string> ac_displacement_log_lines(
    const std::vector<AcDisplacementLogFrame>& frames) {
  std::map<int64_t, const AcDisplacementLogFrame*> by_order;
  uint64_t slots = 1;
  for (const AcDisplacementLogFrame& f : frames) {
    if (f.order < 0) continue;
    by_order[f.order] = &f;
    slots = std::max(slots, f.displacement_count);
  }
  std::vector<std::string> lines;
  if (by_order.empty()) return lines;
  const std::vector<uint32_t>& ids = by_order.begin()->second->signalled_ids;
  static const std::string kNothing = conformance_md5(Mesh{});
  for_each_order_slot(by_order, [&](int64_t order, const AcDisplacementLogFrame* frame) {
    lines.push_back(fmt::format("IdxOutOrderCntVal = {}, NumSubdisplacements = {},", order, slots));
    for (uint64_t slot = 0; slot < slots; ++slot) {
      const int64_t id = ids.empty() ? int64_t(slot) : slot < ids.size() ? int64_t(ids[slot]) : -1;
      const AcDisplacementLogFrame::Displacement* decoded = nullptr;
      if (frame)
        for (const auto& d : frame->displacements)
          if (index_of(frame->signalled_ids, d.displ_id) == slot) decoded = &d;
      lines.push_back(fmt::format(
          "SubdisplacementID = {}, NumDisplacements = {}, MD5checkSumSubdisplacement = {},", id,
          decoded ? decoded->values : 0, decoded ? decoded->md5 : kNothing));
    }
  });
  return lines;
}

}  // namespace v3c::decoder
