#include "malformed/corrupt.hpp"

#include <algorithm>
#include <stdexcept>

namespace v3c::malformed {
namespace {

const UnitLayout& unit_at(const StreamLayout& l, const Json& j) {
  const auto k = j.at("unit").get<size_t>();
  if (k >= l.units.size()) throw std::out_of_range("no unit " + std::to_string(k));
  return l.units[k];
}

const NalLayout& nal_at(const UnitLayout& u, const Json& j) {
  const auto k = j.at("nal").get<size_t>();
  if (k >= u.nals.size()) throw std::out_of_range("no NAL unit " + std::to_string(k));
  return u.nals[k];
}

void put_big_endian(std::vector<uint8_t>& d, uint64_t at, unsigned n, uint64_t x) {
  for (unsigned i = 0; i < n; ++i) d[at + n - 1 - i] = static_cast<uint8_t>(x >> (8 * i));
}

uint64_t size_value(const Json& v, unsigned bytes) {
  if (v.is_string() && v == "max")
    return bytes >= 8 ? ~uint64_t{0} : (uint64_t{1} << (8 * bytes)) - 1;
  return v.get<uint64_t>();
}

void set_bits(std::vector<uint8_t>& d, uint64_t bit, unsigned n, uint64_t value) {
  for (unsigned i = 0; i < n; ++i) {
    const uint64_t b = bit + i;
    const auto mask = static_cast<uint8_t>(0x80u >> (b % 8));
    if ((value >> (n - 1 - i)) & 1u) {
      d[b / 8] |= mask;
    } else {
      d[b / 8] &= static_cast<uint8_t>(~mask);
    }
  }
}

std::vector<bool> bits_of(const std::vector<uint8_t>& bytes) {
  std::vector<bool> out;
  for (uint8_t b : bytes)
    for (int i = 7; i >= 0; --i) out.push_back(((b >> i) & 1) != 0);
  return out;
}

// Replaces `len` bits at bit `at` of the RBSP of a NAL unit (its bytes after the 2-byte header,
// taken as they are: the corpus edits NAL units without emulation prevention bytes) by `bits`,
// then ends it again with rbsp_trailing_bits and fixes the NAL unit and V3C unit sizes.
std::string replace_rbsp_bits(const Json& op, const StreamLayout& l, std::vector<uint8_t>& d) {
  const UnitLayout& u = unit_at(l, op);
  const NalLayout& n = nal_at(u, op);
  const std::vector<uint8_t> payload(d.begin() + static_cast<long>(n.header + 2),
                                     d.begin() + static_cast<long>(n.header + n.size));
  std::vector<bool> bits = bits_of(payload);
  while (!bits.empty() && !bits.back()) bits.pop_back();  // rbsp_alignment_zero_bit
  if (bits.empty()) return "the NAL unit has no rbsp_stop_one_bit";
  bits.pop_back();  // rbsp_stop_one_bit
  const auto at = op.at("bit").get<size_t>(), len = op.at("len").get<size_t>();
  if (at + len > bits.size()) return "the bits to replace are not in the RBSP";
  std::vector<bool> repl;
  for (char c : op.at("bits").get<std::string>()) repl.push_back(c == '1');
  bits.erase(bits.begin() + static_cast<long>(at), bits.begin() + static_cast<long>(at + len));
  bits.insert(bits.begin() + static_cast<long>(at), repl.begin(), repl.end());
  bits.push_back(true);
  while (bits.size() % 8) bits.push_back(false);
  std::vector<uint8_t> out(bits.size() / 8, 0);
  for (size_t i = 0; i < bits.size(); ++i)
    if (bits[i]) out[i / 8] |= static_cast<uint8_t>(0x80u >> (i % 8));
  for (size_t i = 2; i < out.size(); ++i)
    if (out[i - 2] == 0 && out[i - 1] == 0 && out[i] <= 3)
      return "the edit needs emulation prevention";
  const uint64_t new_nal = 2 + out.size();
  if (u.nal_size_bytes < 8 && new_nal >> (8 * u.nal_size_bytes))
    return "the NAL size field is too small";
  const auto delta = static_cast<int64_t>(new_nal) - static_cast<int64_t>(n.size);
  const uint64_t new_unit = static_cast<uint64_t>(static_cast<int64_t>(u.size) + delta);
  if (l.size_bytes < 8 && new_unit >> (8 * l.size_bytes)) return "the unit size field is too small";
  d.erase(d.begin() + static_cast<long>(n.header + 2),
          d.begin() + static_cast<long>(n.header + n.size));
  d.insert(d.begin() + static_cast<long>(n.header + 2), out.begin(), out.end());
  put_big_endian(d, n.size_at, u.nal_size_bytes, new_nal);
  put_big_endian(d, u.size_at, l.size_bytes, new_unit);
  return {};
}

std::vector<uint8_t> slice(const std::vector<uint8_t>& d, uint64_t from, uint64_t to) {
  return {d.begin() + static_cast<long>(from), d.begin() + static_cast<long>(to)};
}

// Units a and b (a < b) exchange places; what is between them stays.
void swap_blocks(std::vector<uint8_t>& d, uint64_t a0, uint64_t a1, uint64_t b0, uint64_t b1) {
  std::vector<uint8_t> out = slice(d, 0, a0);
  for (const auto& part :
       {slice(d, b0, b1), slice(d, a1, b0), slice(d, a0, a1), slice(d, b1, d.size())})
    out.insert(out.end(), part.begin(), part.end());
  d = std::move(out);
}

}  // namespace

uint64_t resolve_bit(const Json& a, const StreamLayout& l) {
  uint64_t base = 0;
  if (a.value("end_of_file", false)) {
    base = l.file_size;
  } else if (a.contains("unit")) {
    const UnitLayout& u = unit_at(l, a);
    const std::string field = a.value("field", "header");
    if (a.contains("nal")) {
      const NalLayout& n = nal_at(u, a);
      base = field == "size" ? n.size_at : field == "payload" ? n.header + 2 : n.header;
    } else {
      base = field == "size" ? u.size_at : field == "payload" ? u.header + 4 : u.header;
    }
  }
  return 8 * (base + a.value("byte", uint64_t{0})) + a.value("bit", uint64_t{0});
}

std::string apply(const Json& op, const StreamLayout& l, std::vector<uint8_t>& d) {
  const std::string kind = op.at("op");
  if (kind == "truncate") {
    d.resize(resolve_bit(op.at("at"), l) / 8);
  } else if (kind == "cut_unit") {  // unit K keeps its bytes before "at"; its size follows
    const UnitLayout& u = unit_at(l, op);
    const uint64_t at = resolve_bit(op.at("at"), l) / 8;
    d.erase(d.begin() + static_cast<long>(at), d.begin() + static_cast<long>(u.header + u.size));
    put_big_endian(d, u.size_at, l.size_bytes, at - u.header);
  } else if (kind == "set_bits") {
    set_bits(d, resolve_bit(op.at("at"), l), op.at("len").get<unsigned>(),
             op.at("value").get<uint64_t>());
  } else if (kind == "xor") {
    d[resolve_bit(op.at("at"), l) / 8] ^= op.at("mask").get<uint8_t>();
  } else if (kind == "set_unit_size") {
    const UnitLayout& u = unit_at(l, op);
    put_big_endian(d, u.size_at, l.size_bytes, size_value(op.at("value"), l.size_bytes));
  } else if (kind == "set_nal_size") {
    const UnitLayout& u = unit_at(l, op);
    put_big_endian(d, nal_at(u, op).size_at, u.nal_size_bytes,
                   size_value(op.at("value"), u.nal_size_bytes));
  } else if (kind == "swap_units") {
    const auto k = op.at("units").get<std::vector<size_t>>();
    const UnitLayout &a = l.units.at(std::min(k[0], k[1])), &b = l.units.at(std::max(k[0], k[1]));
    swap_blocks(d, a.size_at, a.header + a.size, b.size_at, b.header + b.size);
  } else if (kind == "swap_nals") {
    const UnitLayout& u = unit_at(l, op);
    const auto k = op.at("nals").get<std::vector<size_t>>();
    const NalLayout &a = u.nals.at(std::min(k[0], k[1])), &b = u.nals.at(std::max(k[0], k[1]));
    swap_blocks(d, a.size_at, a.header + a.size, b.size_at, b.header + b.size);
  } else if (kind == "replace_rbsp_bits") {
    return replace_rbsp_bits(op, l, d);
  } else {
    return "unknown corruption '" + kind + "'";
  }
  return {};
}

}  // namespace v3c::malformed
