// The failure of a decoding process: its message, with no syntax structure or bit position (a
// stream that parses but cannot be decoded). With a stage, the message begins with its name.
#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

// The stages whose messages say their name.
namespace stage {
inline constexpr std::string_view displacements = "displacements";
inline constexpr std::string_view draco = "Draco";
inline constexpr std::string_view edgebreaker = "MPEG Edgebreaker";
inline constexpr std::string_view lifting = "inverse lifting";
inline constexpr std::string_view motion = "motion";
inline constexpr std::string_view packed_video = "packed video";
inline constexpr std::string_view subdivision = "subdivision";
inline constexpr std::string_view texcoord_projection = "texture coordinates by projection";
inline constexpr std::string_view zippering = "zippering";
}  // namespace stage

inline Status failure(std::string what) { return Status(Error{std::move(what), "", 0}); }

inline Status failure(std::string_view stage_name, const std::string& what) {
  return failure(std::string(stage_name) + ": " + what);
}

}  // namespace v3c::decoder
