// The descriptors of common.hpp and their instantiations.
#include "v3c/syntax/atlas/common.hpp"

namespace v3c {

template <class V, class Bits>
Status extension_data_flags(V& v, const char* name, Bits& bits) {
  if constexpr (V::reading) {
    bool more = false;
    while (v.more_rbsp_data(more)) {
      uint8_t b = 0;
      TRY(v.u(1, Name(name, bits.size()), b));
      bits.push_back(b);
    }
  } else {
    for (size_t i = 0; i < bits.size(); ++i) TRY(v.u(1, Name(name, i), bits[i]));
  }
  return {};
}

template Status extension_data_flags(Measurer&, const char*,
                                     const std::vector<uint8_t, std::allocator<uint8_t> >&);
template Status extension_data_flags(Measurer&, const char*,
                                     std::vector<uint8_t, std::allocator<uint8_t> >&);
template Status extension_data_flags(Reader&, const char*,
                                     std::vector<uint8_t, std::allocator<uint8_t> >&);
template Status extension_data_flags(Writer&, const char*,
                                     const std::vector<uint8_t, std::allocator<uint8_t> >&);
template Status extension_data_flags(Writer&, const char*,
                                     std::vector<uint8_t, std::allocator<uint8_t> >&);

}  // namespace v3c
