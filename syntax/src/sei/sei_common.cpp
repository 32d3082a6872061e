// The descriptors of sei_common.hpp and their instantiations.
#include "v3c/syntax/sei/sei_common.hpp"

namespace v3c::sei_detail {

template <class V, class T>
Status u_v(V& v, uint64_t n, const Name& name, T& field) {
  if (n > 64)
    return v.fail(to_string(name) + " would take " + std::to_string(n) +
                  " bits; more than 64 is not supported");
  return v.u(static_cast<unsigned>(n), name, field);
}

template <class V, class T>
Status i_n(V& v, uint64_t n, const Name& name, T& field) {
  static_assert(std::is_signed_v<T>, "i(n) needs a signed field");
  if (n < 1 || n > 32)
    return v.fail(to_string(name) + " is i(" + std::to_string(n) +
                  "); widths of 1 to 32 bits are supported");
  const int64_t lo = -(int64_t{1} << (n - 1));
  const int64_t hi = (int64_t{1} << (n - 1)) - 1;
  const uint64_t mask = (uint64_t{1} << n) - 1;
  uint64_t raw = 0;
  if constexpr (!V::reading) {
    const auto x = static_cast<int64_t>(field);
    if (x < lo || x > hi)
      return v.fail(to_string(name) + " = " + std::to_string(x) + " does not fit in i(" +
                    std::to_string(n) + ")");
    raw = static_cast<uint64_t>(x) & mask;
  }
  TRY(v.u(static_cast<unsigned>(n), name, raw));
  if constexpr (V::reading) {
    const int64_t x = (raw >> (n - 1)) ? static_cast<int64_t>(raw) - static_cast<int64_t>(mask) - 1
                                       : static_cast<int64_t>(raw);
    if (x < std::numeric_limits<T>::min() || x > std::numeric_limits<T>::max())
      return v.fail(to_string(name) + " = " + std::to_string(x) +
                    " is out of the range this implementation supports");
    field = static_cast<T>(x);
  }
  return {};
}

template <class V, class S>
Status st(V& v, const Name& name, S& s) {
  if constexpr (V::reading) {
    const uint64_t n = st_length(v.bits());
    if (n == 0)
      return v.fail(to_string(name) + " is st(v), but no null byte ends it before the end of " +
                    "the payload");
    Bytes b;
    TRY(v.bytes(name, b, n));
    s.assign(b.view().begin(), b.view().end() - 1);
    return {};
  } else {
    if (s.find('\0') != std::string::npos)
      return v.fail(to_string(name) + " holds a null character, which st(v) cannot code");
    std::vector<uint8_t> raw(s.begin(), s.end());
    raw.push_back(0);
    const uint64_t n = raw.size();
    return v.bytes(name, Bytes(std::move(raw)), n);
  }
}

template <class V, class Vec>
Status ff_coded(V& v, const char* name, Vec& bytes, uint64_t& value) {
  value = 0;
  if constexpr (V::reading) bytes.clear();
  size_t i = 0;
  do {
    if constexpr (V::reading) {
      bytes.emplace_back();
    } else if (i >= bytes.size()) {
      return v.fail(std::string(name) + ": the structure holds no last byte below 0xFF");
    }
    TRY(v.u(8, name, bytes[i]));
    value += bytes[i];
  } while (bytes[i++] == 0xFF);
  if (i != bytes.size())
    return v.fail(std::string(name) + ": the structure holds bytes after the last one");
  return {};
}

template <class V, class B>
Status rest_of_payload(V& v, const Name& name, B& field, uint64_t payloadSize, uint64_t used) {
  uint64_t count = 0;
  if constexpr (V::reading) {
    if (used > payloadSize)
      return v.fail(to_string(name) + ": payloadSize " + std::to_string(payloadSize) +
                    " is smaller than the " + std::to_string(used) + " bytes before it");
    count = payloadSize - used;
  } else {
    count = field.size();
  }
  return v.bytes(name, field, count);
}

template Status ff_coded(Measurer&, const char*,
                         const std::vector<uint8_t, std::allocator<uint8_t> >&, uint64_t&);
template Status ff_coded(Reader&, const char*, std::vector<uint8_t, std::allocator<uint8_t> >&,
                         uint64_t&);
template Status ff_coded(Writer&, const char*,
                         const std::vector<uint8_t, std::allocator<uint8_t> >&, uint64_t&);
template Status ff_coded(Writer&, const char*, std::vector<uint8_t, std::allocator<uint8_t> >&,
                         uint64_t&);
template Status i_n(Measurer&, uint64_t, const Name&, const int&);
template Status i_n(Measurer&, uint64_t, const Name&, const short&);
template Status i_n(Reader&, uint64_t, const Name&, int&);
template Status i_n(Reader&, uint64_t, const Name&, short&);
template Status i_n(Writer&, uint64_t, const Name&, const int&);
template Status i_n(Writer&, uint64_t, const Name&, const short&);
template Status rest_of_payload(Measurer&, const Name&, const Bytes&, uint64_t, uint64_t);
template Status rest_of_payload(Reader&, const Name&, Bytes&, uint64_t, uint64_t);
template Status rest_of_payload(Writer&, const Name&, const Bytes&, uint64_t, uint64_t);
template Status st(Measurer&, const Name&, const std::string&);
template Status st(Reader&, const Name&, std::string&);
template Status st(Writer&, const Name&, const std::string&);
template Status u_v(Measurer&, uint64_t, const Name&, const uint64_t&);
template Status u_v(Reader&, uint64_t, const Name&, uint64_t&);
template Status u_v(Writer&, uint64_t, const Name&, const uint64_t&);

}  // namespace v3c::sei_detail
