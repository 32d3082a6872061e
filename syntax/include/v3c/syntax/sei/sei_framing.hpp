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

template <class Family, class V, class M>
Status sei_message_of(V& v, M& m, const typename Family::Context& ctx, size_t index);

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
Status finalize_sei_message_of(M& m, const typename Family::Context& ctx);

}  // namespace v3c
