#include "v3c/conformance/judge.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "v3c/conformance/level_limits.hpp"
#include "v3c/conformance/log_entries.hpp"

namespace v3c::conformance {
namespace {

using Key = std::tuple<std::string, std::optional<uint64_t>, std::string, std::string>;

Key key_of(const std::string& kind, std::optional<uint64_t> frame, const std::string& component,
           const std::string& key) {
  return {kind, frame, component, key};
}

std::string mesh_component(uint32_t atlas_id) { return atlas_component(atlas_id, "mesh"); }

// The decoding stages in the order they run: the first divergence is the earliest frame's
// earliest stage.
int stage(const std::string& kind) {
  static const std::vector<std::string> order = {
      "stream",     "exit_code",      "picture_log",  "atlas_log",
      "tile_log",   "hls_md5",        "basemesh_log", "ac_displacement_log",
      "mframe_log", "rec_mframe_log", "mesh",         "mesh_tolerance",
      "texture",    "level"};
  const auto it = std::find(order.begin(), order.end(), kind);
  return static_cast<int>(it - order.begin());
}

std::string describe(const CheckResult& c) {
  return fmt::format("{}{} {} {}: expected {}, got {}",
                     c.frame ? fmt::format("frame {}, ", *c.frame) : "", c.kind, c.component, c.key,
                     c.expected.empty() ? "nothing" : c.expected,
                     c.actual.empty() ? "nothing" : c.actual);
}

std::string first_line(const std::string& s) {
  const size_t end = s.find('\n');
  return s.substr(0, std::min(end, size_t{300}));
}

std::string number(double v) { return fmt::format("{:.9g}", v); }

// The checks of the tolerant comparison of a decoded mesh with its reference.
void tolerance_checks(const DecodedMesh& m, const Tolerance& t, std::vector<CheckResult>& out) {
  const std::string component = mesh_component(m.atlas_id);
  auto add = [&](const std::string& key, std::string expected, std::string actual, bool ok) {
    out.push_back({"mesh_tolerance", m.frame, component, key, std::move(expected),
                   std::move(actual), ok ? CheckVerdict::pass : CheckVerdict::fail});
  };
  if (!m.difference) {
    add("mesh", "a mesh", m.error.empty() ? "none" : m.error, false);
    return;
  }
  const MeshDifference& d = *m.difference;
  add("vertices", std::to_string(d.reference_vertices), std::to_string(d.vertices),
      d.vertices == d.reference_vertices);
  add("triangles", "the reference's", d.same_triangles ? "the reference's" : "different",
      d.same_triangles);
  add("texcoord_triangles", "the reference's",
      d.same_texcoord_triangles ? "the reference's" : "different", d.same_texcoord_triangles);
  add("max_position_error", "<= " + number(t.position),
      d.max_position_error ? number(*d.max_position_error) : "not comparable",
      d.max_position_error && *d.max_position_error <= t.position);
  add("max_texcoord_error", "<= " + number(t.texcoord),
      d.max_texcoord_error ? number(*d.max_texcoord_error) : "not comparable",
      d.max_texcoord_error && *d.max_texcoord_error <= t.texcoord);
}

}  // namespace

const char* word(CheckVerdict v) {
  switch (v) {
    case CheckVerdict::pass:
      return "pass";
    case CheckVerdict::fail:
      return "fail";
    case CheckVerdict::not_supported:
      return "not-supported";
    case CheckVerdict::untested:
      return "untested";
  }
  return "?";
}

const char* word(StreamVerdict v) {
  switch (v) {
    case StreamVerdict::pass:
      return "pass";
    case StreamVerdict::fail:
      return "fail";
    case StreamVerdict::error:
      return "error";
    case StreamVerdict::timeout:
      return "timeout";
    case StreamVerdict::not_supported:
      return "not-supported";
    case StreamVerdict::skipped:
      return "skipped";
    case StreamVerdict::expected_failure:
      return "expected-failure";
  }
  return "?";
}

bool acceptable(StreamVerdict v) {
  return v == StreamVerdict::pass || v == StreamVerdict::not_supported ||
         v == StreamVerdict::skipped || v == StreamVerdict::expected_failure;
}

StreamResult not_run(const SuiteStream& stream, StreamVerdict verdict, std::string reason) {
  StreamResult r;
  r.name = stream.name;
  r.path = stream.path;
  r.verdict = verdict;
  r.reason = std::move(reason);
  return r;
}

StreamResult judge(const SuiteStream& stream, const std::vector<ExpectedCheck>& expected,
                   DecoderOutput output, unsigned fps) {
  StreamResult r;
  r.name = stream.name;
  r.path = stream.path;
  auto finish = [&](StreamVerdict v, std::string reason) {
    r.verdict = v;
    r.reason = std::move(reason);
    if (v == StreamVerdict::fail && !stream.expected_failure.empty()) {
      r.verdict = StreamVerdict::expected_failure;
      r.reason += " (expected: " + stream.expected_failure + ")";
    }
    r.output = std::move(output);
    return std::move(r);
  };
  if (output.timed_out)
    return finish(StreamVerdict::timeout,
                  fmt::format("the decoder ran past {:.0f} s and was stopped", output.seconds));
  if (output.signal)
    return finish(StreamVerdict::error,
                  fmt::format("the decoder was ended by signal {}{}", *output.signal,
                              output.messages.empty() ? "" : ": " + first_line(output.messages)));
  const int code = output.exit_code.value_or(-1);

  if (stream.expect_error) {
    const bool code_ok = stream.expected_exit_code ? code == *stream.expected_exit_code : code != 0;
    const bool message_ok = stream.expected_message.empty() ||
                            output.messages.find(stream.expected_message) != std::string::npos;
    r.checks.push_back(
        {"exit_code", std::nullopt, "decoder", "exit_code",
         stream.expected_exit_code ? std::to_string(*stream.expected_exit_code) : "not 0",
         std::to_string(code), code_ok ? CheckVerdict::pass : CheckVerdict::fail});
    if (!stream.expected_message.empty())
      r.checks.push_back({"exit_code", std::nullopt, "decoder", "message", stream.expected_message,
                          first_line(output.messages),
                          message_ok ? CheckVerdict::pass : CheckVerdict::fail});
    for (const CheckResult& c : r.checks) (c.verdict == CheckVerdict::pass ? r.passed : r.failed)++;
    if (code_ok && message_ok) return finish(StreamVerdict::pass, "");
    return finish(StreamVerdict::fail, describe(code_ok ? r.checks.back() : r.checks.front()));
  }

  if (!stream.sha256.empty())
    r.checks.push_back(
        {"stream", std::nullopt, "file", "sha256", stream.sha256, output.stream_sha256,
         output.stream_sha256 == stream.sha256 ? CheckVerdict::pass : CheckVerdict::fail});

  // The stream's own checks: a clean parse (but for the errors it is known to have), and a
  // rewrite that gives its bytes.
  if (output.parse_errors) {
    std::vector<std::string> unknown;
    for (const std::string& error : output.parse_error_codes)
      if (std::find(stream.known_errors.begin(), stream.known_errors.end(), error) ==
          stream.known_errors.end())
        unknown.push_back(error);
    const bool clean =
        *output.parse_errors == 0 || (unknown.empty() && !output.parse_error_codes.empty());
    std::string actual =
        *output.parse_errors == 0
            ? "valid"
            : fmt::format("{} error{}: {}", *output.parse_errors,
                          *output.parse_errors == 1 ? "" : "s", output.first_parse_error);
    if (*output.parse_errors > 0 && clean) actual += " (known)";
    r.checks.push_back({"stream", std::nullopt, "file", "parse",
                        stream.known_errors.empty()
                            ? "valid"
                            : fmt::format("valid but for {}", fmt::join(stream.known_errors, ", ")),
                        actual, clean ? CheckVerdict::pass : CheckVerdict::fail});
  }
  if (!output.rewrite.empty())
    r.checks.push_back(
        {"stream", std::nullopt, "file", "rewrite", "byte for byte", output.rewrite,
         output.rewrite == "byte for byte" ? CheckVerdict::pass : CheckVerdict::fail});

  // The stream's hash SEI messages, each hash recomputed from its atlas frame.
  for (const HashSeiCheck& h : output.hash_sei)
    r.checks.push_back({"stream", h.frame, atlas_component(h.atlas_id, "hash_sei"),
                        h.unit + " " + h.type, h.signalled,
                        h.not_computed.empty() ? h.computed : "not computed: " + h.not_computed,
                        !h.not_computed.empty()     ? CheckVerdict::not_supported
                        : h.computed == h.signalled ? CheckVerdict::pass
                                                    : CheckVerdict::fail});

  // What the decoder gave, value by value.
  std::map<Key, std::string> actual;
  std::set<std::string> kinds_given;
  for (const DecodedLog& l : output.logs) {
    kinds_given.insert(l.kind);
    for (LogEntry& e : log_entries(l.kind, l.atlas_id, l.text))
      actual.emplace(key_of(e.kind, e.frame, e.component, e.key), std::move(e.value));
  }
  for (const DecodedMesh& m : output.meshes)
    for (const auto& [digits, hash] : m.rounded) {
      kinds_given.insert("mesh");
      actual.emplace(
          key_of("mesh", m.frame, mesh_component(m.atlas_id), fmt::format("rounded{}", digits)),
          hash);
    }
  for (const DecodedTexture& t : output.textures) {
    if (!t.error.empty()) continue;
    kinds_given.insert("texture");
    const std::string component = atlas_component(t.atlas_id, "texture");
    actual.emplace(key_of("texture", t.frame, component, "size"),
                   fmt::format("{}x{}", t.width, t.height));
    for (size_t k = 0; k < 3; ++k)
      actual.emplace(key_of("texture", t.frame, component, std::string(1, "RGB"[k])), t.planes[k]);
  }
  // Raw video pictures: the values of the picture log's lines of that picture. TMC2 hashes the
  // 8-bit samples of geometry and attribute pictures as 16-bit words.
  for (const DecodedPicture& p : output.pictures) {
    if (!p.error.empty()) continue;
    kinds_given.insert("picture_log");
    const std::string component = atlas_component(p.atlas_id, p.component);
    const bool words = output.vpcc && !p.planes_as_words.empty() &&
                       (p.component.starts_with("picture.geometry") ||
                        p.component.starts_with("picture.attribute"));
    const std::vector<std::string>& planes = words ? p.planes_as_words : p.planes;
    for (size_t k = 0; k < planes.size(); ++k)
      actual.emplace(key_of("picture_log", p.frame, component, fmt::format("MD5checksumChan{}", k)),
                     planes[k]);
    actual.emplace(key_of("picture_log", std::nullopt, component, "Width"),
                   std::to_string(p.width));
    actual.emplace(key_of("picture_log", std::nullopt, component, "Height"),
                   std::to_string(p.height));
  }
  const bool gave_logs = !output.logs.empty();

  std::set<Key> matched;
  std::set<std::string> kinds_expected;
  for (const ExpectedCheck& e : expected) {
    kinds_expected.insert(e.kind);
    CheckResult c{e.kind, e.frame, e.component, e.key, e.value, "", CheckVerdict::pass};
    const Key k = key_of(e.kind, e.frame, e.component, e.key);
    if (const auto it = actual.find(k); it != actual.end()) {
      matched.insert(k);
      c.actual = it->second;
      c.verdict = c.actual == c.expected ? CheckVerdict::pass : CheckVerdict::fail;
    } else if (e.kind == "mesh" || e.kind == "texture" ? !kinds_given.count(e.kind) : !gave_logs) {
      c.verdict = CheckVerdict::untested;
    } else if (!output.not_supported.empty() && !kinds_given.count(e.kind)) {
      c.verdict = CheckVerdict::not_supported;
    } else {
      c.verdict = CheckVerdict::fail;
    }
    r.checks.push_back(std::move(c));
  }
  // Values the decoder gave that the suite does not expect, in a log kind it has values of (a
  // frame too many, a second submesh). Mesh and texture files of frames the suite has no value
  // of are not judged (a suite may hold the reference's files of some frames only).
  for (const auto& [k, value] : actual)
    if (!matched.count(k) && kinds_expected.count(std::get<0>(k)) && std::get<0>(k) != "mesh" &&
        std::get<0>(k) != "texture")
      r.checks.push_back({std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k), "", value,
                          CheckVerdict::fail});
  if (stream.tolerance)
    for (const DecodedMesh& m : output.meshes) tolerance_checks(m, *stream.tolerance, r.checks);
  if (output.level && gave_logs) {
    std::vector<CheckResult> levels = level_checks(*output.level, output.logs, fps);
    r.checks.insert(r.checks.end(), levels.begin(), levels.end());
  }
  if (code != 0)
    r.checks.push_back(
        {"exit_code", std::nullopt, "decoder", "exit_code", "0", std::to_string(code),
         output.not_supported.empty() ? CheckVerdict::fail : CheckVerdict::not_supported});

