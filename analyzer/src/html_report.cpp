// The HTML report of `v3c stats --format html`: one self-contained page (docs/stats.md).
//
// The page is built from three parts: a header written here (the stream's totals, escaped for
// HTML), the stats document embedded as JSON in a <script type="application/json">, and an
// inline script (plain JS, no library) that draws the bar chart and the treemap as SVG and
// builds the sortable tables when the page loads. A Content-Security-Policy forbids every
// request, so nothing the page holds can reach the network.
//
// Escaping: HTML text and attributes escape & < > " ' and '/'; the JSON blob escapes < > & and
// '/' as JSON \u escapes (and \/), so nothing in it can close the script element, and no "//"
// appears anywhere in the page (the tests check for that literally). The script uses no "//"
// either: no line comments, and the SVG namespace comes from the <svg> elements the HTML parser
// made, not from a URL string.

#include "v3c/analyzer/html_report.hpp"
#include "v3c/analyzer/stats_output.hpp"
#include "v3c/syntax/sinks/html_text.hpp"

#include "report_assets.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace v3c::analyzer {
namespace {

using Json = nlohmann::ordered_json;
using html::html_escape;
using html::script_json;

std::string dump_text(const Json& v) {
  return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string group_digits(uint64_t v) {
  std::string digits = std::to_string(v);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

// A number of the document for the header: integers with thousands separators, "n/a" otherwise.
std::string number_text(const Json* v) {
  if (v == nullptr || !v->is_number()) return "n/a";
  if (v->is_number_unsigned()) return group_digits(v->get<uint64_t>());
  if (v->is_number_integer()) {
    const int64_t i = v->get<int64_t>();
    if (i >= 0) return group_digits(static_cast<uint64_t>(i));
    std::string negative = "-";  // not "-" + string: GCC 12 -O3 warns -Wrestrict on that
    negative += group_digits(static_cast<uint64_t>(-(i + 1)) + 1);
    return negative;
  }
  return html_escape(dump_text(*v));
}

double number_value(const Json* v) {
  return v != nullptr && v->is_number() ? v->get<double>() : 0.0;
}

const Json* member(const Json& doc, const char* key) {
  if (!doc.is_object()) return nullptr;
  const auto it = doc.find(key);
  return it == doc.end() ? nullptr : &*it;
}

// The stream's name: file.name.
std::string stream_name(const Json& doc) {
  const Json* file = member(doc, "file");
  const Json* name = file != nullptr && file->is_object() ? member(*file, "name") : nullptr;
  return name != nullptr && name->is_string() ? name->get<std::string>() : std::string();
}

// A count of the document: a non-negative integer, else 0.
uint64_t count_value(const Json* v) {
  if (v == nullptr || !v->is_number_integer()) return 0;
  if (v->is_number_unsigned()) return v->get<uint64_t>();
  const int64_t i = v->get<int64_t>();
  return i > 0 ? static_cast<uint64_t>(i) : 0;
}

bool non_empty_array(const Json* v) { return v != nullptr && v->is_array() && !v->empty(); }

std::string share_text(double part, double whole) {
  if (!(whole > 0.0)) return "";
  const double p = 100.0 * part / whole;
  char buf[32];
  std::snprintf(buf, sizeof buf, p >= 10.0 ? "%.1f%%" : "%.2f%%", p);
  return buf;
}

void summary_item(std::string& out, const std::string& label, const std::string& value,
                  const char* cls = nullptr) {
  out += "<div";
  if (cls != nullptr) {
    out += " class=\"";
    out += cls;
    out += '"';
  }
  out += "><dt>" + label + "</dt><dd>" + value + "</dd></div>\n";
}

std::string header_html(const Json& doc) {
  std::string out;
  const std::string file_name = stream_name(doc);
  out += "<header>\n<h1>Where the bits go: <span class=\"file\">" +
         (file_name.empty() ? std::string("(unnamed stream)") : html_escape(file_name)) +
         "</span></h1>\n";
  if (!doc.is_object()) {
    out +=
        "<p class=\"warn\" id=\"not-stats\">This is not a v3c stats document (a JSON object "
        "is expected; see docs&#47;stats.md).</p>\n</header>\n";
    return out;
  }
  const Json* version = member(doc, "schema_version");
  if (version == nullptr || !version->is_number_integer() ||
      version->get<int64_t>() != kStatsSchemaVersion) {
    out += "<p class=\"warn\">schema_version " +
           (version ? html_escape(dump_text(*version)) : "missing") +
           fmt::format(
               ": this report was written for version {}; what it does not know is left "
               "out.</p>\n",
               kStatsSchemaVersion);
  }
  const double total = number_value(member(doc, "total_bits"));
  out += "<dl class=\"summary\">\n";
  const Json* file = member(doc, "file");
  const Json* bytes = file != nullptr && file->is_object() ? member(*file, "size") : nullptr;
  summary_item(out, "file size", number_text(bytes) + " bytes");
  summary_item(out, "total bits", number_text(member(doc, "total_bits")));
  const Json* unparsed = member(doc, "unparsed_bits");
  if (unparsed != nullptr && unparsed->is_number() && unparsed->get<double>() > 0.0) {
    summary_item(out, "unparsed bits", number_text(unparsed), "warn");
  }
  // V3C units: the units array when present, else the sum over the unit types.
  const Json* units = member(doc, "units");
  const Json* by_unit = member(doc, "by_unit_type");
  if (units != nullptr && units->is_array()) {
    summary_item(out, "V3C units", group_digits(units->size()));
  } else if (by_unit != nullptr && by_unit->is_object()) {
    uint64_t n = 0;
    for (const auto& row : *by_unit) {
      n += count_value(member(row, "units"));
    }
    summary_item(out, "V3C units", group_digits(n));
  }
  if (by_unit != nullptr && by_unit->is_object()) {
    summary_item(out, "unit types", group_digits(by_unit->size()));
  }
  const Json* by_nal = member(doc, "by_nal_unit_type");
  if (by_nal != nullptr && by_nal->is_array()) {
    uint64_t n = 0;
    for (const auto& row : *by_nal) {
      n += count_value(member(row, "count"));
    }
    summary_item(out, "NAL units", group_digits(n));
  }
  const Json* frames = member(doc, "frames");
  summary_item(out, "frames",
               frames != nullptr && frames->is_array() ? group_digits(frames->size()) : "0");
  const Json* pictures = member(doc, "pictures");
  if (pictures != nullptr && pictures->is_array()) {
    summary_item(out, "video pictures", group_digits(pictures->size()));
  }
  const Json* non_frame = member(doc, "non_frame_bits");
  if (non_frame != nullptr && non_frame->is_number()) {
    const std::string share = share_text(non_frame->get<double>(), total);
    summary_item(out, "non-frame bits",
                 number_text(non_frame) + (share.empty() ? "" : " (" + share + ")"));
  }
  const Json* components = member(doc, "components");
  if (components != nullptr && components->is_array() && !components->empty()) {
    std::string list;
    for (const auto& c : *components) {
      if (!c.is_string()) continue;
      if (!list.empty()) list += ", ";
      list += html_escape(c.get<std::string>());
    }
    summary_item(out, "components", list);
  }
  out += "</dl>\n</header>\n";
  return out;
}

constexpr const char* kCsp =
    "default-src 'none'; style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:";

// kCss and kJs: report.css and report.js, embedded at build time (report_assets.hpp).

}  // namespace

std::string html_report(const Json& stats) {
  const std::string file_name = stream_name(stats);
  const bool has_frames = non_empty_array(member(stats, "frames"));
  const Json* tree = member(stats, "tree");
  const bool has_tree = tree != nullptr && tree->is_object();

  std::string out;
  out +=
      "<!DOCTYPE html>\n<html lang=\"en\" data-report=\"loading\">\n<head>\n<meta "
      "charset=\"utf-8\">\n";
  out += "<meta http-equiv=\"Content-Security-Policy\" content=\"";
  out += kCsp;
  out += "\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<meta name=\"generator\" content=\"v3c stats\">\n";
  out +=
      "<title>v3c stats: " + (file_name.empty() ? std::string("report") : html_escape(file_name)) +
      "</title>\n<style>";
  out += kCss;
  out += "</style>\n</head>\n<body>\n";
  out += header_html(stats);
  out += "<main>\n<nav id=\"report-nav\">";
  if (has_frames) out += "<a href=\"#sec-bars\">bits per frame</a>";
  if (has_tree) out += "<a href=\"#sec-treemap\">roll-up treemap</a>";
  out += "</nav>\n<p id=\"report-error\" hidden></p>\n";
  out +=
      "<noscript><p class=\"warn\">The charts and tables of this report are drawn by its inline "
      "script: enable JavaScript to see them.</p></noscript>\n";

  out += "<section id=\"sec-bars\">\n<h2>Bits per frame, by component</h2>\n";
  if (has_frames) {
    out +=
        "<svg id=\"bar-chart\" class=\"chart\" role=\"img\" aria-label=\"stacked bar chart of the "
        "bits per frame by component\"></svg>\n<ul id=\"bar-legend\" class=\"legend\"></ul>\n";
  } else {
    out += "<p class=\"note\" id=\"no-frames\">This stream has no frames: no bar chart.</p>\n";
  }
  out += "</section>\n";

  out +=
      "<section id=\"sec-treemap\">\n<h2>Roll-up: unit type, NAL unit type, structure, "
      "element</h2>\n";
  if (has_tree) {
    out +=
        "<p class=\"note\">Areas are bits. Click a box to zoom in, the background or a name in the "
        "path to zoom out; hover for the path, bits and share.</p>\n<div "
        "id=\"treemap-path\"></div>\n"
        "<svg id=\"treemap\" class=\"chart\" role=\"img\" aria-label=\"treemap of the bits by unit "
        "type, NAL unit type, structure and element\"></svg>\n";
  } else {
    out += "<p class=\"note\" id=\"no-tree\">This document has no roll-up tree: no treemap.</p>\n";
  }
  out += "</section>\n<div id=\"tables\"></div>\n</main>\n";
  out +=
      "<footer>Written by v3c stats (schema version 1, docs&#47;stats.md). A single file: no "
      "request is made, everything is in this page.</footer>\n";
  out += "<script type=\"application/json\" id=\"v3c-stats\">";
  out += script_json(stats);
  out += "</script>\n<script>";
  out += kJs;
  out += "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace v3c::analyzer
