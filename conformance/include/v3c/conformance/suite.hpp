// A conformance suite manifest (docs/conformance-suite.schema.json, docs/conformance.md): the
// streams, what decoding each must give, and where those expected values came from.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "v3c/syntax/status.hpp"

namespace v3c::conformance {

// One expected value: of a conformance log (kind "<log kind>", as log_entries names it) or of a
// decoded mesh file (kind "mesh", key "rounded<N>": its rounded hash, docs/hashes.md).
struct ExpectedCheck {
  std::string kind;
  std::optional<uint64_t> frame;
  std::string component, key, value;
};

struct Tolerance {
  double position = 0;  // the largest position error allowed, in the mesh's units
  double texcoord = 0;  // the largest texture-coordinate error allowed
};

struct SuiteStream {
  std::string name;  // unique in the suite
  std::string path;  // relative to the streams directory
  std::string sha256;
  std::string profile, toolset, level;  // as the stream signals them (informational)
  // What the decoder must do: decode it, or fail on it (a negative stream) with this exit code
  // and/or a message containing this text.
  bool expect_error = false;
  std::optional<int> expected_exit_code;
  std::string expected_message;
  // The reference decoder's logs of the stream (a directory, relative to the streams
  // directory): every value in them is an expected check.
  std::string reference_logs;
  // Reference meshes (a directory of per-frame OBJ or PLY files named with their frame number),
  // compared with the decoded meshes within `tolerance`.
  std::string reference_meshes;
  std::optional<Tolerance> tolerance;
  std::vector<ExpectedCheck> checks;
  // Diagnostic codes of errors the stream is known to have (its encoder's non-conformance,
  // `source` says where that is documented): reported, but they do not fail its parse check.
  std::vector<std::string> known_errors;
  std::string skip;              // a reason: the stream is not run
  std::string expected_failure;  // a reason: a failure is expected, not counted
  std::string source;            // where the expected values came from
  std::string decoder;           // this stream's decoder command template, if not the suite's
};

struct Suite {
  std::string name, version, description;
  std::string decoder;  // the decoder command template; empty: v3c's own decoder
  std::vector<SuiteStream> streams;
};

// Reads a manifest; an error names the member that is wrong (`$.streams[3].sha256`).
Status read_suite(std::string_view json, Suite& out);
std::string suite_json(const Suite& suite);  // indented, members in the schema's order

// The paths of a stream's files: relative ones are under `streams_dir`.
std::filesystem::path resolve(const std::filesystem::path& streams_dir, const std::string& path);

}  // namespace v3c::conformance
