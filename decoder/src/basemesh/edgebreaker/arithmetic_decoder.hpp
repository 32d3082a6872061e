// The binary arithmetic decoder of MPEG Edgebreaker (ISO/IEC 23090-29 Annex I, the Dirac-style
// coder of the test model's schroarith): 32-bit range and code, adaptive contexts of one 16-bit
// probability of a 0 bin, starting at one half. Reading past the end of the packet reads 0xFF
// bytes, as the model does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace v3c::decoder::edgebreaker {

using Context = uint16_t;
inline constexpr Context kContextStart = 0x8000;

class ArithmeticDecoder {
 public:
  void start(std::span<const uint8_t> packet);
  unsigned decode(Context& context);  // an adaptive bin
  unsigned decode_bypass();           // an equiprobable bin: the same steps, the state discarded
  // Bytes taken past the end of the packet (0xFF each).
  uint64_t overrun() const { return overrun_; }

 private:
  uint32_t next_byte();
  std::span<const uint8_t> packet_;
  size_t position_ = 0;
  uint64_t overrun_ = 0;
  uint32_t range_ = 0;
  uint32_t code_ = 0;
  int counter_ = 0;
};

}  // namespace v3c::decoder::edgebreaker
