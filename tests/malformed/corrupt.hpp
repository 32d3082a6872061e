// The corruptions of the malformed-stream corpus (tests/malformed/cases.json), applied to a copy
// of a real stream at test time, and the positions ("anchors") the cases name, resolved against
// a stream layout found by the test itself.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "malformed/layout.hpp"

namespace v3c::malformed {

using Json = nlohmann::ordered_json;

// An anchor: {"unit": K, "nal": N, "field": "size"|"header"|"payload", "byte": B, "bit": b}.
// "unit" absent: byte B of the file. "nal" absent: unit K itself. "field" defaults to "header";
// "payload" is the byte after the 4-byte V3C unit header, or after the NAL unit header (2
// bytes). The result is an absolute bit position: 8 * (base + B) + b.
uint64_t resolve_bit(const Json& anchor, const StreamLayout& layout);

// Applies one corruption (see docs/malformed.md for the operations) to `data`. Returns an
// empty string, or why the corruption cannot be applied to this stream.
std::string apply(const Json& op, const StreamLayout& layout, std::vector<uint8_t>& data);

}  // namespace v3c::malformed
