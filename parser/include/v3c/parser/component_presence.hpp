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
