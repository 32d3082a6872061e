// Self-contained HTML pages in tests (the stats and conformance reports): their markup taken
// apart, and the page loaded in headless Chromium, with the URL requests it made from Chromium's
// net log. Skipped by the tests, with the reason, when chromium is not installed
// (scripts/install-deps.sh installs it).
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace v3c::test {

std::size_t count_of(const std::string& s, const std::string& what);
std::string lower(std::string s);
std::string file_text(const std::filesystem::path& p);
void write_text(const std::filesystem::path& p, const std::string& text);
std::string file_url(const std::filesystem::path& p);
std::string shell_quote(const std::string& s);  // for /bin/sh

// Every value of a URL-taking attribute (src=, href=, ...) of the tags of the markup, in any
// quoting; the raw text of <script> and <style> is not markup.
std::vector<std::string> url_attributes(const std::string& html);
// A reference within the page (#id) or to data in it (data:).
bool local_reference(const std::string& v);

// Each start tag <tag ...> of the DOM with its attributes (values as serialised).
std::vector<std::map<std::string, std::string>> tags(const std::string& dom,
                                                     const std::string& tag);
bool has_class(const std::map<std::string, std::string>& attrs, const std::string& cls);
// The markup of the element that starts with `open` up to its closing tag (not nested).
std::string element(const std::string& dom, const std::string& open, const std::string& close);
// Text as the DOM serialiser writes it.
std::string dom_text(const std::string& s);

// The Chromium to use: $V3C_CHROMIUM, else chromium (Debian) or chromium-browser on the PATH.
std::optional<std::string> find_chromium();

struct BrowserRun {
  int exit_code = -1;
  std::string dom;                // the DOM after the load event, serialised
  std::filesystem::path net_log;  // every URL request of Chromium's network stack
  std::string log;                // Chromium's stderr
};

// Loads `page` in headless Chromium with a fresh profile (under `work`): its DOM after the load
// event (so after the page's script ran) and its net log. `window_width`: the window's width in
// pixels (0: Chromium's default).
BrowserRun load_in_chromium(const std::string& chromium, const std::filesystem::path& page,
                            const std::filesystem::path& work, int window_width = 0);

// The http, https, ws and wss requests the page made, from Chromium's net log: URL requests whose
// initiator is a document (Chromium's own requests have no initiator: "not an origin"). `error`
// says when the log cannot be read.
std::vector<std::string> page_requests(const std::filesystem::path& net_log, std::string& error);

}  // namespace v3c::test
