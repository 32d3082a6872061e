// The conformance runner: each stream decoded in a process of its own (so that a crash, a hang or
// a leak of one stream is that stream's verdict, not the run's), at most `jobs` at once, each
// stopped after `timeout_seconds`; then judged against the suite.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "v3c/conformance/decoder_output.hpp"
#include "v3c/conformance/judge.hpp"
#include "v3c/conformance/suite.hpp"

namespace v3c::conformance {

// A decoder run inside the runner's child process (v3c's own): it decodes `stream`, writing any
// files into `out_dir`, and fills `out` (exit code, logs, unsupported components).
using InProcessDecoder =
    std::function<void(const std::filesystem::path& stream, const std::filesystem::path& out_dir,
                       const MeshRequest& meshes, DecoderOutput& out)>;

struct RunOptions {
  std::filesystem::path streams_dir;  // relative stream paths are under it
  // The decoder command template ({stream}, {outdir}, {name}, {stem} replaced, run by /bin/sh);
  // empty: `own`. A stream's own template wins over this one, and this one over the suite's.
  std::string decoder;
  InProcessDecoder own;
  unsigned jobs = 1;
  double timeout_seconds = 600;
  bool verify_sha256 = true;
  // The level limits of the stream's VPS checked on the decoder's logs, `fps` frames a second.
  bool level_checks = true;
  // The stream's own checks (no expected output needed): its parse is clean, and writing it
  // back gives its bytes.
  bool stream_checks = true;
  unsigned fps = 30;
  // Called in the runner's process as each stream ends, in the order they end.
  std::function<void(const StreamResult&, size_t done, size_t total)> progress;
};

// The results in the suite's order.
std::vector<StreamResult> run_suite(const Suite& suite, const RunOptions& options);

// The command template with its fields replaced, each shell-quoted.
std::string expand_command(const std::string& command_template, const std::filesystem::path& stream,
                           const std::filesystem::path& out_dir, const std::string& name);

}  // namespace v3c::conformance
