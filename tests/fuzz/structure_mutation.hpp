// Structure-aware mutations: the input is parsed, one syntax element takes another value
// (Writer::ElementEdit), the structure is brought in line with it (inferred values, counts,
// then every size field through finalize_sizes) and written back through the Writer. Each
// returns the size of the mutated input written into data, or 0 when it could not make one.
#pragma once

#include <cstddef>
#include <cstdint>

namespace v3c::fuzz {

size_t mutate_v3c_stream(uint8_t* data, size_t size, size_t max_size, uint32_t seed);
size_t mutate_nal_sample_stream(uint8_t* data, size_t size, size_t max_size, uint32_t seed,
                                uint8_t unit_type);
size_t mutate_video_sub_bitstream(uint8_t* data, size_t size, size_t max_size, uint32_t seed);
size_t mutate_mesh_codec(uint8_t* data, size_t size, size_t max_size, uint32_t seed,
                         uint64_t codec_id);

}  // namespace v3c::fuzz
