// The descriptors of varint.hpp and their instantiations.
#include "v3c/syntax/meshcodec/varint.hpp"

namespace v3c::varint::detail {

template <class V>
Status read_groups(V& v, const Name& name, const char* desc, Order order, uint64_t& value,
                   unsigned& count) {
  const uint64_t start = v.file_bit();
  if (!v.byte_aligned())
    return v.fail(to_string(name) + ": " + desc + " must start on a byte boundary");
  value = 0;
  count = 0;
  std::array<uint8_t, kMaxGroups> b{};
  for (bool more = true; more;) {
    if (count == kMaxGroups)
      return v.fail_at(start, to_string(name) + ": " + desc + " is longer than " +
                                  std::to_string(kMaxGroups) + " bytes");
    if (v.bits_left() < 8)
      return v.fail_at(start, to_string(name) + ": " + desc + " runs past the end (" +
                                  std::to_string(count) + " bytes read, no last byte)");
    std::span<const uint8_t> one;
    TRY(v.take_raw(1, one));
    b[count] = one[0];
    more = (one[0] & 0x80) != 0;
    ++count;
  }
  for (unsigned j = 0; j < count; ++j) {
    const unsigned idx = order == Order::msb_first ? j : count - 1 - j;
    value = (value << 7) | (b[idx] & 0x7fu);
  }
  const uint8_t top = order == Order::msb_first ? b[0] : b[count - 1];
  const bool longer = count > 1 && (top & 0x7f) == 0;
  v.varint_read(count, longer);
  if (longer)
    v.diagnose(Severity::warning, "varint-not-minimal",
               to_string(name) + ": " + desc + " of " + std::to_string(count) +
                   " bytes has a leading zero group");
  return {};
}

template <class V>
Status write_groups(V& v, const Name& name, const char* desc, Order order, uint64_t x,
                    unsigned& count) {
  if (!v.byte_aligned())
    return v.fail(to_string(name) + ": " + desc + " must start on a byte boundary");
  count = std::max(groups_needed(x), v.varint_written_length());
  if (count > kMaxGroups)
    return v.fail(to_string(name) + " = " + std::to_string(x) + " does not fit in " + desc);
  std::array<uint8_t, kMaxGroups> b{};
  for (unsigned j = 0; j < count; ++j) {
    const unsigned shift = order == Order::msb_first ? 7 * (count - 1 - j) : 7 * j;
    b[j] = static_cast<uint8_t>(((x >> shift) & 0x7fu) | (j + 1 < count ? 0x80u : 0u));
  }
  v.put_raw(std::span<const uint8_t>(b.data(), count));
  return {};
}

template <class V>
Status code(V& v, const Name& name, const char* desc, Order order, uint64_t& x, unsigned& count) {
  if constexpr (V::reading) {
    return read_groups(v, name, desc, order, x, count);
  } else {
    return write_groups(v, name, desc, order, x, count);
  }
}

template <class V, class T>
Status store(V& v, const Name& name, T& field, uint64_t x, uint64_t bit) {
  if (x > static_cast<uint64_t>(std::numeric_limits<T>::max()))
    return v.fail_at(bit, to_string(name) + " = " + std::to_string(x) + " is too large");
  field = static_cast<T>(x);
  return {};
}

}  // namespace v3c::varint::detail

