// How the V-DMC test model traces each NAL sub-bitstream (atlas, base mesh, AC displacement),
// for comparing a V3C unit's elements with its v3cUnitPayload block of the HLS trace.
#pragma once

#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "support/tm_trace.hpp"

namespace v3c::test::tm {

struct SubBitstreamTraceRules {
  std::string_view label;          // "atlas sub-bitstream": leads every failure
  std::string_view payload_scope;  // the trace scope holding the unit: "v3cUnitPayload(V3C_AD)"
  std::string_view size_name;      // the trace name of ssnu_nal_unit_size: "AD_NALUSIZE"
  std::span<const NameRule> names;
  // Where the model traces differently from the syntax: adjusts the trace's elements and ours
  // (coded elements, in order) before they are compared. Empty: no adjustment.
  std::function<void(const TraceBlock& block, std::vector<TraceElement>& trace,
                     std::vector<RecordedElement>& ours)>
      adjust;
};

// The rules of each sub-bitstream; a table of no names means the comparison is not written yet.
const SubBitstreamTraceRules& atlas_trace_rules();
const SubBitstreamTraceRules& base_mesh_trace_rules();
const SubBitstreamTraceRules& displacement_trace_rules();

// Compares a V3C unit carrying a NAL sample stream with its block of the HLS trace. Positions
// restart in the trace at each NAL unit: the sample-stream NAL header and every
// ssnu_nal_unit_size end where the unit starting at its v3c_unit_header (bit `unit_start`) puts
// them, the NAL unit header and the RBSP count from the first byte of the NAL unit.
void compare_nal_sub_bitstream(const TraceBlock& block, const RecordedGroup& group,
                               uint64_t unit_start, const std::string& context,
                               const SubBitstreamTraceRules& rules);

// Failures of a comparison as test failures; trace names without a rule as one more.
void report(const Comparison& c, const std::string& context);

}  // namespace v3c::test::tm
