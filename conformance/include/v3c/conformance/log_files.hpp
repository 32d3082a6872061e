// The reference decoder's conformance-log files: their names, and the expected checks a directory
// of them gives.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "v3c/conformance/suite.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::conformance {

// The V-DMC reference decoder's: <stem>_GOF_0_conformance_dec_<kind>.txt for atlas 0,
// <stem>_atlas<j>_GOF_0_... for atlas j; <stem>_conformance_dec_<kind>.txt for a log of the
// whole stream (bitstream_md5). The V-PCC reference decoder's (TMC2): <stem>_dec_<kind>.txt,
// kind one of atlas_log, tile_log, picture_log, hls_md5, bitstream_md5, pcframe_log and
// rec_pcframe_log (<stem>_atlas<j>_dec_<kind>.txt for atlas j: TMC2 logs atlas 0 only).
struct LogFileName {
  std::string stem;
  uint32_t atlas_id = 0;
  std::string kind;
  bool whole_stream = false;
  bool tmc2 = false;
};

std::string log_file_name(const LogFileName& name);
std::optional<LogFileName> parse_log_file_name(std::string_view file_name);

// The conformance logs in `dir` of the stream `stem`; where there are none of it but the logs of
// one stream, those (a modified copy of a stream checked against the original's logs), and
// `stem` is set to that stream's. Sorted by name; an error when there is none.
Status find_logs(const std::filesystem::path& dir, std::string& stem,
                 std::vector<std::filesystem::path>& out);

// Every value of those logs, as expected checks (log_entries).
Status log_checks(const std::vector<std::filesystem::path>& files, std::vector<ExpectedCheck>& out);

}  // namespace v3c::conformance
