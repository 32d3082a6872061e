// A stream's verdict: what a decoder gave (DecoderOutput) against what the suite expects of it,
// value by value (docs/conformance.md, "Verdicts").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "v3c/conformance/decoder_output.hpp"
#include "v3c/conformance/suite.hpp"

namespace v3c::conformance {

enum class CheckVerdict {
  pass,
  fail,
  not_supported,  // the decoder gave no value of a component it says it cannot decode
  untested,       // the decoder gives nothing of this kind (no log at all, no mesh file at all)
};

struct CheckResult {
  // A log kind, "mesh" (rounded hashes), "mesh_tolerance", "level", "stream" or "exit_code".
  std::string kind;
  std::optional<uint64_t> frame;
  std::string component, key;
  std::string expected, actual;  // "" where there is none on that side
  CheckVerdict verdict = CheckVerdict::pass;
};

enum class StreamVerdict {
  pass,
  fail,
  error,             // the decoder gave nothing to check, or a suite file is missing
  timeout,           // it ran past the time allowed
  not_supported,     // nothing failed, but some component could not be decoded
  skipped,           // the suite says so
  expected_failure,  // it failed, and the suite expects it to
};

struct StreamResult {
  std::string name, path;
  StreamVerdict verdict = StreamVerdict::pass;
  std::string reason;  // the first divergence, or why it is not a pass
  std::vector<CheckResult> checks;
  size_t passed = 0, failed = 0, not_supported = 0, untested = 0;
  DecoderOutput output;
};

// `expected` is the stream's checks, its inline ones and those of its reference logs; the level
// limits are checked (level_limits.hpp) where the output has the stream's level and logs.
StreamResult judge(const SuiteStream& stream, const std::vector<ExpectedCheck>& expected,
                   DecoderOutput output, unsigned fps = 30);
// A stream not run: skipped, or an error before the decoder ran (a missing stream file).
StreamResult not_run(const SuiteStream& stream, StreamVerdict verdict, std::string reason);

const char* word(CheckVerdict v);
const char* word(StreamVerdict v);
// Whether the verdict lets the suite pass (exit status 0).
bool acceptable(StreamVerdict v);

}  // namespace v3c::conformance
