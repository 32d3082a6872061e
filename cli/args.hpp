// A small command-line parser: flags with values (-o OUT, --format=json), switches, positionals.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace v3c::cli {

enum Exit : int { kOk = 0, kUsage = 1, kIo = 2, kInvalid = 3, kNonConforming = 4 };

class Args {
 public:
  // `with_value`: options that take a value; `switches`: options that do not. Both by long name
  // ("--format"); "-o" is an alias of "--output".
  Args(std::vector<std::string> argv, std::set<std::string> with_value,
       std::set<std::string> switches);

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;  // the last one given
  std::vector<std::string> values(const std::string& name) const;   // all, in order
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> all_values_;
  std::vector<std::string> positional_;
  std::string error_;
};

}  // namespace v3c::cli
