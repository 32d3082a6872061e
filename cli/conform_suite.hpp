// v3c conform SUITE.json (a suite run) and v3c conform --make-suite (a manifest written from
// streams and their reference logs): docs/conformance.md.
#pragma once

#include <string>
#include <vector>

#include "args.hpp"

namespace v3c::cli {

int run_suite_command(const Args& args, const std::vector<std::string>& argv);
int make_suite_command(const Args& args);

}  // namespace v3c::cli
