// The SEI framing the atlas and base-mesh sub-bitstreams share: sei_rbsp (ISO/IEC 23090-5
// 8.3.6.4), sei_message (8.3.8) and the end of sei_payload (F.2.1), each over a payload table
// given as a Family:
//
//   struct Family {
//     using Context = ...;                   // what the payload body needs (prefix or suffix...)
//     static constexpr const char* kPayloadClause;  // the clause of its sei_payload()
//     static constexpr const char* kWhat;    // "the sei_payload", in failure messages
//     static const char* name(uint64_t payloadType);  // nullptr for a reserved type
//     template <class V, class P>
//     static Status body(V&, P&, uint64_t payloadType, uint64_t payloadSize, const Context&);
//   };
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "v3c/syntax/sei/sei_common.hpp"
#include "v3c/syntax/visitor.hpp"

namespace v3c {

template <class Data>
struct SeiPayloadOf {
  Data data;
  // The end of sei_payload(): more_data_in_payload() as read, then the length in bits and the
  // value of sp_reserved_payload_extension_data (in pieces of 64 bits, the last one shorter).
  bool more_data_in_payload = false;
  uint64_t sp_reserved_payload_extension_length = 0;
  std::vector<uint64_t> sp_reserved_payload_extension_data;
  bool operator==(const SeiPayloadOf&) const = default;
};

template <class Payload>
struct SeiMessageOf {
  std::vector<uint8_t> sm_payload_type_byte;  // 0xFF-extended, as in the stream
  std::vector<uint8_t> sm_payload_size_byte;
  uint64_t payloadType = 0;  // derived: the sum of sm_payload_type_byte
  uint64_t payloadSize = 0;  // derived: the sum of sm_payload_size_byte
  Payload payload;
  bool more_rbsp_data = false;  // more_rbsp_data() after this message, as read
  bool operator==(const SeiMessageOf&) const = default;
};

template <class Message>
struct SeiRbspOf {
  std::vector<Message> messages;
  bool operator==(const SeiRbspOf&) const = default;
};

namespace sei_detail {

// The end of sei_payload(): when the payload syntax stops before 8 * payloadSize bits, or off a
// byte boundary, the reserved extension data, sp_payload_bit_equal_to_one and the zero bits.
template <class V, class P>
Status sei_payload_end(V& v, P& p, uint64_t end) {
  if constexpr (V::reading) p.more_data_in_payload = !(v.byte_aligned() && v.position() == end);
  if (!p.more_data_in_payload) return {};
  if constexpr (V::reading) {
    const uint64_t last_one = last_one_bit(v.bits());
    p.sp_reserved_payload_extension_length = last_one < end ? last_one - v.position() : 0;
  }
  const uint64_t bits = p.sp_reserved_payload_extension_length;
  TRY(v.resize(p.sp_reserved_payload_extension_data, (bits + 63) / 64, 1,
               "sp_reserved_payload_extension_data"));
  for (uint64_t i = 0; i * 64 < bits; ++i) {
    const auto n = static_cast<unsigned>(bits - i * 64 < 64 ? bits - i * 64 : 64);
    const Name name = bits <= 64 ? Name("sp_reserved_payload_extension_data")
                                 : Name("sp_reserved_payload_extension_data", i);
    TRY(v.u(n, name, p.sp_reserved_payload_extension_data[i]));
  }
  if (bits > 0)
    v.diagnose(Severity::info, "sei-payload-extension",
               std::to_string(bits) + " bits of sp_reserved_payload_extension_data");
  uint8_t one = 1;
  TRY(v.fixed(1, "sp_payload_bit_equal_to_one", one, 1));
  const auto k = static_cast<unsigned>((8 - (v.position() & 7)) & 7);
  uint8_t zeros = 0;
  if (k) TRY(v.fixed(k, "sp_payload_bit_equal_to_zero", zeros, 0));
  return {};
}

}  // namespace sei_detail

template <class Family, class V, class P>
Status sei_payload_of(V& v, P& p, uint64_t payloadType, uint64_t payloadSize,
                      const typename Family::Context& ctx) {
  auto scope = v.scope("sei_payload", Family::kPayloadClause);
  const uint64_t end = v.position() + 8 * payloadSize;
  TRY(Family::body(v, p, payloadType, payloadSize, ctx));
  return sei_detail::sei_payload_end(v, p, end);
}

template <class Family, class V, class M>
Status sei_message_of(V& v, M& m, const typename Family::Context& ctx, size_t index) {
  auto scope = v.scope(Name("sei_message", index), "ISO/IEC 23090-5 8.3.8");
  uint64_t type = 0;
  uint64_t size = 0;
  TRY(sei_detail::ff_coded(v, "sm_payload_type_byte", m.sm_payload_type_byte, type));
  TRY(v.infer("payloadType", m.payloadType, type, Family::name));
  TRY(sei_detail::ff_coded(v, "sm_payload_size_byte", m.sm_payload_size_byte, size));
  TRY(v.infer("payloadSize", m.payloadSize, size));
  const char* name = Family::name(type);
  v.attribute("payload_name", name ? name : "reserved");
  const std::string what = std::string(Family::kWhat) + " of payloadType " + std::to_string(type) +
                           " (" + (name ? name : "reserved") + ")";
  Range r;
  TRY(v.enter(size, what.c_str(), r));
  TRY(sei_payload_of<Family>(v, m.payload, type, size, ctx));
  return v.leave(r);
}

// `after(message, ctx)` may change the context for the messages that follow (the atlas's
// buffering period sets the HRD lengths of its frame timing).
template <class Family, class V, class S, class After>
Status sei_rbsp_of(V& v, S& s, typename Family::Context ctx, After after) {
  auto scope = v.scope("sei_rbsp", "ISO/IEC 23090-5 8.3.6.4");
  if constexpr (V::reading) s.messages.clear();
  size_t i = 0;
  do {
    if constexpr (V::reading) {
      TRY(v.append(s.messages, "SEI messages"));
    } else if (i >= s.messages.size()) {
      return v.fail("sei_rbsp: more_rbsp_data is set after the last message of the structure");
    }
    TRY(sei_message_of<Family>(v, s.messages[i], ctx, i));
    after(s.messages[i], ctx);
    ++i;
  } while (v.more_rbsp_data(s.messages[i - 1].more_rbsp_data));
  if (i != s.messages.size())
    return v.fail("sei_rbsp: the structure holds " + std::to_string(s.messages.size()) +
                  " messages but more_rbsp_data ends it after " + std::to_string(i));
  return v.rbsp_trailing_bits();
}

// Fills in the derived and framing fields of a message built by hand from payloadType and the
// payload: sm_payload_type_byte, payloadSize, sm_payload_size_byte, more_data_in_payload (set
// when the payload does not end on a byte boundary or carries extension data).
template <class Family, class M>
Status finalize_sei_message_of(M& m, const typename Family::Context& ctx) {
  m.sm_payload_type_byte = sei_detail::ff_code(m.payloadType);
  Measurer body;
  TRY(Family::body(body, m.payload, m.payloadType, 0, ctx));
  auto& p = m.payload;
  uint64_t bits = body.bits() + p.sp_reserved_payload_extension_length;
  if (p.sp_reserved_payload_extension_length > 0 || bits % 8 != 0) p.more_data_in_payload = true;
  if (p.more_data_in_payload) bits = (bits + 1 + 7) / 8 * 8;
  m.payloadSize = bits / 8;
  m.sm_payload_size_byte = sei_detail::ff_code(m.payloadSize);
  return {};
}

}  // namespace v3c
