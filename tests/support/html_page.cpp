#include "support/html_page.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace v3c::test {

namespace fs = std::filesystem;

std::size_t count_of(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Every value of a URL-taking attribute (src=, href=, ...) of the tags of the markup, in any
// quoting. Text is not markup (an escaped "&lt;img src=x" is harmless), nor is the raw text of
// <script> and <style>, which the other checks cover.
std::vector<std::string> url_attributes(const std::string& html) {
  static const std::set<std::string> names = {"src",    "href",     "action",     "formaction",
                                              "poster", "srcset",   "background", "xlink:href",
                                              "ping",   "manifest", "codebase",   "data"};
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  std::vector<std::string> out;
  std::size_t p = 0;
  while ((p = html.find('<', p)) != std::string::npos) {
    ++p;
    if (p >= html.size() || !std::isalpha(static_cast<unsigned char>(html[p]))) continue;
    std::size_t q = p;
    while (q < html.size() && !space(html[q]) && html[q] != '>' && html[q] != '/') ++q;
    const std::string tag = lower(html.substr(p, q - p));
    while (q < html.size() && html[q] != '>') {
      while (q < html.size() && (space(html[q]) || html[q] == '/')) ++q;
      const std::size_t n0 = q;
      while (q < html.size() && !space(html[q]) && html[q] != '=' && html[q] != '>' &&
             html[q] != '/')
        ++q;
      const std::string name = lower(html.substr(n0, q - n0));
      while (q < html.size() && space(html[q])) ++q;
      if (q >= html.size() || html[q] != '=') continue;
      ++q;
      while (q < html.size() && space(html[q])) ++q;
      std::string value;
      if (q < html.size() && (html[q] == '"' || html[q] == '\'')) {
        const std::size_t e = html.find(html[q], q + 1);
        value = html.substr(q + 1, e == std::string::npos ? std::string::npos : e - q - 1);
        q = e == std::string::npos ? html.size() : e + 1;
      } else {
        const std::size_t v0 = q;
        while (q < html.size() && !space(html[q]) && html[q] != '>') ++q;
        value = html.substr(v0, q - v0);
      }
      if (names.count(name)) out.push_back(value);
    }
    if (tag == "script" || tag == "style") {
      const std::size_t close = lower(html.substr(q, std::string::npos)).find("</" + tag);
      if (close == std::string::npos) break;
      q += close;
    }
    p = q;
  }
  return out;
}

bool local_reference(const std::string& v) {
  return v.rfind("#", 0) == 0 || v.rfind("data:", 0) == 0;
}

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string file_url(const fs::path& p) {
  std::string out = "file://";
  for (const char ch : fs::absolute(p).string()) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789ABCDEF";
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// The Chromium to use: $V3C_CHROMIUM, else chromium (Debian) or chromium-browser on the PATH.
std::optional<std::string> find_chromium() {
  if (const char* env = std::getenv("V3C_CHROMIUM"); env && *env) return std::string(env);
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    for (const char* name : {"chromium", "chromium-browser"}) {
      const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
      if (fs::is_regular_file(p) && ::access(p.c_str(), X_OK) == 0) return p.string();
    }
  }
  return std::nullopt;
}

// Loads `page` in headless Chromium with a fresh profile: its DOM after load and its net log.
BrowserRun load_in_chromium(const std::string& chromium, const fs::path& page, const fs::path& work,
                            int window_width) {
  fs::create_directories(work);
  const fs::path profile = work / "profile", dom = work / "dom.html", log = work / "chromium.log";
  fs::remove_all(profile);
  BrowserRun r;
  r.net_log = work / "netlog.json";
  fs::remove(r.net_log);
  // Root needs --no-sandbox. The --disable-* flags only trim Chromium's own background traffic
  // (the check below does not rely on them).
  const std::string cmd =
      "timeout 60 " + shell_quote(chromium) +
      " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run"
      " --no-default-browser-check" +
      (window_width > 0 ? " --window-size=" + std::to_string(window_width) + ",900" : "") +
      " --disable-background-networking --disable-component-update --disable-sync"
      " --disable-extensions --user-data-dir=" +
      shell_quote(profile.string()) + " --log-net-log=" + shell_quote(r.net_log.string()) +
      " --dump-dom " + shell_quote(file_url(page)) + " > " + shell_quote(dom.string()) + " 2> " +
      shell_quote(log.string());
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.dom = file_text(dom);
  r.log = file_text(log);
  fs::remove_all(profile);
  return r;
}

// The http, https, ws and wss requests the page made, from Chromium's net log: URL requests whose
// initiator is a document (Chromium's own requests have no initiator: "not an origin").
std::vector<std::string> page_requests(const fs::path& net_log, std::string& error) {
  const std::string text = file_text(net_log);
  nlohmann::json log = nlohmann::json::parse(text, nullptr, false);
  if (log.is_discarded()) log = nlohmann::json::parse(text + "]}", nullptr, false);  // cut short
  if (log.is_discarded() || !log.contains("constants") || !log.contains("events")) {
    error = "no readable net log at " + net_log.string() + " (" + std::to_string(text.size()) +
            " bytes)";
    return {};
  }
  const auto& types = log["constants"].value("logEventTypes", nlohmann::json::object());
  if (!types.contains("URL_REQUEST_START_JOB")) {
    error = "the net log has no URL_REQUEST_START_JOB event type";
    return {};
  }
  const auto start_job = types["URL_REQUEST_START_JOB"];
  std::vector<std::string> out;
  for (const auto& e : log["events"]) {
    if (!e.is_object() || e.value("type", nlohmann::json()) != start_job) continue;
    const auto params = e.value("params", nlohmann::json::object());
    const std::string url = params.value("url", "");
    const std::string scheme = lower(url.substr(0, url.find(':')));
    if (scheme != "http" && scheme != "https" && scheme != "ws" && scheme != "wss") continue;
    const std::string initiator = params.value("initiator", "");
    const std::string isolation = params.value("network_isolation_key", "");
    const bool browser_own =
        initiator == "not an origin" && isolation.find("file:") == std::string::npos;
    if (!browser_own) out.push_back(url);
  }
  return out;
}

// Each start tag <tag ...> of the DOM with its attributes (values as serialised).
std::vector<std::map<std::string, std::string>> tags(const std::string& dom,
                                                     const std::string& tag) {
  std::vector<std::map<std::string, std::string>> out;
  const std::string open = "<" + tag;
  for (std::size_t p = dom.find(open); p != std::string::npos; p = dom.find(open, p + 1)) {
    const char next = p + open.size() < dom.size() ? dom[p + open.size()] : '\0';
    if (next != ' ' && next != '>') continue;
    const std::size_t end = dom.find('>', p);
    std::map<std::string, std::string> attrs;
    std::size_t q = p + open.size();
    while (q < end) {
      while (q < end && dom[q] == ' ') ++q;
      const std::size_t eq = dom.find_first_of("= >", q);
      if (eq >= end || dom[eq] != '=') {
        if (eq > q) attrs[dom.substr(q, std::min(eq, end) - q)] = "";
        q = std::min(eq, end) + 1;
        continue;
      }
      const std::size_t close = dom.find('"', eq + 2);
      attrs[dom.substr(q, eq - q)] = dom.substr(eq + 2, close - eq - 2);
      q = close + 1;
    }
    out.push_back(std::move(attrs));
  }
  return out;
}

bool has_class(const std::map<std::string, std::string>& attrs, const std::string& cls) {
  const auto it = attrs.find("class");
  if (it == attrs.end()) return false;
  std::stringstream ss(it->second);
  for (std::string c; ss >> c;)
    if (c == cls) return true;
  return false;
}

// The markup of the element that starts with `open` up to its closing tag (not nested).
std::string element(const std::string& dom, const std::string& open, const std::string& close) {
  const std::size_t a = dom.find(open);
  if (a == std::string::npos) return {};
  const std::size_t b = dom.find(close, a);
  return dom.substr(a, b == std::string::npos ? std::string::npos : b + close.size() - a);
}

// Text as the DOM serialiser writes it.
std::string dom_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

}  // namespace v3c::test
