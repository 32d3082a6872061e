#include "json_text.hpp"

#include <fmt/format.h>

#include <iterator>

namespace v3c::cli {

namespace {
constexpr size_t kFlushAt = size_t{1} << 20;
}  // namespace

void JsonTextWriter::flush() {
  if (buffer_.size() == 0) return;
  // A short write leaves the file's error flag set, which Output::commit reports.
  (void)std::fwrite(buffer_.data(), 1, buffer_.size(), out_);
  buffer_.clear();
}

void JsonTextWriter::write(const Json& j, bool compact, size_t base,
                           const std::vector<ElementRecord>* records) {
  records_ = records;
  value(j, compact, base);
  records_ = nullptr;
  if (buffer_.size() >= kFlushAt) flush();
}

void JsonTextWriter::indent(size_t n) {
  static constexpr std::string_view kSpaces = "                                                ";
  for (; n > kSpaces.size(); n -= kSpaces.size()) buffer_.append(kSpaces);
  buffer_.append(kSpaces.substr(0, n));
}

// A string as dump() escapes it. Plain ASCII is written here; anything else (bytes above 0x7f,
// which dump checks as UTF-8) goes through dump itself.
void JsonTextWriter::string(std::string_view s) {
  fmt::memory_buffer& out = buffer_;
  for (const char c : s) {
    if (static_cast<unsigned char>(c) >= 0x80) {
      const std::string dumped = Json(std::string(s)).dump();
      out.append(dumped.data(), dumped.data() + dumped.size());
      return;
    }
  }
  out.push_back('"');
  // Runs that need no escape are appended whole.
  const char* run = s.data();
  const char* const end = s.data() + s.size();
  for (const char* p = run; p != end; ++p) {
    const char c = *p;
    if (c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20) continue;
    out.append(run, p);
    run = p + 1;
    switch (c) {
      case '"':
        out.append(std::string_view("\\\""));
        break;
      case '\\':
        out.append(std::string_view("\\\\"));
        break;
      case '\b':
        out.append(std::string_view("\\b"));
        break;
      case '\f':
        out.append(std::string_view("\\f"));
        break;
      case '\n':
        out.append(std::string_view("\\n"));
        break;
      case '\r':
        out.append(std::string_view("\\r"));
        break;
      case '\t':
        out.append(std::string_view("\\t"));
        break;
      default:
        fmt::format_to(std::back_inserter(out), "\\u{:04x}", static_cast<unsigned>(c));
    }
  }
  out.append(run, end);
  out.push_back('"');
}

// The text of element_json(r), written without building it.
void JsonTextWriter::element(const ElementRecord& r, bool compact, size_t depth) {
  fmt::memory_buffer& out = buffer_;
  bool first = true;
  const auto key = [&](std::string_view k) {
    out.push_back(first ? '{' : ',');
    first = false;
    if (!compact) {
      out.push_back('\n');
      indent(depth + 2);
    }
    out.push_back('"');
    out.append(k);
    out.append(compact ? std::string_view("\":") : std::string_view("\": "));
  };
  const auto number = [&](auto n) {
    const fmt::format_int text(n);
    out.append(text.data(), text.data() + text.size());
  };
  if (r.desc == Desc::bytes) {
    key("offset");
    number(r.bit / 8);
    key("size");
    number(r.value);
  } else {
    key("value");
    if (r.is_signed)
      number(static_cast<int64_t>(r.value));
    else
      number(r.value);
  }
  if (r.value_name) {
    key("name");
    string(r.value_name);
  }
  key("bit");
  number(r.bit);
  key("len");
  number(r.len);
  key("desc");
  switch (r.desc) {
    case Desc::u:
    case Desc::f:
      out.append(r.desc == Desc::u ? std::string_view("\"u(") : std::string_view("\"f("));
      number(unsigned{r.width});
      out.append(std::string_view(")\""));
      break;
    default:
      string(desc_string(r.desc, r.width));
  }
  if (r.inferred) {
    key("inferred");
    out.append(std::string_view("true"));
  }
  if (!compact) {
    out.push_back('\n');
    indent(depth);
  }
  out.push_back('}');
}

void JsonTextWriter::value(const Json& j, bool compact, size_t depth) {
  fmt::memory_buffer& out = buffer_;
  if (out.size() >= kFlushAt) flush();
  switch (j.type()) {
    case Json::value_t::object: {
      const auto& object = j.get_ref<const Json::object_t&>();
      if (object.empty()) {
        out.append(std::string_view("{}"));
        return;
      }
      out.push_back('{');
      bool first = true;
      for (const auto& [key, member] : object) {
        if (!first) out.push_back(',');
        first = false;
        if (!compact) {
          out.push_back('\n');
          indent(depth + 2);
        }
        string(key);
        out.append(compact ? std::string_view(":") : std::string_view(": "));
        value(member, compact, depth + 2);
      }
      if (!compact) {
        out.push_back('\n');
        indent(depth);
      }
      out.push_back('}');
      return;
    }
    case Json::value_t::array: {
      const auto& array = j.get_ref<const Json::array_t&>();
      if (array.empty()) {
        out.append(std::string_view("[]"));
        return;
      }
      out.push_back('[');
      bool first = true;
      for (const Json& item : array) {
        if (!first) out.push_back(',');
        first = false;
        if (!compact) {
          out.push_back('\n');
          indent(depth + 2);
        }
        value(item, compact, depth + 2);
      }
      if (!compact) {
        out.push_back('\n');
        indent(depth);
      }
      out.push_back(']');
      return;
    }
    case Json::value_t::string:
      string(j.get_ref<const std::string&>());
      return;
    case Json::value_t::number_unsigned: {
      const fmt::format_int n(j.get<uint64_t>());
      out.append(n.data(), n.data() + n.size());
      return;
    }
    case Json::value_t::number_integer: {
      const fmt::format_int n(j.get<int64_t>());
      out.append(n.data(), n.data() + n.size());
      return;
    }
    case Json::value_t::boolean:
      out.append(j.get<bool>() ? std::string_view("true") : std::string_view("false"));
      return;
    case Json::value_t::null:
      out.append(std::string_view("null"));
      return;
    case Json::value_t::number_float:
      if (const double index = j.get<double>();
          records_ && index >= 0 && index < static_cast<double>(records_->size())) {
        element((*records_)[static_cast<size_t>(index)], compact, depth);
        return;
      }
      [[fallthrough]];
    default: {  // floating point, binary, discarded: as dump writes them
      const std::string dumped = j.dump();
      out.append(dumped.data(), dumped.data() + dumped.size());
      return;
    }
  }
}

}  // namespace v3c::cli
