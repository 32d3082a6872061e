// The inputs of the syntax-level fuzz targets and the checks they make, shared by the targets
// (each a small file) and compiled once.
#pragma once

#include <cstdint>
#include <span>

#include "v3c/syntax/v3c/v3c_parameter_set.hpp"

namespace v3c::fuzz {

// The bundled example stream (streams/example/example.v3c, embedded at build time) and its VPS:
// the context of the targets that take the payload of one unit.
std::span<const uint8_t> example_stream();
const V3cParameterSet& example_vps();

// True for one input in eight, by a hash of its size and first 64 bytes: where a target runs
// costly code that does the same whatever the input (making a JSON tree, an HTML report).
bool one_in_eight(std::span<const uint8_t> input);

// A V3C sample stream through the Reader with every sink attached; each unit that parses with
// no error diagnostic is written back through the Writer and must give its bytes back.
void v3c_stream(std::span<const uint8_t> input);

// The NAL sample stream that is the payload of one V3C_AD, V3C_CAD, V3C_BMD or V3C_ADD unit of
// atlas 0, with no parameter sets received before; the same rewrite check.
void nal_sample_stream(std::span<const uint8_t> input, uint8_t unit_type);

// A mesh-codec payload of bmsps_intra_mesh_codec_id `codec_id`; the same rewrite check.
void mesh_codec(std::span<const uint8_t> input, uint64_t codec_id);

// Reports a Writer output that differs from its input, then aborts (a finding).
[[noreturn]] void rewrite_differs(const char* what, uint64_t byte, const char* why);

// Reports a broken invariant of a target ("<target>: <what>"), then aborts (a finding).
[[noreturn]] void invariant_broken(const char* target, const char* what);

}  // namespace v3c::fuzz
