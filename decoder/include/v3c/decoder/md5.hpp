// MD5 over bytes (through libavutil), as the conformance logs print it: 32 lowercase hex digits.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace v3c::decoder {

class Md5 {
 public:
  Md5();
  ~Md5();
  Md5(const Md5&) = delete;
  Md5& operator=(const Md5&) = delete;
  void add(std::span<const uint8_t> bytes);
  std::string hex();                 // finishes the hash
  std::array<uint8_t, 16> digest();  // finishes the hash: its 16 bytes

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::string md5_hex(std::span<const uint8_t> bytes);
std::array<uint8_t, 16> md5_digest(std::span<const uint8_t> bytes);

// A digest as lowercase hex digits, two a byte.
std::string hex_digest(std::span<const uint8_t> digest);

}  // namespace v3c::decoder
