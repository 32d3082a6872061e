// atlas_data: the payload of a V3C_AD unit, the NAL sample stream (ISO/IEC 23090-5 D.2) of
// an atlas sub-bitstream, read and written back as v3c_unit() does, for atlas 0.
#include "fuzz_main.hpp"
#include "fuzz_support.hpp"
#include "structure_mutation.hpp"
#include "v3c/syntax/v3c/v3c_unit_header.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  v3c::fuzz::nal_sample_stream({data, size}, v3c::V3C_AD);
  return 0;
}

namespace {
size_t mutate(uint8_t* data, size_t size, size_t max_size, uint32_t seed) {
  return v3c::fuzz::mutate_nal_sample_stream(data, size, max_size, seed, v3c::V3C_AD);
}
}  // namespace

V3C_FUZZ_STRUCTURE_MUTATOR(mutate)
