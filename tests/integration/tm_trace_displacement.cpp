// The AC-displacement sub-bitstream as the V-DMC test model v14 traces it: names and tracing
// differences.
#include "tm_trace_sub_bitstreams.hpp"

namespace v3c::test::tm {

const SubBitstreamTraceRules& displacement_trace_rules() {
  static const SubBitstreamTraceRules rules{
      "AC-displacement sub-bitstream", "v3cUnitPayload(V3C_ADD)", "DISPL_NALUSIZE", {}, {}};
  return rules;
}

}  // namespace v3c::test::tm
