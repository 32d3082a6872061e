#include "tm_trace_sub_bitstreams.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace v3c::test::tm {

void report(const Comparison& c, const std::string& context) {
  for (const auto& f : c.failures) ADD_FAILURE() << f;
  if (!c.unmapped.empty()) {
    std::string list;
    for (const auto& u : c.unmapped) list += (list.empty() ? "" : ", ") + u;
    ADD_FAILURE() << context << ": trace names missing from the name table (scope/name): " << list;
  }
}

void compare_nal_sub_bitstream(const TraceBlock& block, const RecordedGroup& group,
                               uint64_t unit_start, const std::string& context,
                               const SubBitstreamTraceRules& rules) {
  const std::string ctx = context + " " + std::string(rules.label);
  std::map<std::string, uint64_t> nal_start;  // by nal_units[k] path
  std::vector<RecordedElement> payload;
  for (const auto& e : group.elements) {
    if (e.within("v3c_unit_header") || e.path == group.scope) continue;  // compared elsewhere
    // Our Reader reports each emulation_prevention_three_byte of a NAL unit as an element after
    // its RBSP. How the model positions a NAL unit's trace around one is unknown: none of the 13
    // streams' NAL sub-bitstreams has one. Report it rather than guess.
    if (e.base == "emulation_prevention_three_byte") {
      ADD_FAILURE() << ctx << ": " << describe(e)
                    << ": positions after an emulation prevention byte are not compared yet";
      continue;
    }
    if (e.base == "ssnu_nal_unit_size" && e.within("nal_units"))
      nal_start[e.path_to("nal_units")] = e.end();
    payload.push_back(e);
  }
  const auto origin = [&nal_start, unit_start](const RecordedElement& e) {
    if (!e.within("nal_units") || e.base == "ssnu_nal_unit_size") return unit_start;
    const auto it = nal_start.find(e.path_to("nal_units"));
    return it == nal_start.end() ? unit_start : it->second;
  };
  auto ours = coded_elements(payload);
  auto trace = block.elements_within(rules.payload_scope);
  EXPECT_FALSE(trace.empty()) << ctx;
  size_t nal_units = 0;
  for (const auto& t : trace)
    if (t.name == rules.size_name) ++nal_units;
  EXPECT_EQ(nal_units, nal_start.size()) << ctx << ": NAL units";
  if (rules.adjust) rules.adjust(block, trace, ours);
  CompareOptions o;
  o.context = ctx;
  o.names = rules.names;
  o.origin = origin;
  o.max_failures = 10;
  report(compare_elements(trace, ours, o), ctx);
}

}  // namespace v3c::test::tm
