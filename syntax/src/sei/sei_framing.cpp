// The descriptors of sei_framing.hpp and their instantiations.
#include "v3c/syntax/sei/sei_framing.hpp"
#include "v3c/syntax/basemesh/base_mesh_sei.hpp"
#include "v3c/syntax/sei/sei.hpp"

namespace v3c::sei_detail {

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

}  // namespace v3c::sei_detail

namespace v3c {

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

template Status finalize_sei_message_of<AtlasSeiFamily, SeiMessage>(SeiMessage&,
                                                                    const AtlasSeiFamily::Context&);
template Status finalize_sei_message_of<BaseMeshSeiFamily, BaseMeshSeiMessage>(
    BaseMeshSeiMessage&, const BaseMeshSeiFamily::Context&);
template Status sei_message_of<AtlasSeiFamily, Measurer, const SeiMessage>(
    Measurer&, const SeiMessage&, const AtlasSeiFamily::Context&, uint64_t);
template Status sei_message_of<AtlasSeiFamily, Reader, SeiMessage>(Reader&, SeiMessage&,
                                                                   const AtlasSeiFamily::Context&,
                                                                   uint64_t);
template Status sei_message_of<AtlasSeiFamily, Writer, SeiMessage>(Writer&, SeiMessage&,
                                                                   const AtlasSeiFamily::Context&,
                                                                   uint64_t);
template Status sei_message_of<AtlasSeiFamily, Writer, const SeiMessage>(
    Writer&, const SeiMessage&, const AtlasSeiFamily::Context&, uint64_t);
template Status sei_message_of<BaseMeshSeiFamily, Reader, BaseMeshSeiMessage>(
    Reader&, BaseMeshSeiMessage&, const BaseMeshSeiFamily::Context&, uint64_t);
template Status sei_message_of<BaseMeshSeiFamily, Writer, BaseMeshSeiMessage>(
    Writer&, BaseMeshSeiMessage&, const BaseMeshSeiFamily::Context&, uint64_t);
template Status sei_message_of<BaseMeshSeiFamily, Writer, const BaseMeshSeiMessage>(
    Writer&, const BaseMeshSeiMessage&, const BaseMeshSeiFamily::Context&, uint64_t);

}  // namespace v3c
