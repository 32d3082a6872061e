// Whether a whole stream carries every component its VPSs announce (the VPS semantics of
// ISO/IEC 23090-5: an atlas has its atlas sub-bitstream and one video sub-bitstream per
// component whose vps_*_video_present_flag is set; ISO/IEC 23090-29 adds the base-mesh
// sub-bitstream of each atlas, and the AC-displacement one where
// vps_ext_ac_displacement_present_flag is set).
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "v3c/parser/vps_store.hpp"
#include "v3c/syntax/v3c/v3c_unit_header.hpp"

namespace v3c {

// A sub-bitstream a VPS announces for one of its atlases: the unit type, with the attribute and
// map index for video; `what` and `flag` say it in words and name the VPS element that announces
// it.
struct AnnouncedComponent {
  uint8_t atlas_id = 0;
  uint8_t unit_type = 0;
  uint8_t attribute_index = 0;
  uint8_t map_index = 0;
  const char* what = "";
  const char* flag = "";
};

// Every component of every atlas of the VPS, atlas by atlas: the atlas sub-bitstream, the video
// sub-bitstreams (one per map where the maps are streams of their own), the packed video, the
// base mesh and the AC displacements.
std::vector<AnnouncedComponent> announced_components(const V3cParameterSet& vps);

class ComponentPresence {
 public:
  // A unit whose header was read (its payload may still have failed: it is there, broken).
  void saw(const V3cUnitHeader& h);
  bool saw_any_unit() const { return units_ > 0; }
  // One message per component announced by a VPS in `vps` and absent from every unit seen.
  std::vector<std::string> missing(const VpsStore& vps) const;

 private:
  // (vps id, atlas id, unit type, attribute index, map index)
  using Key = std::tuple<uint8_t, uint8_t, uint8_t, uint8_t, uint8_t>;
  std::set<Key> seen_;
  uint64_t units_ = 0;
};

}  // namespace v3c
