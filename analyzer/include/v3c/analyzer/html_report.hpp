// The HTML report of `v3c stats --format html` (docs/stats.md): one self-contained page drawn from
// the stats JSON document.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace v3c::analyzer {

// The HTML report of a stats document (docs/stats.md, schema version 1): one self-contained file.
// A header with the stream's totals, a stacked bar chart of the bits per frame by component, a
// zoomable treemap of the roll-up tree and sortable tables, drawn by an inline script from the
// document embedded in the page as JSON. The page makes no request (its Content-Security-Policy
// forbids any), and every text of the document is escaped. Keys that are missing or of the wrong
// type are left out; the function never throws on the document's content.
std::string html_report(const nlohmann::ordered_json& stats);

}  // namespace v3c::analyzer
