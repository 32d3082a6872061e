// The base-mesh sub-bitstream as the V-DMC test model v14 traces it: names and tracing differences.
#include "tm_trace_sub_bitstreams.hpp"

namespace v3c::test::tm {

const SubBitstreamTraceRules& base_mesh_trace_rules() {
  static const SubBitstreamTraceRules rules{
      "base-mesh sub-bitstream", "v3cUnitPayload(V3C_BMD)", "BM_NALUSIZE", {}, {}};
  return rules;
}

}  // namespace v3c::test::tm
