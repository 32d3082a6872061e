// SHA-256 of a file's bytes (through libavutil), as sha256sum prints it: 64 lowercase hex digits.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace v3c::decoder {

std::string sha256_hex(std::span<const uint8_t> bytes);

}  // namespace v3c::decoder
