#include "parse_output.hpp"

#include <fmt/format.h>

#include "capped_sink.hpp"
#include "json_text.hpp"
#include "output.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/sinks/json_sink.hpp"
#include "v3c/syntax/sinks/text_sinks.hpp"

namespace v3c::cli {
namespace {

constexpr int kSchemaVersion = 1;

Json diagnostic_json(const Diagnostic& d) {
  Json j = Json::object();
  j["severity"] = to_string(d.severity);
  j["code"] = d.code;
  if (!d.clause.empty()) j["clause"] = d.clause;
  j["message"] = d.message;
  j["path"] = d.path;
  j["byte"] = d.bit / 8;
  j["bit"] = d.bit;
  return j;
}

Json summary_json(const ParseSummary& s, const DiagnosticCollector& diags) {
  Json j = Json::object();
  j["units"] = s.units;
  j["unit_errors"] = s.unit_errors;
  j["errors"] = diags.count(Severity::error);
  j["warnings"] = diags.count(Severity::warning);
  j["infos"] = diags.count(Severity::info);
  j["diagnostics_not_listed"] = diags.not_kept();
  j["complete"] = s.fatal == nullptr && s.unit_errors == 0;
  return j;
}

Json file_json(const ParseSummary& s) {
  Json j = Json::object();
  j["name"] = s.file_name;
  j["size"] = s.file_size;
  return j;
}

class JsonOutput final : public ParseOutput {
 public:
  JsonOutput(std::FILE* out, bool compact, uint64_t max_memory)
      : text_(out),
        compact_(compact),
        max_memory_(max_memory),
        units_(true, true),
        capped_(units_, max_memory) {
    sinks_.add(&header_);
  }
  Sink* sink() override { return &sinks_; }
  void begin(const ParseSummary& s) override {
    text_.raw(fmt::format("{{\n  \"schema_version\": {},\n  \"file\": {}", kSchemaVersion,
                          file_json(s).dump()));
  }
  void header_done() override {
    const Json h = header_.take();
    for (const auto& [k, v] : h.items()) {
      text_.raw(fmt::format(",\n  \"{}\": ", k));
      text_.write(v, compact_, 2);
    }
    text_.raw(",\n  \"units\": [");
    sinks_ = MultiSink({&capped_});
    units_open_ = true;
  }
  std::optional<Error> cut(const std::string& path) const override {
    if (!capped_.cut_bit()) return std::nullopt;
    return Error{fmt::format("the JSON of this unit is cut here: it would take more than {} "
                             "(raise it with {}, or use --format ndjson, which streams)",
                             describe_bytes(max_memory_), kMaxMemoryOption),
                 path, *capped_.cut_bit()};
  }
  void unit_done(const Error* error) override {
    capped_.reset();
    Json u = units_.take();
    if (error) u["error"] = error_json(*error);
    text_.raw(first_unit_ ? "\n    " : ",\n    ");
    first_unit_ = false;
    text_.write(u, compact_, 4, &units_.records());
  }
  void finish(const ParseSummary& s, const DiagnosticCollector& diags) override {
    if (!units_open_) header_done();  // the header failed: keep the document whole
    text_.raw(fmt::format("{}],\n  \"summary\": {}", first_unit_ ? "" : "\n  ",
                          summary_json(s, diags).dump()));
    Json d = Json::array();
    for (const auto& x : diags.kept()) d.push_back(diagnostic_json(x));
    text_.raw(",\n  \"diagnostics\": ");
    text_.write(d, compact_, 2);
    if (s.fatal) {
      text_.raw(",\n  \"error\": ");
      text_.write(error_json(*s.fatal), compact_, 2);
    }
    text_.raw("\n}\n");
    text_.flush();
  }

 private:
  JsonTextWriter text_;
  bool compact_;
  bool first_unit_ = true;
  bool units_open_ = false;
  uint64_t max_memory_;
  JsonSink header_;
  JsonSink units_;
  CappedSink capped_;
  MultiSink sinks_;
};

class NdjsonOutput final : public ParseOutput {
 public:
  explicit NdjsonOutput(std::FILE* out) : out_(out), sink_(out), capped_(sink_) {}
  Sink* sink() override { return &capped_; }
  void begin(const ParseSummary& s) override {
    Json j = Json::object();
    j["schema_version"] = kSchemaVersion;
    j["file"] = file_json(s);
    fmt::print(out_, "{}\n", j.dump());
  }
  void header_done() override {}
  void unit_done(const Error* error) override {
    if (!error) return;
    sink_.flush();
    fmt::print(out_, "{}\n", Json{{"error", error_json(*error)}}.dump());
  }
  void finish(const ParseSummary& s, const DiagnosticCollector& diags) override {
    sink_.flush();
    if (s.fatal) fmt::print(out_, "{}\n", Json{{"error", error_json(*s.fatal)}}.dump());
    fmt::print(out_, "{}\n", Json{{"summary", summary_json(s, diags)}}.dump());
  }

 private:
  std::FILE* out_;
  NdjsonSink sink_;
  DiagnosticCapSink capped_;
};

class TextOutput final : public ParseOutput {
 public:
  explicit TextOutput(std::FILE* out) : out_(out), sink_(out), capped_(sink_) {}
  Sink* sink() override { return &capped_; }
  void begin(const ParseSummary& s) override {
    fmt::print(out_, "# {} ({} bytes)\n#   byte.bit   len  element = value  descriptor\n",
               s.file_name, s.file_size);
  }
  void header_done() override {}
  void unit_done(const Error* error) override {
    if (!error) return;
    sink_.flush();
    fmt::print(out_, "!! error at byte {} bit {} in {}: {}\n", error->bit / 8, error->bit % 8,
               error->path, error->message);
  }
  void finish(const ParseSummary& s, const DiagnosticCollector& diags) override {
    sink_.flush();
    if (s.fatal)
      fmt::print(out_, "!! error at byte {} bit {} in {}: {}\n", s.fatal->bit / 8, s.fatal->bit % 8,
                 s.fatal->path, s.fatal->message);
    fmt::print(out_, "# {} units, {} errors, {} warnings", s.units,
               diags.count(Severity::error) + s.unit_errors + (s.fatal ? 1 : 0),
               diags.count(Severity::warning));
    if (diags.not_kept() > 0) {
      std::string codes;
      for (const auto& [code, n] : diags.over_cap())
        codes += fmt::format("{}{} {}", codes.empty() ? "" : ", ", n, code);
      fmt::print(out_, "; {} diagnostics not listed (only the first {} of each code; in all: {})",
                 diags.not_kept(), kDiagnosticsListedPerCode, codes);
    }
    fmt::print(out_, "\n");
  }

 private:
  std::FILE* out_;
  TraceSink sink_;
  DiagnosticCapSink capped_;
};

}  // namespace

std::unique_ptr<ParseOutput> make_json_output(std::FILE* out, bool compact, uint64_t max_memory) {
  return std::make_unique<JsonOutput>(out, compact, max_memory);
}
std::unique_ptr<ParseOutput> make_ndjson_output(std::FILE* out) {
  return std::make_unique<NdjsonOutput>(out);
}
std::unique_ptr<ParseOutput> make_text_output(std::FILE* out) {
  return std::make_unique<TextOutput>(out);
}

}  // namespace v3c::cli
