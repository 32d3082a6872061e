#include "args.hpp"

namespace v3c::cli {

Args::Args(std::vector<std::string> argv, std::set<std::string> with_value,
           std::set<std::string> switches) {
  for (size_t i = 0; i < argv.size(); ++i) {
    std::string a = argv[i];
    if (a == "-o") a = "--output";
    if (a == "-h") a = "--help";
    if (a == "-v") a = "--verbose";
    if (a == "-j") a = "--jobs";
    if (a.size() > 2 && a.starts_with("-j") && a[2] != '-') a = "--jobs=" + a.substr(2);
    if (a.size() < 2 || a[0] != '-' || a == "-") {
      positional_.push_back(a);
      continue;
    }
    if (a == "--") {
      positional_.insert(positional_.end(), argv.begin() + static_cast<long>(i) + 1, argv.end());
      break;
    }
    std::string name = a;
    std::optional<std::string> inline_value;
    if (const auto eq = a.find('='); eq != std::string::npos) {
      name = a.substr(0, eq);
      inline_value = a.substr(eq + 1);
    }
    if (with_value.count(name)) {
      if (inline_value) {
        values_[name] = *inline_value;
      } else if (i + 1 < argv.size()) {
        values_[name] = argv[++i];
      } else {
        error_ = "option " + name + " needs a value";
        return;
      }
      all_values_[name].push_back(values_[name]);
    } else if (switches.count(name) && !inline_value) {
      values_[name] = "";
    } else {
      error_ = "unknown option " + a;
      return;
    }
  }
}

std::vector<std::string> Args::values(const std::string& name) const {
  auto it = all_values_.find(name);
  return it == all_values_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

}  // namespace v3c::cli
