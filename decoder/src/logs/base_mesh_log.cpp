#include "v3c/decoder/logs/base_mesh_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace v3c::decoder {

std::vector<std::string> base_mesh_log_lines(
    const std::vector<std::shared_ptr<const DecodedBaseMeshFrame>>& frames) {
  std::map<int64_t, const DecodedBaseMeshFrame*> by_order;
  uint32_t submeshes = 1;
  for (const auto& f : frames) {
    if (!f || f->order < 0) continue;
    by_order[f->order] = f.get();
    submeshes = std::max(submeshes, f->submesh_count);
  }
  std::vector<std::string> lines;
  if (by_order.empty()) return lines;
  // The model logs as the submesh id the first index whose id equals the submesh index (it
  // passes its index-to-id table where an id-to-index one is wanted): with ids not signalled,
  // the index; docs/deviations.md.
  const std::vector<uint32_t>& ids = by_order.begin()->second->submesh_ids;
  const int64_t last = by_order.rbegin()->first;
  uint64_t empty_slots = 0;
  for (int64_t order = 0; order <= last; ++order) {
    const auto it = by_order.find(order);
    // Order counts no frame has are logged as the model logs them, up to a bound: a stream
    // whose counts jump by thousands does not make the log grow without its frames.
    if (it == by_order.end() && ++empty_slots > kMaxEmptyFrameSlots) {
      order = by_order.upper_bound(order)->first - 1;
      continue;
    }
    lines.push_back(fmt::format("IdxOutOrderCntVal = {}, NumSubmeshes = {},", order, submeshes));
    for (uint32_t index = 0; index < submeshes; ++index) {
      int64_t logged_id = -1;
      for (size_t i = 0; i < ids.size(); ++i)
        if (ids[i] == index) {
          logged_id = static_cast<int64_t>(i);
          break;
        }
      const Mesh* mesh = nullptr;
      if (it != by_order.end())
        for (const DecodedSubmesh& s : it->second->submeshes)
          if (s.submesh_index == index && s.mesh) mesh = s.mesh.get();
      static const Mesh kEmpty;
      const Mesh& m = mesh ? *mesh : kEmpty;
      lines.push_back(fmt::format(
          "SubmeshID = {}, NumVertices = {}, NumAttributes = {}, MD5checkSumSubmesh = {},",
          logged_id, m.positions.size(), m.texcoords.empty() ? 0 : 1, conformance_md5(m)));
    }
  }
  return lines;
}

}  // namespace v3c::decoder
