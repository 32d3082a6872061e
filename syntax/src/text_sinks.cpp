#include "v3c/syntax/sinks/text_sinks.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace v3c {

void PathTracker::push(const Name& n) {
  lengths_.push_back(path_.size());
  if (!path_.empty()) path_ += '.';
  path_ += n.text;
  for (uint8_t i = 0; i < n.count; ++i) fmt::format_to(std::back_inserter(path_), "[{}]", n.sub[i]);
}

void PathTracker::pop() {
  if (lengths_.empty()) return;
  path_.resize(lengths_.back());
  lengths_.pop_back();
}

void BufferedOutput::flush() {
  if (buf_.size()) std::fwrite(buf_.data(), 1, buf_.size(), out_);
  buf_.clear();
}

namespace {
void append_value(fmt::memory_buffer& b, const Element& e) {
  if (e.is_signed) {
    fmt::format_to(std::back_inserter(b), "{}", e.signed_value());
  } else {
    fmt::format_to(std::back_inserter(b), "{}", e.value);
  }
}
}  // namespace

void NdjsonSink::element(const Element& e) {
  auto& b = out_.buf();
  auto it = std::back_inserter(b);
  fmt::format_to(it, "{{\"path\":\"{}{}{}", path_.path(), path_.path().empty() ? "" : ".",
                 e.name.text);
  for (uint8_t i = 0; i < e.name.count; ++i) fmt::format_to(it, "[{}]", e.name.sub[i]);
  if (e.desc == Desc::bytes) {
    fmt::format_to(it, "\",\"offset\":{},\"size\":{}", e.bit / 8, e.value);
  } else {
    fmt::format_to(it, "\",\"value\":");
    append_value(b, e);
  }
  if (e.value_name) fmt::format_to(it, ",\"name\":\"{}\"", e.value_name);
  fmt::format_to(it, ",\"bit\":{},\"len\":{},\"desc\":\"{}\"{}}}\n", e.bit, e.len,
                 desc_string(e.desc, e.width), e.inferred ? ",\"inferred\":true" : "");
  out_.maybe_flush();
}

void NdjsonSink::diagnostic(const Diagnostic& d) {
  nlohmann::ordered_json j = {{"diagnostic",
                               {{"severity", to_string(d.severity)},
                                {"code", d.code},
                                {"clause", d.clause},
                                {"message", d.message},
                                {"path", d.path},
                                {"bit", d.bit}}}};
  fmt::format_to(std::back_inserter(out_.buf()), "{}\n", j.dump());
  out_.maybe_flush();
}

void NdjsonSink::attribute(std::string_view key, uint64_t value) {
  fmt::format_to(std::back_inserter(out_.buf()), "{{\"path\":\"{}\",\"{}\":{}}}\n", path_.path(),
                 key, value);
}

void NdjsonSink::attribute(std::string_view key, std::string_view value) {
  nlohmann::ordered_json j = {{"path", path_.path()}, {std::string(key), std::string(value)}};
  fmt::format_to(std::back_inserter(out_.buf()), "{}\n", j.dump());
}

void TraceSink::begin(const Name& n) {
  auto it = std::back_inserter(out_.buf());
  fmt::format_to(it, "{:18}{:{}}{}", "", "", 2 * depth_, n.text);
  for (uint8_t i = 0; i < n.count; ++i) fmt::format_to(it, "[{}]", n.sub[i]);
  fmt::format_to(it, "\n");
  ++depth_;
}

void TraceSink::end() {
  if (depth_) --depth_;
}

void TraceSink::element(const Element& e) {
  auto& b = out_.buf();
  auto it = std::back_inserter(b);
  fmt::format_to(it, "{:>10}.{} {:>5}  {:{}}{}", e.bit / 8, e.bit % 8, e.len, "", 2 * depth_,
                 e.name.text);
  for (uint8_t i = 0; i < e.name.count; ++i) fmt::format_to(it, "[{}]", e.name.sub[i]);
  if (e.desc == Desc::bytes) {
    fmt::format_to(it, " = {} bytes", e.value);
  } else {
    fmt::format_to(it, " = ");
    append_value(b, e);
  }
  if (e.value_name) fmt::format_to(it, " ({})", e.value_name);
  fmt::format_to(it, "  {}\n", desc_string(e.desc, e.width));
  out_.maybe_flush();
}

void TraceSink::diagnostic(const Diagnostic& d) {
  fmt::format_to(std::back_inserter(out_.buf()), "{:18}{:{}}!! {} [{}] {}{}{}\n", "", "",
                 2 * depth_, to_string(d.severity), d.code, d.message,
                 d.clause.empty() ? "" : " -- ", d.clause);
}

void TraceSink::attribute(std::string_view key, uint64_t value) {
  fmt::format_to(std::back_inserter(out_.buf()), "{:18}{:{}}# {} = {}\n", "", "", 2 * depth_, key,
                 value);
}

void TraceSink::attribute(std::string_view key, std::string_view value) {
  fmt::format_to(std::back_inserter(out_.buf()), "{:18}{:{}}# {} = {}\n", "", "", 2 * depth_, key,
                 value);
}

}  // namespace v3c
