#include "v3c/decoder/logs/base_mesh_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace v3c::decoder {

BaseMeshLogFrame base_mesh_log_frame(const DecodedBaseMeshFrame& frame) {
  BaseMeshLogFrame out{frame.order, frame.submesh_count, frame.submesh_ids, {}};
  for (const DecodedSubmesh& s : frame.submeshes)
    if (s.mesh)
      out.submeshes.push_back({s.submesh_index, s.mesh->positions.size(),
                               !s.mesh->texcoords.empty(), conformance_md5(*s.mesh)});
  return out;
}

std::vector<std::string> base_mesh_log_lines(
    const std::vector<std::shared_ptr<const DecodedBaseMeshFrame>>& frames) {
  std::vector<BaseMeshLogFrame> entries;
  for (const auto& f : frames)
    if (f) entries.push_back(base_mesh_log_frame(*f));
  return base_mesh_log_lines(entries);
}

std::vector<std::string> base_mesh_log_lines(const std::vector<BaseMeshLogFrame>& frames) {
  std::map<int64_t, const BaseMeshLogFrame*> by_order;
  uint32_t submeshes = 1;
  for (const BaseMeshLogFrame& f : frames) {
    if (f.order < 0) continue;
    by_order[f.order] = &f;
    submeshes = std::max(submeshes, f.submesh_count);
  }
  std::vector<std::string> lines;
  if (by_order.empty()) return lines;
  // The model logs as the submesh id the first index whose id equals the submesh index (it
  // passes its index-to-id table where an id-to-index one is wanted): with ids not signalled,
  // the index; docs/deviations.md.
  const std::vector<uint32_t>& ids = by_order.begin()->second->submesh_ids;
  for_each_order_slot(by_order, [&](int64_t order, const BaseMeshLogFrame* frame) {
    lines.push_back(fmt::format("IdxOutOrderCntVal = {}, NumSubmeshes = {},", order, submeshes));
    for (uint32_t index = 0; index < submeshes; ++index) {
      int64_t logged_id = -1;
      for (size_t i = 0; i < ids.size(); ++i)
        if (ids[i] == index) {
          logged_id = static_cast<int64_t>(i);
          break;
        }
      const BaseMeshLogFrame::Submesh* decoded = nullptr;
      if (frame)
        for (const BaseMeshLogFrame::Submesh& s : frame->submeshes)
          if (s.submesh_index == index) decoded = &s;
      static const BaseMeshLogFrame::Submesh kEmpty{0, 0, false, conformance_md5(Mesh{})};
      const BaseMeshLogFrame::Submesh& m = decoded ? *decoded : kEmpty;
      lines.push_back(fmt::format(
          "SubmeshID = {}, NumVertices = {}, NumAttributes = {}, MD5checkSumSubmesh = {},",
          logged_id, m.vertices, m.texcoords ? 1 : 0, m.md5));
    }
  });
  return lines;
}

}  // namespace v3c::decoder