namespace v3c::varint {

template <class V, class T>
Status vu(V& v, const Name& name, T& field) {
  static_assert(std::is_unsigned_v<T>, "vu(v) needs an unsigned field");
  const uint64_t bit = v.file_bit();
  uint64_t x = static_cast<uint64_t>(field);
  unsigned count = 0;
  TRY(detail::code(v, name, "vu(v)", Order::msb_first, x, count));
  if constexpr (V::reading) TRY(detail::store(v, name, field, x, bit));
  v.note_element(name, Desc::u, 8 * count, bit, 8 * uint64_t{count}, x);
  return {};
}

template <class V, class T>
Status vi(V& v, const Name& name, T& field) {
  static_assert(std::is_signed_v<T>, "vi(v) needs a signed field");
  const uint64_t bit = v.file_bit();
  const int64_t s = static_cast<int64_t>(field);
  uint64_t x = s >= 0 ? 2 * static_cast<uint64_t>(s) : 2 * static_cast<uint64_t>(-(s + 1)) + 1;
  unsigned count = 0;
  TRY(detail::code(v, name, "vi(v)", Order::msb_first, x, count));
  const int64_t y = (x & 1) ? -static_cast<int64_t>(x >> 1) - 1 : static_cast<int64_t>(x >> 1);
  if constexpr (V::reading) {
    if (y < std::numeric_limits<T>::min() || y > std::numeric_limits<T>::max())
      return v.fail_at(bit, to_string(name) + " = " + std::to_string(y) + " is out of range");
    field = static_cast<T>(y);
  }
  // The value in two's complement (note_element has no signedness).
  v.note_element(name, Desc::u, 8 * count, bit, 8 * uint64_t{count}, static_cast<uint64_t>(y));
  return {};
}

template <class V, class T>
Status leb128(V& v, const Name& name, T& field) {
  static_assert(std::is_unsigned_v<T>, "a Draco varint needs an unsigned field");
  const uint64_t bit = v.file_bit();
  uint64_t x = static_cast<uint64_t>(field);
  unsigned count = 0;
  TRY(detail::code(v, name, "varint", Order::lsb_first, x, count));
  if constexpr (V::reading) TRY(detail::store(v, name, field, x, bit));
  v.note_element(name, Desc::u, 8 * count, bit, 8 * uint64_t{count}, x);
  return {};
}

template <class V, class T>
Status le16(V& v, const Name& name, T& field) {
  static_assert(std::is_same_v<std::remove_const_t<T>, uint16_t>, "UI16 needs a uint16_t field");
  const uint64_t bit = v.file_bit();
  if (!v.byte_aligned()) return v.fail(to_string(name) + ": UI16 must start on a byte boundary");
  if constexpr (V::reading) {
    if (v.bits_left() < 16) return v.fail(to_string(name) + ": UI16 runs past the end");
    std::span<const uint8_t> two;
    TRY(v.take_raw(2, two));
    field = static_cast<uint16_t>(two[0] | (two[1] << 8));
  } else {
    const std::array<uint8_t, 2> two{static_cast<uint8_t>(field & 0xffu),
                                     static_cast<uint8_t>(field >> 8)};
    v.put_raw(two);
  }
  v.note_element(name, Desc::u, 16, bit, 16, field);
  return {};
}

}  // namespace v3c::varint

namespace v3c::varint::detail {

template Status code(Measurer&, const Name&, const char*, varint::Order, uint64_t&, unsigned int&);
template Status code(Reader&, const Name&, const char*, varint::Order, uint64_t&, unsigned int&);
template Status code(Writer&, const Name&, const char*, varint::Order, uint64_t&, unsigned int&);
template Status store(Reader&, const Name&, unsigned int&, uint64_t, uint64_t);

}  // namespace v3c::varint::detail

namespace v3c::varint {

template Status le16(Measurer&, const Name&, const unsigned short&);
template Status le16(Measurer&, const Name&, unsigned short&);
template Status le16(Reader&, const Name&, unsigned short&);
template Status le16(Writer&, const Name&, const unsigned short&);
template Status le16(Writer&, const Name&, unsigned short&);
template Status leb128(Measurer&, const Name&, const unsigned int&);
template Status leb128(Measurer&, const Name&, unsigned int&);
template Status leb128(Reader&, const Name&, unsigned int&);
template Status leb128(Writer&, const Name&, const unsigned int&);
template Status leb128(Writer&, const Name&, unsigned int&);
template Status vi(Measurer&, const Name&, const int&);
template Status vi(Measurer&, const Name&, int&);
template Status vi(Reader&, const Name&, int&);
template Status vi(Writer&, const Name&, const int&);
template Status vi(Writer&, const Name&, int&);
template Status vu(Measurer&, const Name&, const unsigned int&);
template Status vu(Measurer&, const Name&, unsigned int&);
template Status vu(Reader&, const Name&, unsigned int&);
template Status vu(Writer&, const Name&, const unsigned int&);
template Status vu(Writer&, const Name&, unsigned int&);

}  // namespace v3c::varint
