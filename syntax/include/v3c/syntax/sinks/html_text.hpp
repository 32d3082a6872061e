// Text for self-contained HTML pages (the stats and conformance reports): escaped for content and
// attribute values, and JSON that can sit inside a <script> element.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace v3c::html {

// & < > " ' and '/' escaped, tabs and line ends as spaces (kept with `keep_line_ends`), other
// control characters and invalid UTF-8 as U+FFFD: text for HTML, and for XML 1.0 (JUnit).
std::string html_escape(const std::string& raw, bool keep_line_ends = false);

// The document as JSON that can sit inside a <script> element: '<', '>', '&' and '/' only ever
// occur inside JSON strings, where their escaped forms mean the same (and no "//" appears).
std::string script_json(const nlohmann::ordered_json& doc);

}  // namespace v3c::html
