// What the patch data units of one atlas tile need from outside it.
#pragma once

#include "v3c/syntax/atlas/afps.hpp"
#include "v3c/syntax/atlas/asps.hpp"
#include "v3c/syntax/atlas/atlas_tile_header.hpp"

namespace v3c {

struct AtlasTileContext {
  const AtlasSequenceParameterSet& asps;
  const AtlasFrameParameterSet& afps;
  const AtlasTileHeader& ath;
  unsigned nal_unit_type = 0;
};

}  // namespace v3c
