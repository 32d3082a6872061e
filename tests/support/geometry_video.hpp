// The geometry video of a stream's units for the reconstruction tests (header only: the support
// library does not link the decoder).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "v3c/decoder/video/picture.hpp"
#include "v3c/decoder/video/video_decoder.hpp"
#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c::test {

// The pictures of a unit of the geometry video (map 0, not auxiliary) or of the packed video, in
// output order, appended to `out` as copies that own their samples; any other unit adds
// nothing.
inline void add_geometry_pictures(const SampleStreamV3cUnit& u, std::vector<video::Picture>& out) {
  const V3cUnitHeader& h = u.unit.header;
  const bool geometry =
      h.vuh_unit_type == V3C_GVD && h.vuh_map_index == 0 && !h.vuh_auxiliary_video_flag;
  if (!geometry && h.vuh_unit_type != V3C_PVD) return;
  const Status st = video::decode_unit(u.unit, [&](const video::Picture& p) {
    out.push_back(video::owned_copy(p));
    return true;
  });
  EXPECT_TRUE(st.ok()) << st.describe();
}

}  // namespace v3c::test
