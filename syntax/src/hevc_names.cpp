#include <array>
#include <cstdint>

#include "v3c/syntax/video/hevc_profile_tier_level.hpp"

namespace v3c::names {

namespace {
// H.265 A.3.1 to A.3.7, G.11, H.11 and I.11, by profile_idc.
constexpr std::array<const char*, 12> kHevcProfiles = {
    nullptr,
    "Main",
    "Main 10",
    "Main Still Picture",
    "Format Range Extensions",
    "High Throughput",
    "Multiview Main",
    "Scalable Main",
    "3D Main",
    "Screen Content Coding Extensions",
    "Scalable Format Range Extensions",
    "High Throughput Screen Content Coding Extensions"};
}  // namespace

const char* hevc_profile(uint64_t profile_idc) {
  return profile_idc < kHevcProfiles.size() ? kHevcProfiles[profile_idc] : nullptr;
}

}  // namespace v3c::names
