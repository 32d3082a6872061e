#include "v3c/parser/stream_check.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "v3c/parser/stream_parser.hpp"
#include "v3c/parser/stream_writer.hpp"
#include "v3c/syntax/sinks/stats_sink.hpp"

namespace v3c {
namespace {

StreamFinding finding_of(const Error& e, const char* code) {
  return {"error", code, e.message, e.path, e.bit};
}

}  // namespace

StreamValidity check_stream(InputFile& input, const Limits& limits, bool list_warnings,
                            size_t max_listed) {
  StreamValidity v;
  DiagnosticCollector diags;
  std::vector<StreamFinding> failures;
  StreamParser parser(input.data(), ParseOptions{.depth = Depth::full, .limits = limits}, &diags);
  Status fatal = parser.read_header();
  SampleStreamV3cUnit unit;
  while (fatal.ok() && parser.next(unit, fatal)) {
    if (!fatal.ok()) break;
    ++v.units;
    if (!unit.payload_status.ok()) {
      v.complete = false;
      ++v.errors;
      if (failures.size() < max_listed)
        failures.push_back(finding_of(unit.payload_status.error(), "unit-failed"));
    }
    input.release_before(parser.position());
  }
  if (!fatal.ok()) {
    v.complete = false;
    ++v.errors;
    failures.push_back(finding_of(fatal.error(), "stream-failed"));
  }
  v.errors += diags.count(Severity::error);
  v.warnings = diags.count(Severity::warning);
  // In file order: the diagnostics and the failures, each list already in that order.
  std::vector<StreamFinding> all = failures;
  for (const Diagnostic& d : diags.kept())
    if (d.severity == Severity::error || (list_warnings && d.severity == Severity::warning))
      all.push_back({to_string(d.severity), d.code, d.message, d.path, d.bit});
  std::stable_sort(all.begin(), all.end(),
                   [](const StreamFinding& a, const StreamFinding& b) { return a.bit < b.bit; });
  if (all.size() > max_listed) all.resize(max_listed);
  v.listed = std::move(all);
  return v;
}

Status write_back(InputFile& input, std::FILE* out, const Limits& limits, const UnitEdit& edit) {
  StreamParser parser(input.data(), ParseOptions{.depth = Depth::full, .limits = limits});
  StreamWriter writer(out);
  Status st = parser.read_header();
  if (st.ok()) st = writer.write_header(parser.header());
  SampleStreamV3cUnit unit;
  while (st.ok() && parser.next(unit, st)) {
    if (!st.ok()) break;
    if (!unit.payload_status.ok()) return unit.payload_status;
    if (edit) TRY(edit(unit));
    st = writer.write_unit(unit);
    input.release_before(parser.position());
  }
  return st;
}

std::optional<uint64_t> rewrite_difference(InputFile& input, const Limits& limits,
                                           std::string& error) {
  char* buffer = nullptr;
  size_t size = 0;
  std::FILE* out = ::open_memstream(&buffer, &size);
  if (!out) {
    error = "cannot open a memory stream";
    return 0;
  }
  const Status st = write_back(input, out, limits);
  std::fclose(out);
  const std::unique_ptr<char, decltype(&std::free)> owned(buffer, &std::free);
  if (!st.ok()) {
    error = st.describe();
    return 0;
  }
  const auto original = input.data();
  const size_t common = std::min(size, original.size());
  for (size_t i = 0; i < common; ++i)
    if (static_cast<uint8_t>(buffer[i]) != original[i]) return i;
  if (size != original.size()) return common;
  return std::nullopt;
}

}  // namespace v3c
