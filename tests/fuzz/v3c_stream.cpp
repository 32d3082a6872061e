// v3c_stream: a whole V3C sample stream, as `v3c parse` reads it (every sink attached); each unit
// that parses with no error diagnostic is written back and must give its bytes back.
#include "fuzz_main.hpp"
#include "fuzz_support.hpp"
#include "structure_mutation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  v3c::fuzz::v3c_stream({data, size});
  return 0;
}

V3C_FUZZ_STRUCTURE_MUTATOR(v3c::fuzz::mutate_v3c_stream)
