// Writes a V3C sample stream back through the Writer: the header, then one unit at a time.
#pragma once

#include <cstdio>

#include "v3c/syntax/v3c/v3c_unit.hpp"

namespace v3c {

class StreamWriter {
 public:
  explicit StreamWriter(std::FILE* out) : out_(out) { context_.parameter_sets = &parameter_sets_; }

  [[nodiscard]] Status write_header(const SampleStreamV3cHeader& h);
  [[nodiscard]] Status write_unit(const SampleStreamV3cUnit& unit);
  uint64_t bytes_written() const { return written_; }

 private:
  [[nodiscard]] Status flush(BitWriter& bits);
  std::FILE* out_;
  SampleStreamV3cHeader header_;
  ParameterSetStore parameter_sets_;
  UnitContext context_;
  uint64_t written_ = 0;
};

// Sets every size field of a unit (ssvu_v3c_unit_size, NAL unit sizes, VPS extension lengths)
// from what its content measures, for streams built by hand. Parsed RBSPs are measured with
// the parameter sets of `sets` (those of earlier units; nullptr: none), which the unit's own
// parameter sets then update.
[[nodiscard]] Status finalize_sizes(SampleStreamV3cUnit& unit, ParameterSetStore* sets = nullptr);

}  // namespace v3c