  const CheckResult* first = nullptr;
  for (const CheckResult& c : r.checks) {
    switch (c.verdict) {
      case CheckVerdict::pass:
        ++r.passed;
        break;
      case CheckVerdict::fail:
        ++r.failed;
        break;
      case CheckVerdict::not_supported:
        ++r.not_supported;
        break;
      case CheckVerdict::untested:
        ++r.untested;
        break;
    }
    if (c.verdict != CheckVerdict::fail) continue;
    const auto rank = [](const CheckResult& x) {
      return std::tuple(x.frame.value_or(UINT64_MAX), stage(x.kind));
    };
    if (!first || rank(c) < rank(*first)) first = &c;
  }
  if (first) {
    std::string reason = describe(*first);
    if (first->kind == "exit_code" && !output.messages.empty())
      reason += ": " + first_line(output.messages);
    return finish(StreamVerdict::fail, reason);
  }
  if (r.not_supported)
    return finish(StreamVerdict::not_supported,
                  fmt::format("{}", fmt::join(output.not_supported, "; ")));
  const bool decoded_value_passed =
      std::any_of(r.checks.begin(), r.checks.end(), [](const CheckResult& c) {
        return c.verdict == CheckVerdict::pass && c.kind != "stream" && c.kind != "exit_code";
      });
  if (!decoded_value_passed)
    return finish(StreamVerdict::error,
                  expected.empty() && !stream.tolerance
                      ? "the suite has no expected value for this stream"
                      : "the decoder gave no log or mesh the suite has values for" +
                            (output.messages.empty() ? "" : ": " + first_line(output.messages)));
  return finish(StreamVerdict::pass, "");
}

}  // namespace v3c::conformance
