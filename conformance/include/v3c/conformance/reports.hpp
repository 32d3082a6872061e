// The conformance runner's reports of a suite's results: a terminal summary, JSON, JUnit XML and
// Markdown and HTML (docs/conformance.md, "Reports").
#pragma once

#include <string>
#include <vector>

#include "v3c/conformance/judge.hpp"

namespace v3c::conformance {

struct RunInfo {
  std::string suite, suite_version;
  std::string tool_version;  // "v3c 0.1.0"
  std::string command_line;
  std::string machine;  // host name, system, cores
  double seconds = 0;
};

// A line a stream: its verdict, name, counts and, where it is not a pass, the reason; then the
// totals.
std::string text_report(const std::vector<StreamResult>& results, const RunInfo& info);
// {"suite", "tool", "command_line", "machine", "seconds", "summary", "streams": [{"name",
// "path", "verdict", "reason", "seconds", "exit_code", "counts", "checks": [{"kind", "frame",
// "component", "key", "expected", "actual", "verdict"}]}]}
std::string json_report(const std::vector<StreamResult>& results, const RunInfo& info);
// One testcase a stream; a failure or error carries the first divergence.
std::string junit_report(const std::vector<StreamResult>& results, const RunInfo& info);
// A table of the streams, then the failures' details.
std::string markdown_report(const std::vector<StreamResult>& results, const RunInfo& info);
// One self-contained page (no request: a Content-Security-Policy forbids them): the streams'
// table, then a grid a stream of its checks, a row a kind and component, a column a frame, each
// cell coloured by its worst verdict; a click on a cell lists its checks. The JSON report's
// document is embedded and drawn by the page's script.
std::string html_report(const std::vector<StreamResult>& results, const RunInfo& info);

// How many streams have each verdict, in word(StreamVerdict) order.
std::string summary_line(const std::vector<StreamResult>& results);

}  // namespace v3c::conformance
