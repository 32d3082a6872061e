// What every fuzz target shares. A target defines LLVMFuzzerTestOneInput and, when it has one,
// a structure-aware mutation registered with V3C_FUZZ_STRUCTURE_MUTATOR. Built with
// -DV3C_FUZZ=ON (clang) a target is a libFuzzer binary, whose custom mutator applies the
// structure-aware mutation with some probability and libFuzzer's own mutations otherwise.
// Built without it, fuzz_main.cpp gives the replay tool's main():
//
//   <target>_replay [--mutate N [--save DIR]] FILE_OR_DIR...
//
// replays every file (folders recursively); --mutate N also replays N structure-aware
// mutations of each input (so that the mutator runs in every test run too), --save keeps them.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace v3c::fuzz {

// Changes one syntax element of the input in data[0, size) and writes it back through the
// Writer into data (at most max_size bytes). Returns the new size, or 0 when the input does not
// parse or the changed structure cannot be written (data is then unchanged).
using StructureMutator = size_t (*)(uint8_t* data, size_t size, size_t max_size, uint32_t seed);

bool register_structure_mutator(StructureMutator m);
StructureMutator structure_mutator();

}  // namespace v3c::fuzz

#ifdef V3C_LIBFUZZER
extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);
// One mutation in two is structure-aware when it succeeds.
#define V3C_FUZZ_STRUCTURE_MUTATOR(fn)                                                   \
  extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size, \
                                            unsigned int seed) {                         \
    if ((seed & 1u) != 0) {                                                              \
      const size_t n = fn(data, size, max_size, seed >> 1);                              \
      if (n > 0) return n;                                                               \
    }                                                                                    \
    return LLVMFuzzerMutate(data, size, max_size);                                       \
  }
#else
#define V3C_FUZZ_STRUCTURE_MUTATOR(fn)                             \
  [[maybe_unused]] static const bool v3c_fuzz_mutator_registered = \
      v3c::fuzz::register_structure_mutator(fn);
#endif
