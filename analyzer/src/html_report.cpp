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

#include <cstdint>
#include <cstdio>
#include <string>

namespace v3c::analyzer {
namespace {

using Json = nlohmann::ordered_json;

// Replaces invalid UTF-8 with U+FFFD (through nlohmann's dump, which does exactly that).
std::string valid_utf8(const std::string& s) {
  const Json j = s;
  return Json::parse(j.dump(-1, ' ', false, Json::error_handler_t::replace)).get<std::string>();
}

std::string dump_text(const Json& v) {
  return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// Text for HTML content and attribute values.
std::string html_escape(const std::string& raw) {
  const std::string s = valid_utf8(raw);
  std::string out;
  out.reserve(s.size() + 16);
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      case '/':
        out += "&#47;";
        break;
      case '\t':
      case '\n':
        out += ' ';
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          out += "\xEF\xBF\xBD";  // U+FFFD for control characters
        } else {
          out += c;
        }
    }
  }
  return out;
}

// The document as JSON that can sit inside a <script> element: '<', '>', '&' and '/' only ever
// occur inside JSON strings, where their escaped forms mean the same.
std::string script_json(const Json& doc) {
  const std::string s = doc.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::string out;
  out.reserve(s.size() + s.size() / 16);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else if (c == '/') {
      out += "\\/";
    } else if (c == '\xE2' && i + 2 < s.size() && s[i + 1] == '\x80' &&
               (s[i + 2] == '\xA8' || s[i + 2] == '\xA9')) {
      out += s[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";  // line/paragraph separators
      i += 2;
    } else {
      out += c;
    }
  }
  return out;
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
  const Json* file = member(doc, "file");
  const std::string file_name =
      file != nullptr && file->is_string() ? file->get<std::string>() : std::string();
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
  if (version == nullptr || !version->is_number_integer() || version->get<int64_t>() != 1) {
    out += "<p class=\"warn\">schema_version " +
           (version ? html_escape(dump_text(*version)) : "missing") +
           ": this report was written for version 1; what it does not know is left out.</p>\n";
  }
  const double total = number_value(member(doc, "total_bits"));
  out += "<dl class=\"summary\">\n";
  const Json* bytes = member(doc, "file_bytes");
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

constexpr const char* kCss = R"css(
:root { --fg: #1d2433; --muted: #5b6475; --line: #d8dce3; --head: #f1f3f7; --accent: #2f6db5;
  --warn: #a4430b; }
* { box-sizing: border-box; }
body { margin: 0; color: var(--fg); background: #fff;
  font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif; }
header, main { max-width: 1320px; margin: 0 auto; padding: 0 20px; }
h1 { font-size: 21px; margin: 18px 0 8px; font-weight: 600; overflow-wrap: anywhere; }
h1 .file, .mono { font-family: ui-monospace, "DejaVu Sans Mono", Menlo, Consolas, monospace; }
h2 { font-size: 17px; margin: 28px 0 6px; font-weight: 600; }
.summary { display: flex; flex-wrap: wrap; gap: 8px; margin: 8px 0 4px; }
.summary div { border: 1px solid var(--line); border-radius: 6px; padding: 4px 10px; min-width: 110px; }
.summary dt { color: var(--muted); font-size: 12px; }
.summary dd { margin: 0; font-variant-numeric: tabular-nums; font-weight: 600; }
.warn, .summary .warn dd { color: var(--warn); }
.note { color: var(--muted); }
#report-nav { margin: 10px 0 0; font-size: 13px; }
#report-nav a { color: var(--accent); margin-right: 12px; text-decoration: none; }
#report-nav a:hover { text-decoration: underline; }
#report-error { color: #fff; background: #b3261e; padding: 8px 12px; border-radius: 6px; white-space: pre-wrap; }
svg.chart { display: block; width: 100%; height: auto; font-size: 11px; user-select: none; }
svg.chart text { fill: var(--fg); }
.axis line.grid { stroke: #e7e9ee; }
.axis line.baseline, .axis line.tick { stroke: #8a93a3; }
.axis-label { fill: var(--muted); }
.bar-bg { fill: transparent; }
.bar:hover .bar-bg { fill: rgba(47, 109, 181, 0.07); }
.bar-seg:hover { stroke: #1d2433; stroke-width: 0.8; }
.legend { list-style: none; padding: 0; margin: 6px 0 0; display: flex; flex-wrap: wrap; gap: 4px 18px; }
.legend li { display: flex; align-items: center; gap: 6px; }
.swatch { display: inline-block; width: 12px; height: 12px; border-radius: 2px; }
.legend .muted, .muted { color: var(--muted); font-variant-numeric: tabular-nums; }
#treemap-path { margin: 4px 0 6px; display: flex; flex-wrap: wrap; align-items: center; gap: 2px 4px; }
#treemap-path button { font: inherit; border: 1px solid var(--line); background: var(--head);
  border-radius: 4px; padding: 1px 8px; cursor: pointer; color: var(--accent); }
#treemap-path .here { font-weight: 600; }
#treemap .tm-node, #treemap .tm-rest { stroke: #fff; stroke-width: 1; cursor: pointer; }
#treemap .tm-group:hover, #treemap .tm-leaf:hover { stroke: #1d2433; }
#treemap .tm-current { cursor: zoom-out; fill: #f4f5f7; }
#treemap .tm-rest { fill: #e4e6ea; }
#treemap text { pointer-events: none; }
#treemap .tm-sub { fill: #3b4252; font-size: 10px; }
.table-info { margin: 2px 0 6px; color: var(--muted); }
.table-info button { font: inherit; margin-left: 8px; cursor: pointer; }
.scroll { max-height: 70vh; overflow: auto; border: 1px solid var(--line); border-radius: 6px; }
table.data { border-collapse: collapse; width: 100%; font-size: 13px; font-variant-numeric: tabular-nums; }
table.data th, table.data td { padding: 3px 10px; border-bottom: 1px solid #eceef2; text-align: left;
  white-space: nowrap; }
table.data th { position: sticky; top: 0; background: var(--head); cursor: pointer; font-weight: 600;
  border-bottom: 1px solid var(--line); }
table.data th:hover { color: var(--accent); }
table.data th[aria-sort="ascending"]::after { content: " \25B2"; font-size: 10px; }
table.data th[aria-sort="descending"]::after { content: " \25BC"; font-size: 10px; }
table.data .num { text-align: right; }
table.data tbody tr:hover { background: #f6f8fb; }
footer { max-width: 1320px; margin: 30px auto 20px; padding: 0 20px; color: var(--muted); font-size: 12px; }
)css";

// The drawing code. No "//" anywhere in it (see the top of the file).
constexpr const char* kJs = R"js(
(function () {
  'use strict';
  var doc = document, htmlRoot = doc.documentElement, errors = [];

  function reportError(msg) {
    errors.push(String(msg));
    htmlRoot.setAttribute('data-report', 'error');
    var box = doc.getElementById('report-error');
    if (box) {
      box.hidden = false;
      box.textContent = 'Part of the report could not be drawn: ' + errors.join('; ');
    }
  }
  window.addEventListener('error', function (ev) { reportError(ev.message); });

  function isObj(v) { return v !== null && typeof v === 'object' && !Array.isArray(v); }
  function isNum(v) { return typeof v === 'number' && isFinite(v); }
  function num(v) { return isNum(v) ? v : 0; }
  function arr(v) { return Array.isArray(v) ? v : []; }
  function own(o, k) { return Object.prototype.hasOwnProperty.call(o, k); }
  function get(o, k) { return isObj(o) && own(o, k) ? o[k] : undefined; }
  function str(v) {
    if (v === null || v === undefined) return '';
    return typeof v === 'string' ? v : JSON.stringify(v);
  }
  function group(n) {
    if (!isNum(n)) return str(n);
    if (Math.abs(n) < 1e21 && Math.floor(n) === n) {
      return String(n).replace(/\B(?=(\d{3})+(?!\d))/g, ',');
    }
    return String(Math.round(n * 1000) / 1000);
  }
  function si(n) {
    var steps = [[1e12, 'T'], [1e9, 'G'], [1e6, 'M'], [1e3, 'k']];
    for (var i = 0; i < steps.length; i++) {
      if (Math.abs(n) >= steps[i][0]) return String(Math.round(n / steps[i][0] * 100) / 100) + steps[i][1];
    }
    return String(Math.round(n * 100) / 100);
  }
  function pct(part, whole) {
    if (!isNum(part) || !isNum(whole) || whole <= 0) return 'n/a';
    var p = 100 * part / whole;
    return (p >= 10 || p === 0 ? p.toFixed(1) : p >= 0.1 ? p.toFixed(2) : p.toFixed(3)) + '%';
  }
  function r2(x) { return Math.round(x * 100) / 100; }
  function setAttrs(e, attrs) {
    if (attrs) Object.keys(attrs).forEach(function (k) { e.setAttribute(k, String(attrs[k])); });
    return e;
  }
  function h(tag, attrs, text) {
    var e = setAttrs(doc.createElement(tag), attrs);
    if (text !== undefined && text !== null) e.textContent = String(text);
    return e;
  }
  var svgNS = '';
  function s(tag, attrs, text) {
    var e = setAttrs(doc.createElementNS(svgNS, tag), attrs);
    if (text !== undefined && text !== null) e.textContent = String(text);
    return e;
  }
  function tip(e, text) { e.appendChild(s('title', null, text)); return e; }
  function niceStep(raw) {
    if (!(raw > 0)) return 1;
    var e = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / e;
    return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 2.5 ? 2.5 : f <= 5 ? 5 : 10) * e;
  }

  var data = null;
  try {
    var blob = doc.getElementById('v3c-stats');
    data = JSON.parse(blob ? blob.textContent : 'null');
  } catch (e) {
    reportError('the embedded stats document is not valid JSON (' + e.message + ')');
    return;
  }
  if (!isObj(data)) {
    reportError('the embedded document is not a JSON object');
    return;
  }
  var total = num(data.total_bits);
  var frames = arr(data.frames).filter(isObj);

  var PALETTE = new Map([['atlas', '#4e79a7'], ['common_atlas', '#76b7b2'], ['base_mesh', '#f28e2b'],
    ['displacement', '#edc948'], ['occupancy_video', '#59a14f'], ['geometry_video', '#e15759'],
    ['attribute_video', '#b07aa1'], ['packed_video', '#9c755f']]);
  var EXTRA = ['#ff9da7', '#bab0ac', '#86bcb6', '#d37295', '#a0cbe8', '#8cd17d', '#499894'];

  function componentList() {
    var list = [], seen = new Set();
    function add(c) { if (typeof c === 'string' && !seen.has(c)) { seen.add(c); list.push(c); } }
    arr(data.components).forEach(add);
    frames.forEach(function (f) { if (isObj(f.components)) Object.keys(f.components).forEach(add); });
    return list;
  }
  var comps = componentList();
  var compColor = new Map();
  comps.forEach(function (c, i) { compColor.set(c, PALETTE.get(c) || EXTRA[i % EXTRA.length]); });
  function compBits(f, c) { var b = get(f.components, c); return isNum(b) && b > 0 ? b : 0; }

  function drawBars() {
    var svg = doc.getElementById('bar-chart');
    if (!svg) return;
    svgNS = svg.namespaceURI;
    var W = 1000, H = 380, ml = 70, mr = 12, mt = 14, mb = 46, pw = W - ml - mr, ph = H - mt - mb;
    var n = frames.length;
    svg.setAttribute('viewBox', '0 0 ' + W + ' ' + H);
    var stacks = frames.map(function (f) {
      return comps.reduce(function (a, c) { return a + compBits(f, c); }, 0);
    });
    var maxv = stacks.reduce(function (a, b) { return Math.max(a, b); }, 0);
    var step = niceStep(maxv / 5), ticks = Math.max(1, Math.ceil(maxv / step)), ymax = ticks * step;
    var axis = s('g', {class: 'axis'});
    for (var k = 0; k <= ticks; k++) {
      var y = r2(mt + ph - k * step / ymax * ph);
      axis.appendChild(s('line', {x1: ml, x2: ml + pw, y1: y, y2: y, class: k === 0 ? 'baseline' : 'grid'}));
      axis.appendChild(s('text', {x: ml - 6, y: y + 4, 'text-anchor': 'end'}, si(k * step)));
    }
    axis.appendChild(s('text', {class: 'axis-label', transform: 'rotate(-90)', x: -(mt + ph / 2), y: 14,
      'text-anchor': 'middle'}, 'bits per frame'));
    axis.appendChild(s('text', {class: 'axis-label', x: ml + pw / 2, y: H - 6, 'text-anchor': 'middle'},
      'frame (output order)'));
    var band = pw / n, bw = Math.min(80, band >= 4 ? band * 0.8 : band);
    var every = 1;
    while (n / every > 20) every *= String(every).charAt(0) === '2' ? 2.5 : 2;
    function frameLabel(f, i) { return isNum(f.frame) ? f.frame : i; }
    for (var i = 0; i < n; i += every) {
      var x = r2(ml + (i + 0.5) * band);
      axis.appendChild(s('line', {x1: x, x2: x, y1: mt + ph, y2: mt + ph + 5, class: 'tick'}));
      axis.appendChild(s('text', {x: x, y: mt + ph + 17, 'text-anchor': 'middle'}, frameLabel(frames[i], i)));
    }
    svg.appendChild(axis);
    var bars = s('g', {class: 'bars'});
    frames.forEach(function (f, i) {
      var label = frameLabel(f, i), fbits = isNum(f.bits) ? f.bits : stacks[i];
      var col = s('g', {class: 'bar', 'data-frame': label});
      col.appendChild(tip(s('rect', {class: 'bar-bg', x: r2(ml + i * band), y: mt, width: r2(band), height: ph}),
        'frame ' + label + ': ' + group(fbits) + ' bits, ' + pct(fbits, total) + ' of the file'));
      var acc = 0, x0 = r2(ml + i * band + (band - bw) / 2);
      comps.forEach(function (c) {
        var b = compBits(f, c);
        if (!b) return;
        var y0 = mt + ph - (acc + b) / ymax * ph, hh = b / ymax * ph;
        acc += b;
        col.appendChild(tip(s('rect', {class: 'bar-seg', x: x0, y: r2(y0), width: r2(bw), height: r2(hh),
          fill: compColor.get(c), 'data-frame': label, 'data-component': c, 'data-bits': b}),
          'frame ' + label + ' \u2014 ' + c + '\n' + group(b) + ' bits: ' + pct(b, fbits) +
          ' of the frame, ' + pct(b, total) + ' of the file'));
      });
      bars.appendChild(col);
    });
    svg.appendChild(bars);
    var legend = doc.getElementById('bar-legend');
    if (!legend) return;
    if (!comps.length) legend.appendChild(h('li', {class: 'note'}, 'The frames list no components.'));
    comps.forEach(function (c) {
      var t = frames.reduce(function (a, f) { return a + compBits(f, c); }, 0);
      var li = h('li', {'data-component': c});
      var sw = h('span', {class: 'swatch'});
      sw.style.background = compColor.get(c);
      li.appendChild(sw);
      li.appendChild(h('span', null, c));
      li.appendChild(h('span', {class: 'muted'}, group(t) + ' bits (' + pct(t, total) + ')'));
      legend.appendChild(li);
    });
  }

  function squarify(items, x, y, w, h) {
    var sum = items.reduce(function (a, it) { return a + it.v; }, 0), out = [];
    if (!(sum > 0) || !(w > 0) || !(h > 0)) return out;
    var scale = w * h / sum, areas = items.map(function (it) { return it.v * scale; });
    function worst(rs, big, small, side) {
      return Math.max(side * side * big / (rs * rs), rs * rs / (side * side * small));
    }
    var i = 0;
    while (i < items.length) {
      var side = Math.min(w, h), rs = areas[i], j = i + 1;
      while (j < items.length &&
             worst(rs + areas[j], areas[i], areas[j], side) <= worst(rs, areas[i], areas[j - 1], side)) {
        rs += areas[j];
        j++;
      }
      var k, pos;
      if (w >= h) {
        var cw = rs / h;
        for (k = i, pos = y; k < j; k++) {
          out.push({it: items[k], x: x, y: pos, w: cw, h: areas[k] / cw});
          pos += areas[k] / cw;
        }
        x += cw;
        w -= cw;
      } else {
        var rh = rs / w;
        for (k = i, pos = x; k < j; k++) {
          out.push({it: items[k], x: pos, y: y, w: areas[k] / rh, h: rh});
          pos += areas[k] / rh;
        }
        y += rh;
        h -= rh;
      }
      i = j;
    }
    return out;
  }

  function prepTree(t, parent) {
    var name = typeof t.name === 'string' ? t.name : str(t.name) || '?';
    var n = {name: name, kind: str(t.kind), count: t.count, bits: Math.max(0, num(t.bits)), parent: parent,
      children: [], hue: 210};
    n.path = !parent || !parent.parent ? name : parent.path + ' / ' + name;
    arr(t.children).forEach(function (c) { if (isObj(c)) n.children.push(prepTree(c, n)); });
    n.children.sort(function (a, b) { return b.bits - a.bits; });
    return n;
  }
  function setHue(n, hue) { n.hue = hue; n.children.forEach(function (c) { setHue(c, hue); }); }

  function drawTreemap() {
    var svg = doc.getElementById('treemap');
    if (!svg || !isObj(data.tree)) return;
    svgNS = svg.namespaceURI;
    var W = 1000, H = 560, MAXREL = 4;
    svg.setAttribute('viewBox', '0 0 ' + W + ' ' + H);
    var crumbs = doc.getElementById('treemap-path');
    var root = prepTree(data.tree, null);
    root.children.forEach(function (c, i) { setHue(c, (205 + i * 137.508) % 360); });
    var current = root;

    function zoom(n) { if (n && n !== current) { current = n; render(); } }
    function color(n, rel) {
      return 'hsl(' + r2(n.hue) + ', 52%, ' + Math.min(93, 60 + 8 * (rel - 1)) + '%)';
    }
    function label(n, x, y, w, hh, header) {
      if (w < 24 || hh < 12) return;
      var max = Math.floor((w - 6) / 6.3);
      if (max < 2) return;
      var t = n.name.length > max ? n.name.slice(0, max - 1) + '\u2026' : n.name;
      svg.appendChild(s('text', {class: 'tm-label', x: r2(x + 3), y: r2(y + 12)}, t));
      if (!header && hh >= 28 && w >= 44) {
        svg.appendChild(s('text', {class: 'tm-sub', x: r2(x + 3), y: r2(y + 24)}, pct(n.bits, total)));
      }
    }
    function tipText(n, more) {
      var t = n.path + '\n' + group(n.bits) + ' bits, ' + pct(n.bits, total) + ' of the file';
      if (n.parent) t += ', ' + pct(n.bits, n.parent.bits) + ' of ' + n.parent.name;
      if (n.kind || isNum(n.count)) {
        t += '\n' + (n.kind || 'node') + (isNum(n.count) ? ', count ' + group(n.count) : '');
      }
      return t + (more ? '\n' + more : '');
    }
    function drawNode(n, x, y, w, hh, rel) {
      if (w < 0.5 || hh < 0.5) return;
      var kids = n.children.filter(function (c) { return c.bits > 0; });
      var cls = 'tm-node ' + (kids.length ? 'tm-group' : 'tm-leaf') + (rel === 0 ? ' tm-current' : '');
      var rect = s('rect', {class: cls, x: r2(x), y: r2(y), width: r2(w), height: r2(hh),
        'data-kind': n.kind, 'data-rel': rel});
      if (rel > 0) rect.setAttribute('fill', color(n, rel));
      tip(rect, tipText(n, rel === 0 ? (n.parent ? 'click to zoom out' : '') :
        kids.length ? 'click to zoom in' : ''));
      rect.addEventListener('click', function (ev) {
        ev.stopPropagation();
        if (rel === 0) zoom(n.parent);
        else if (kids.length) zoom(n);
        else zoom(n.parent);
      });
      svg.appendChild(rect);
      var head = rel === 0 ? 0 : 16, pad = rel === 0 ? 0 : 2;
      if (kids.length && rel < MAXREL && w > 2 * pad + 6 && hh > head + pad + 6) {
        if (rel > 0) label(n, x, y, w, head, true);
        layout(n, kids, x + pad, y + head, w - 2 * pad, hh - head - pad, rel);
      } else if (rel > 0 || !kids.length) {
        label(n, x, y, w, hh, false);
      }
    }
    function layout(n, kids, x, y, w, hh, rel) {
      var items = kids.map(function (c) { return {v: c.bits, node: c}; });
      var rest = n.bits - kids.reduce(function (a, c) { return a + c.bits; }, 0);
      if (rest > 0) items.push({v: rest, node: null});
      items.sort(function (a, b) { return b.v - a.v; });
      squarify(items, x, y, w, hh).forEach(function (p) {
        if (p.it.node) {
          drawNode(p.it.node, p.x, p.y, p.w, p.h, rel + 1);
          return;
        }
        if (p.w < 0.5 || p.h < 0.5) return;
        var r = s('rect', {class: 'tm-rest', x: r2(p.x), y: r2(p.y), width: r2(p.w), height: r2(p.h)});
        tip(r, n.path + ' (own bits)\n' + group(rest) + ' bits of ' + n.name + ' in none of its children, ' +
          pct(rest, total) + ' of the file');
        r.addEventListener('click', function (ev) { ev.stopPropagation(); zoom(n === current ? n.parent : n); });
        svg.appendChild(r);
      });
    }
    function render() {
      while (svg.firstChild) svg.removeChild(svg.firstChild);
      if (crumbs) {
        crumbs.textContent = '';
        var chain = [];
        for (var p = current; p; p = p.parent) chain.unshift(p);
        chain.forEach(function (c, i) {
          if (i > 0) crumbs.appendChild(h('span', {class: 'muted'}, '\u203A'));
          if (c === current) {
            crumbs.appendChild(h('span', {class: 'here'}, c.name));
          } else {
            var b = h('button', {type: 'button'}, c.name);
            b.addEventListener('click', function () { zoom(c); });
            crumbs.appendChild(b);
          }
        });
        crumbs.appendChild(h('span', {class: 'muted'}, '\u2003' + group(current.bits) + ' bits, ' +
          pct(current.bits, total) + ' of the file'));
      }
      drawNode(current, 0, 0, W, H, 0);
    }
    render();
  }

  var LIMIT = 1000;
  function entries(o) { return isObj(o) ? Object.keys(o).map(function (k) { return [k, o[k]]; }) : []; }
  function objectRows(o, keyName) {
    return entries(o).map(function (e) {
      var row = [[keyName, e[0]]];
      if (isObj(e[1])) entries(e[1]).forEach(function (f) { if (f[0] !== keyName) row.push(f); });
      else row.push(['value', e[1]]);
      return row;
    });
  }
  function scalar(v) {
    return v === null || v === undefined || typeof v !== 'object' ? (v === undefined ? null : v) : JSON.stringify(v);
  }
  function flatten(row) {
    var m = new Map();
    row.forEach(function (e) {
      if (isObj(e[1])) entries(e[1]).forEach(function (f) { m.set(e[0] + '.' + f[0], scalar(f[1])); });
      else m.set(e[0], scalar(e[1]));
    });
    return m;
  }
  function columnLabel(key) {
    var dot = key.indexOf('.');
    if (dot < 0) return key;
    var parent = key.slice(0, dot);
    return parent === 'components' || parent === 'types' ? key.slice(dot + 1) : key;
  }

  function buildTable(spec, rows) {
    var maps = rows.map(flatten), keys = [], seen = new Set();
    function add(k) { if (!seen.has(k)) { seen.add(k); keys.push(k); } }
    (spec.order || []).forEach(function (k) { if (maps.some(function (m) { return m.has(k); })) add(k); });
    maps.forEach(function (m) { m.forEach(function (v, k) { add(k); }); });
    var cols = keys.map(function (k) {
      var any = false, numeric = maps.every(function (m) {
        var v = m.get(k);
        if (isNum(v)) any = true;
        return v === null || v === undefined || isNum(v);
      });
      return {key: k, label: columnLabel(k), numeric: numeric && any};
    });
    var bi = keys.indexOf('bits');
    if (bi >= 0 && cols[bi].numeric && total > 0) {
      cols.splice(bi + 1, 0, {key: null, label: '% of file', numeric: true, share: true});
    }
    var recs = maps.map(function (m, i) {
      return {i: i, vals: cols.map(function (c) {
        if (!c.share) { var v = m.get(c.key); return v === undefined ? null : v; }
        var b = m.get('bits');
        return isNum(b) ? 100 * b / total : null;
      })};
    });
    var sec = h('section', {id: 'sec-' + spec.id, class: 'table-section'});
    sec.appendChild(h('h2', null, spec.title));
    var info = h('p', {class: 'table-info'});
    var wrap = h('div', {class: 'scroll'});
    var table = h('table', {id: 'table-' + spec.id, class: 'data', 'data-rows': recs.length});
    var thead = h('thead'), hr = h('tr'), tbody = h('tbody');
    var state = {col: -1, desc: false, limit: LIMIT};
    var ths = cols.map(function (c, ci) {
      var th = h('th', {scope: 'col', tabindex: 0, 'aria-sort': 'none', 'data-col': c.share ? '%' : c.key,
        title: 'click to sort' + (c.key && c.key !== c.label ? ' (' + c.key + ')' : '')}, c.label);
      if (c.numeric) th.className = 'num';
      th.addEventListener('click', function () { sortBy(ci); });
      th.addEventListener('keydown', function (ev) {
        if (ev.key === 'Enter' || ev.key === ' ') { ev.preventDefault(); sortBy(ci); }
      });
      hr.appendChild(th);
      return th;
    });
    function empty(v) { return v === null || v === undefined || v === ''; }
    function sortBy(ci) {
      if (state.col === ci) state.desc = !state.desc;
      else { state.col = ci; state.desc = cols[ci].numeric; }
      var dir = state.desc ? -1 : 1, numeric = cols[ci].numeric;
      recs.sort(function (a, b) {
        var x = a.vals[ci], y = b.vals[ci], xe = empty(x), ye = empty(y);
        if (xe || ye) return xe === ye ? a.i - b.i : xe ? 1 : -1;
        var c = numeric ? x - y : String(x).localeCompare(String(y), 'en', {numeric: true});
        return c !== 0 ? dir * c : a.i - b.i;
      });
      ths.forEach(function (th, k) {
        th.setAttribute('aria-sort', k !== ci ? 'none' : state.desc ? 'descending' : 'ascending');
      });
      renderBody();
    }
    function renderBody() {
      var n = Math.min(recs.length, state.limit), frag = doc.createDocumentFragment();
      for (var i = 0; i < n; i++) {
        var tr = doc.createElement('tr'), vals = recs[i].vals;
        for (var ci = 0; ci < cols.length; ci++) {
          var v = vals[ci], td = doc.createElement('td');
          td.textContent = cols[ci].share ? (isNum(v) ? pct(v, 100) : '') : isNum(v) ? group(v) : str(v);
          if (cols[ci].numeric) td.className = 'num';
          tr.appendChild(td);
        }
        frag.appendChild(tr);
      }
      tbody.textContent = '';
      tbody.appendChild(frag);
      info.textContent = '';
      if (recs.length <= LIMIT) {
        info.textContent = group(recs.length) + (recs.length === 1 ? ' row' : ' rows') +
          '. Click a column header to sort.';
        return;
      }
      info.appendChild(doc.createTextNode(n < recs.length ?
        'Showing the first ' + group(n) + ' of ' + group(recs.length) + ' rows, in the current sort order ' +
        '(sort by a column to see other rows first).' :
        'Showing all ' + group(recs.length) + ' rows.'));
      var more = h('button', {type: 'button', class: 'show-all'},
        n < recs.length ? 'Show all ' + group(recs.length) + ' rows' : 'Show the first ' + group(LIMIT) + ' only');
      more.addEventListener('click', function () {
        state.limit = state.limit === LIMIT ? Infinity : LIMIT;
        renderBody();
      });
      info.appendChild(more);
    }
    thead.appendChild(hr);
    table.appendChild(thead);
    table.appendChild(tbody);
    wrap.appendChild(table);
    sec.appendChild(info);
    sec.appendChild(wrap);
    renderBody();
    return sec;
  }

  function drawTables() {
    var host = doc.getElementById('tables'), nav = doc.getElementById('report-nav');
    if (!host) return;
    var specs = [
      {id: 'unit-types', title: 'V3C unit types', rows: objectRows(data.by_unit_type, 'unit_type')},
      {id: 'nal-unit-types', title: 'NAL unit types', rows: arr(data.by_nal_unit_type).filter(isObj).map(entries)},
      {id: 'frames', title: 'Frames', rows: frames.map(entries),
        order: ['frame', 'bits'].concat(comps.map(function (c) { return 'components.' + c; }))},
      {id: 'groups', title: 'Groups of frames', rows: arr(data.groups).filter(isObj).map(entries)},
      {id: 'lifespans', title: 'Patch lifespans (frames lived, lineages)',
        rows: arr(data.patch_coherence && data.patch_coherence.lifespans).filter(isObj).map(entries)},
      {id: 'lods', title: 'Patches by level of detail', rows: arr(data.lods).filter(isObj).map(entries)},
      {id: 'pictures', title: 'Video pictures (decoding order)', rows: arr(data.pictures).filter(isObj).map(entries)},
      {id: 'patch-modes', title: 'Patch modes', rows: arr(data.patch_modes).filter(isObj).map(entries)},
      {id: 'tiles', title: 'Tiles', rows: arr(data.tiles).filter(isObj).map(entries)},
      {id: 'submeshes', title: 'Submeshes', rows: arr(data.submeshes).filter(isObj).map(entries)},
      {id: 'units', title: 'V3C units', rows: arr(data.units).filter(isObj).map(entries)}
    ];
    specs.forEach(function (spec) {
      if (!spec.rows.length) return;
      try {
        host.appendChild(buildTable(spec, spec.rows));
        if (nav) nav.appendChild(h('a', {href: '#sec-' + spec.id}, spec.title));
      } catch (e) {
        reportError('table ' + spec.id + ': ' + (e && e.message ? e.message : e));
      }
    });
  }

  [['bar chart', drawBars], ['treemap', drawTreemap], ['tables', drawTables]].forEach(function (part) {
    try {
      part[1]();
    } catch (e) {
      reportError(part[0] + ': ' + (e && e.message ? e.message : e));
    }
  });
  if (!errors.length) htmlRoot.setAttribute('data-report', 'drawn');
})();
)js";

}  // namespace

std::string html_report(const Json& stats) {
  const Json* file = member(stats, "file");
  const std::string file_name =
      file != nullptr && file->is_string() ? file->get<std::string>() : std::string();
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
