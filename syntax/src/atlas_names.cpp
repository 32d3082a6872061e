#include <array>

#include "v3c/syntax/atlas/atlas_tile_header.hpp"

namespace v3c {

const char* atlas_tile_type_name(uint64_t t) {
  static constexpr std::array<const char*, 6> kNames = {
      "P_TILE", "I_TILE", "SKIP_TILE", "P_TILE_ATTR", "I_TILE_ATTR", "SKIP_TILE_ATTR"};
  return t < kNames.size() ? kNames[t] : nullptr;
}

}  // namespace v3c
