// Zippering (ISO/IEC 23090-29, the post-reconstruction of the zippering SEI message), as the
// V-DMC test model v14 applies it to a frame's submeshes: each submesh's border vertices (on an
// edge of exactly one triangle) matched to border vertices of the other submeshes, within a
// distance the SEI message gives (method 1: one for the frame, or per submesh, per border point
// or per pair of submeshes) or as it signals them (method 2), then each matched pair moved to its
// mid-point. Distances are squared and rounded up, as in the model. Only positions change.
//
// Not applied (an error naming it): method 2's handling of unmatched levels of detail, and
// method 3 (cracks).
#pragma once

#include <cstdint>
#include <vector>

#include "v3c/decoder/mesh/mesh.hpp"
#include "v3c/syntax/sei/vdmc_sei.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::decoder {

// The border points matched at most (points of all submeshes times points of all submeshes),
// beyond which a frame's zippering is refused rather than run for hours.
inline constexpr uint64_t kMaxZipperingPairs = uint64_t{1} << 34;

// `submeshes`: the frame's reconstructed submeshes by base-mesh submesh index (an empty mesh
// where one was not decoded). `persisted`: the message is a persistent one of an earlier frame
// (the model does not carry its unmatched-LoD method over). Nothing happens with fewer than two
// submeshes.
[[nodiscard]] Status zipper(const Zippering& sei, bool persisted, std::vector<Mesh>& submeshes);

// The tool a message needs that is not applied yet, or an empty string.
std::string zippering_missing_tool(const Zippering& sei, bool persisted);

}  // namespace v3c::decoder
