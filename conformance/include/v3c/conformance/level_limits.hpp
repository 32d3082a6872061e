// Level limits checked on a decoder's conformance logs. V-DMC (ISO/IEC 23090-29 Annex A, Tables
// as the V-DMC test model v14.0's checker holds them): per frame the atlas frame
// size, attribute frame size, submeshes, geometry tiles, mesh patches, base-mesh vertices per
// submesh and displacements; per second (any `fps` consecutive frames) the submeshes, mesh
// patches, base-mesh vertices and displacements. V-PCC (ISO/IEC 23090-5 Annex A, Tables A-5 and
// A-6, as TMC2's checker holds them), on TMC2's atlas log: per frame the map count, attribute
// count and dimension, atlas size, tiles and projected, raw and EOM patches, per second the
// patches (the point counts need a V-PCC reconstruction).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "v3c/conformance/decoder_output.hpp"
#include "v3c/conformance/judge.hpp"

namespace v3c::conformance {

// What the first VPS of a stream signals; none when it has no VPS.
std::optional<StreamLevel> stream_level(std::span<const uint8_t> file);

// A check a limit: kind "level", component the log it is read from ("atlas", "basemesh",
// "ac_displacement"), key the value ("NumSubmeshes", "NumVertices per second"), expected "<= N
// (level L, Table A-x)", actual the largest value found; its frame the first frame that exceeds
// the limit, else the frame of the largest value. A level without a table is one failed check.
std::vector<CheckResult> level_checks(const StreamLevel& level, const std::vector<DecodedLog>& logs,
                                      unsigned fps);

}  // namespace v3c::conformance
