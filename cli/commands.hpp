// The subcommands of `v3c`. Each takes its arguments (without the subcommand) and returns the
// process exit code (see Exit in args.hpp).
#pragma once

#include <string>
#include <vector>

namespace v3c::cli {

int parse_command(const std::vector<std::string>& args);
int rewrite_command(const std::vector<std::string>& args);
int extract_command(const std::vector<std::string>& args);
int decode_command(const std::vector<std::string>& args);
int stats_command(const std::vector<std::string>& args);
int diff_command(const std::vector<std::string>& args);
int check_command(const std::vector<std::string>& args);
int conform_command(const std::vector<std::string>& args);
int hash_command(const std::vector<std::string>& args);

}  // namespace v3c::cli
