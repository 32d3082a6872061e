#include "v3c/conformance/reports.hpp"

#include "conform_assets.hpp"
#include "v3c/syntax/sinks/html_text.hpp"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>

namespace v3c::conformance {
namespace {

using Json = nlohmann::ordered_json;

constexpr StreamVerdict kAll[] = {StreamVerdict::pass,
                                  StreamVerdict::fail,
                                  StreamVerdict::error,
                                  StreamVerdict::timeout,
                                  StreamVerdict::not_supported,
                                  StreamVerdict::skipped,
                                  StreamVerdict::expected_failure};

std::string xml(const std::string& s) { return html::html_escape(s); }

std::string markdown_cell(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

std::string counts(const StreamResult& r) {
  std::string s = fmt::format("{} checks passed", r.passed);
  if (r.failed) s += fmt::format(", {} failed", r.failed);
  if (r.not_supported) s += fmt::format(", {} not supported", r.not_supported);
  if (r.untested) s += fmt::format(", {} untested", r.untested);
  return s;
}

}  // namespace

std::string summary_line(const std::vector<StreamResult>& results) {
  std::map<StreamVerdict, size_t> n;
  for (const StreamResult& r : results) ++n[r.verdict];
  std::vector<std::string> parts;
  for (StreamVerdict v : kAll)
    if (n[v]) parts.push_back(fmt::format("{} {}", n[v], word(v)));
  return fmt::format("{} stream{}: {}", results.size(), results.size() == 1 ? "" : "s",
                     parts.empty() ? "none run" : fmt::format("{}", fmt::join(parts, ", ")));
}

std::string text_report(const std::vector<StreamResult>& results, const RunInfo& info) {
  std::string out;
  for (const StreamResult& r : results) {
    out += fmt::format("{:<16} {} ({}{})", word(r.verdict), r.name, counts(r),
                       r.output.seconds > 0 ? fmt::format(", {:.2f} s", r.output.seconds) : "");
    if (!r.reason.empty()) out += ": " + r.reason;
    out += "\n";
  }
  out += fmt::format("{}{}\n", info.suite.empty() ? "" : info.suite + ": ", summary_line(results));
  return out;
}

namespace {

Json report_document(const std::vector<StreamResult>& results, const RunInfo& info) {
  Json j;
  j["suite"] = info.suite;
  if (!info.suite_version.empty()) j["suite_version"] = info.suite_version;
  j["tool"] = info.tool_version;
  j["command_line"] = info.command_line;
  j["machine"] = info.machine;
  j["seconds"] = info.seconds;
  Json summary = Json::object();
  for (StreamVerdict v : kAll) summary[word(v)] = 0;
  for (const StreamResult& r : results)
    summary[word(r.verdict)] = summary[word(r.verdict)].get<int>() + 1;
  j["summary"] = summary;
  j["streams"] = Json::array();
  for (const StreamResult& r : results) {
    Json s;
    s["name"] = r.name;
    s["path"] = r.path;
    s["verdict"] = word(r.verdict);
    s["reason"] = r.reason;
    s["seconds"] = r.output.seconds;
    if (r.output.exit_code) s["exit_code"] = *r.output.exit_code;
    s["counts"] = {{"pass", r.passed},
                   {"fail", r.failed},
                   {"not-supported", r.not_supported},
                   {"untested", r.untested}};
    if (!r.output.not_supported.empty()) s["not_supported"] = r.output.not_supported;
    s["messages"] = r.output.messages;
    s["checks"] = Json::array();
    for (const CheckResult& c : r.checks) {
      Json k;
      k["kind"] = c.kind;
      k["frame"] = c.frame ? Json(*c.frame) : Json(nullptr);
      k["component"] = c.component;
      k["key"] = c.key;
      k["expected"] = c.expected;
      k["actual"] = c.actual;
      k["verdict"] = word(c.verdict);
      s["checks"].push_back(std::move(k));
    }
    j["streams"].push_back(std::move(s));
  }
  return j;
}

constexpr const char* kCsp =
    "default-src 'none'; style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:";

}  // namespace

std::string json_report(const std::vector<StreamResult>& results, const RunInfo& info) {
  return report_document(results, info).dump(2) + "\n";
}

std::string html_report(const std::vector<StreamResult>& results, const RunInfo& info) {
  using html::html_escape;
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\" data-report=\"loading\">\n<head>\n<meta "
      "charset=\"utf-8\">\n<meta http-equiv=\"Content-Security-Policy\" content=\"";
  out += kCsp;
  out += "\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<meta name=\"generator\" content=\"v3c conform\">\n<title>v3c conform: " +
         html_escape(info.suite) + "</title>\n<style>";
  out += kConformCss;
  out += "</style>\n</head>\n<body>\n<header>\n<h1>Conformance: " + html_escape(info.suite) +
         "</h1>\n";
  out += "<p class=\"meta\">" + html_escape(info.tool_version) + " on " +
         html_escape(info.machine) + ", " + fmt::format("{:.1f}", info.seconds) + " s: <code>" +
         html_escape(info.command_line) + "</code></p>\n<ul class=\"summary\" id=\"summary\">";
  std::map<StreamVerdict, size_t> n;
  for (const StreamResult& r : results) ++n[r.verdict];
  for (StreamVerdict v : kAll)
    if (n[v])
      out += fmt::format("<li><span class=\"badge v-{0}\">{0}</span> {1}</li>", word(v), n[v]);
  out += "</ul>\n</header>\n<main>\n<p id=\"report-error\" hidden></p>\n";
  out +=
      "<noscript><p>The tables and grids of this report are drawn by its inline script: enable "
      "JavaScript to see them.</p></noscript>\n";
  out +=
      "<table id=\"overview\"><thead><tr><th>stream</th><th>verdict</th><th>passed</th>"
      "<th>failed</th><th>not supported</th><th>untested</th><th>seconds</th><th>reason</th>"
      "</tr></thead><tbody></tbody></table>\n";
  out +=
      "<ul class=\"legend\"><li><span class=\"cell-key v-pass\"></span>pass</li><li><span "
      "class=\"cell-key v-fail\"></span>fail</li><li><span class=\"cell-key "
      "v-not-supported\"></span>not supported</li><li><span class=\"cell-key "
      "v-untested\"></span>untested</li></ul>\n<p class=\"note\">Each grid is a stream: a row a "
      "log kind and component, a column a frame (\"stream\": values of no frame); a cell has the "
      "colour of its worst check. Click a cell for its checks.</p>\n";
  out += "<div id=\"streams\"></div>\n</main>\n<div id=\"details\" hidden></div>\n";
  out +=
      "<footer>Written by v3c conform (docs&#47;conformance.md). A single file: no request is "
      "made, everything is in this page.</footer>\n";
  out += "<script type=\"application/json\" id=\"v3c-conformance\">";
  out += html::script_json(report_document(results, info));
  out += "</script>\n<script>";
  out += kConformJs;
  out += "</script>\n</body>\n</html>\n";
  return out;
}

std::string junit_report(const std::vector<StreamResult>& results, const RunInfo& info) {
  size_t failures = 0, errors = 0, skipped = 0;
  for (const StreamResult& r : results) {
    failures += r.verdict == StreamVerdict::fail;
    errors += r.verdict == StreamVerdict::error || r.verdict == StreamVerdict::timeout;
    skipped += r.verdict == StreamVerdict::skipped || r.verdict == StreamVerdict::not_supported;
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<testsuites name=\"{0}\" tests=\"{1}\" failures=\"{2}\" errors=\"{3}\" skipped=\"{4}\" "
      "time=\"{5:.3f}\">\n  <testsuite name=\"{0}\" tests=\"{1}\" failures=\"{2}\" errors=\"{3}\" "
      "skipped=\"{4}\" time=\"{5:.3f}\">\n",
      xml(info.suite), results.size(), failures, errors, skipped, info.seconds);
  for (const StreamResult& r : results) {
    out += fmt::format("    <testcase classname=\"{}\" name=\"{}\" time=\"{:.3f}\"",
                       xml(info.suite), xml(r.name), r.output.seconds);
    const std::string message = xml(r.reason);
    switch (r.verdict) {
      case StreamVerdict::pass:
      case StreamVerdict::expected_failure:
        out += "/>\n";
        continue;
      case StreamVerdict::fail:
        out += fmt::format(">\n      <failure message=\"{}\" type=\"fail\">{}</failure>\n", message,
                           xml(counts(r)));
        break;
      case StreamVerdict::error:
      case StreamVerdict::timeout:
        out +=
            fmt::format(">\n      <error message=\"{}\" type=\"{}\"/>\n", message, word(r.verdict));
        break;
      case StreamVerdict::not_supported:
      case StreamVerdict::skipped:
        out += fmt::format(">\n      <skipped message=\"{}: {}\"/>\n", word(r.verdict), message);
        break;
    }
    if (!r.output.messages.empty())
      out += fmt::format("      <system-err>{}</system-err>\n",
                         html::html_escape(r.output.messages, true));
    out += "    </testcase>\n";
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

std::string markdown_report(const std::vector<StreamResult>& results, const RunInfo& info) {
  std::string out =
      fmt::format("# Conformance: {}\n\n{}\n\n", markdown_cell(info.suite), summary_line(results));
  out += fmt::format("{} on {}, {:.1f} s: `{}`\n\n", info.tool_version, info.machine, info.seconds,
                     info.command_line);
  out += "| stream | verdict | passed | failed | not supported | untested | seconds | reason |\n";
  out += "|---|---|---:|---:|---:|---:|---:|---|\n";
  for (const StreamResult& r : results)
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {:.2f} | {} |\n", markdown_cell(r.name),
                       word(r.verdict), r.passed, r.failed, r.not_supported, r.untested,
                       r.output.seconds, markdown_cell(r.reason));
  bool heading = false;
  for (const StreamResult& r : results) {
    if (r.failed == 0) continue;
    if (!heading) out += "\n## Failed checks\n";
    heading = true;
    out += fmt::format(
        "\n### {}\n\n| frame | kind | component | key | expected | actual |\n"
        "|---:|---|---|---|---|---|\n",
        markdown_cell(r.name));
    size_t shown = 0;
    for (const CheckResult& c : r.checks) {
      if (c.verdict != CheckVerdict::fail) continue;
      if (++shown > 50) {
        out += fmt::format("\n{} more failed checks: see the JSON report.\n", r.failed - 50);
        break;
      }
      out +=
          fmt::format("| {} | {} | {} | {} | {} | {} |\n", c.frame ? std::to_string(*c.frame) : "",
                      markdown_cell(c.kind), markdown_cell(c.component), markdown_cell(c.key),
                      markdown_cell(c.expected), markdown_cell(c.actual));
    }
  }
  return out;
}

}  // namespace v3c::conformance
