#include "v3c/conformance/suite.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <set>

namespace v3c::conformance {
namespace {

using Json = nlohmann::ordered_json;

Status wrong(const std::string& where, const std::string& what) {
  return Status(Error{fmt::format("{}: {}", where, what), where, 0});
}

// The members of one object, read in turn; an unknown member is an error (a misspelt one would
// otherwise be ignored in silence).
class Members {
 public:
  Members(const Json& j, std::string where) : j_(j), where_(std::move(where)) {}
  Status string(const char* key, std::string& out, bool required = false) {
    used_.insert(key);
    const auto it = j_.find(key);
    if (it == j_.end())
      return required ? wrong(where_, fmt::format("the member \"{}\" is required", key)) : Status{};
    if (!it->is_string()) return wrong(at(key), "a string is expected");
    out = it->get<std::string>();
    return {};
  }
  Status integer(const char* key, std::optional<int>& out) {
    used_.insert(key);
    const auto it = j_.find(key);
    if (it == j_.end()) return {};
    if (!it->is_number_integer()) return wrong(at(key), "an integer is expected");
    out = it->get<int>();
    return {};
  }
  Status number(const char* key, double& out) {
    used_.insert(key);
    const auto it = j_.find(key);
    if (it == j_.end()) return {};
    if (!it->is_number() || it->get<double>() < 0)
      return wrong(at(key), "a non-negative number is expected");
    out = it->get<double>();
    return {};
  }
  const Json* object(const char* key) {
    used_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  std::string at(const std::string& key) const { return where_ + "." + key; }
  Status done() const {
    for (const auto& [key, value] : j_.items())
      if (!used_.count(key) && key != "$schema" && key != "comment")
        return wrong(at(key), "not a member of this object (docs/conformance.md)");
    return {};
  }

 private:
  const Json& j_;
  std::string where_;
  std::set<std::string> used_;
};

Status read_check(const Json& j, const std::string& where, ExpectedCheck& c) {
  if (!j.is_object()) return wrong(where, "an object is expected");
  Members m(j, where);
  TRY(m.string("kind", c.kind, true));
  if (const Json* f = m.object("frame")) {
    if (!f->is_number_unsigned()) return wrong(m.at("frame"), "a frame index is expected");
    c.frame = f->get<uint64_t>();
  }
  TRY(m.string("component", c.component, true));
  TRY(m.string("key", c.key, true));
  TRY(m.string("value", c.value, true));
  return m.done();
}

Status read_stream(const Json& j, const std::string& where, SuiteStream& s) {
  if (!j.is_object()) return wrong(where, "an object is expected");
  Members m(j, where);
  TRY(m.string("name", s.name, true));
  TRY(m.string("path", s.path, true));
  TRY(m.string("sha256", s.sha256));
  if (!s.sha256.empty() && (s.sha256.size() != 64 ||
                            s.sha256.find_first_not_of("0123456789abcdef") != std::string::npos))
    return wrong(m.at("sha256"), "64 lowercase hexadecimal digits are expected");
  TRY(m.string("profile", s.profile));
  TRY(m.string("toolset", s.toolset));
  TRY(m.string("level", s.level));
  if (const Json* e = m.object("expect")) {
    if (!e->is_object()) return wrong(m.at("expect"), "an object is expected");
    Members x(*e, m.at("expect"));
    std::string result;
    TRY(x.string("result", result, true));
    if (result != "decoded" && result != "error")
      return wrong(x.at("result"), "\"decoded\" or \"error\" is expected");
    s.expect_error = result == "error";
    TRY(x.integer("exit_code", s.expected_exit_code));
    TRY(x.string("message", s.expected_message));
    TRY(x.done());
  }
  TRY(m.string("reference_logs", s.reference_logs));
  TRY(m.string("reference_meshes", s.reference_meshes));
  if (const Json* t = m.object("tolerance")) {
    if (!t->is_object()) return wrong(m.at("tolerance"), "an object is expected");
    Members x(*t, m.at("tolerance"));
    Tolerance tol;
    TRY(x.number("position", tol.position));
    TRY(x.number("texcoord", tol.texcoord));
    TRY(x.done());
    s.tolerance = tol;
  }
  if (const Json* c = m.object("checks")) {
    if (!c->is_array()) return wrong(m.at("checks"), "an array is expected");
    for (size_t i = 0; i < c->size(); ++i)
      TRY(read_check((*c)[i], fmt::format("{}[{}]", m.at("checks"), i), s.checks.emplace_back()));
  }
  if (const Json* k = m.object("known_errors")) {
    if (!k->is_array())
      return wrong(m.at("known_errors"), "an array of diagnostic codes is expected");
    for (size_t i = 0; i < k->size(); ++i) {
      if (!(*k)[i].is_string())
        return wrong(fmt::format("{}[{}]", m.at("known_errors"), i),
                     "a diagnostic code is expected");
      s.known_errors.push_back((*k)[i].get<std::string>());
    }
  }
  TRY(m.string("skip", s.skip));
  TRY(m.string("expected_failure", s.expected_failure));
  TRY(m.string("source", s.source));
  TRY(m.string("decoder", s.decoder));
  return m.done();
}

}  // namespace

Status read_suite(std::string_view text, Suite& out) {
  const Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded()) return wrong("$", "not valid JSON");
  if (!j.is_object()) return wrong("$", "an object is expected");
  Members m(j, "$");
  TRY(m.string("suite", out.name, true));
  TRY(m.string("version", out.version));
  TRY(m.string("description", out.description));
  TRY(m.string("decoder", out.decoder));
  const Json* streams = m.object("streams");
  if (!streams || !streams->is_array()) return wrong("$.streams", "an array is required");
  std::set<std::string> names;
  for (size_t i = 0; i < streams->size(); ++i) {
    const std::string where = fmt::format("$.streams[{}]", i);
    SuiteStream& s = out.streams.emplace_back();
    TRY(read_stream((*streams)[i], where, s));
    if (!names.insert(s.name).second)
      return wrong(where + ".name", fmt::format("\"{}\" names an earlier stream too", s.name));
  }
  return m.done();
}

std::string suite_json(const Suite& suite) {
  Json j;
  j["suite"] = suite.name;
  if (!suite.version.empty()) j["version"] = suite.version;
  if (!suite.description.empty()) j["description"] = suite.description;
  if (!suite.decoder.empty()) j["decoder"] = suite.decoder;
  j["streams"] = Json::array();
  for (const SuiteStream& s : suite.streams) {
    Json e;
    e["name"] = s.name;
    e["path"] = s.path;
    auto optional = [&](const char* key, const std::string& value) {
      if (!value.empty()) e[key] = value;
    };
    optional("sha256", s.sha256);
    optional("profile", s.profile);
    optional("toolset", s.toolset);
    optional("level", s.level);
    Json expect{{"result", s.expect_error ? "error" : "decoded"}};
    if (s.expected_exit_code) expect["exit_code"] = *s.expected_exit_code;
    if (!s.expected_message.empty()) expect["message"] = s.expected_message;
    e["expect"] = expect;
    optional("reference_logs", s.reference_logs);
    optional("reference_meshes", s.reference_meshes);
    if (s.tolerance)
      e["tolerance"] = {{"position", s.tolerance->position}, {"texcoord", s.tolerance->texcoord}};
    if (!s.checks.empty()) {
      Json checks = Json::array();
      for (const ExpectedCheck& c : s.checks) {
        Json k{{"kind", c.kind}};
        if (c.frame) k["frame"] = *c.frame;
        k["component"] = c.component;
        k["key"] = c.key;
        k["value"] = c.value;
        checks.push_back(std::move(k));
      }
      e["checks"] = std::move(checks);
    }
    if (!s.known_errors.empty()) e["known_errors"] = s.known_errors;
    optional("skip", s.skip);
    optional("expected_failure", s.expected_failure);
    optional("source", s.source);
    optional("decoder", s.decoder);
    j["streams"].push_back(std::move(e));
  }
  return j.dump(2) + "\n";
}

std::filesystem::path resolve(const std::filesystem::path& streams_dir, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() ? p : streams_dir / p;
}

}  // namespace v3c::conformance
