#include "v3c/syntax/visitor.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace v3c {

std::string Visitor::path() const {
  std::string s;
  for (const auto& p : path_) {
    if (!s.empty()) s += '.';
    s += to_string(p.name);
  }
  return s;
}

Status Visitor::fail_at(uint64_t bit, std::string message) const {
  return Status(Error{std::move(message), path(), bit});
}

void Visitor::diagnose(Severity severity, const char* code, std::string message) {
  if (!sink_) return;
  sink_->diagnostic(
      Diagnostic{severity, code, current_clause(), std::move(message), path(), file_bit()});
}

void Visitor::diagnose_at_file_bit(uint64_t file_bit, Severity severity, const char* code,
                                   std::string message) {
  if (!sink_) return;
  sink_->diagnostic(
      Diagnostic{severity, code, current_clause(), std::move(message), path(), file_bit});
}

void Visitor::report(const Status& failure, const char* code) {
  if (!sink_ || failure.ok()) return;
  const Error& e = failure.error();
  sink_->diagnostic(Diagnostic{Severity::error, code, current_clause(), e.message, e.path, e.bit});
}

// ---------------------------------------------------------------------------------------- Reader

Status Reader::truncated(const Name& name, const std::string& desc, uint64_t start) {
  // An Exp-Golomb read that fails inside the data stopped at its 33rd leading zero bit.
  if (br_.position() < br_.end())
    return fail_at(map_.file_bit(start),
                   fmt::format("{} {} starts with more than 32 zero bits: longer than any code "
                               "of a value up to 2^32 - 2, the largest the standard allows",
                               to_string(name), desc));
  const uint64_t left = br_.end() - start;
  return fail_at(map_.file_bit(start),
                 fmt::format("unexpected end of data reading {} {}: {} bit{} left", to_string(name),
                             desc, left, left == 1 ? "" : "s"));
}

std::string Reader::value_too_large(const Name& name, uint64_t x) {
  return fmt::format("{} = {} is out of the range this implementation supports", to_string(name),
                     x);
}

void Reader::diagnose_at(uint64_t pos, Severity s, const char* code, std::string msg) {
  if (!sink_) return;
  sink_->diagnostic(
      Diagnostic{s, code, current_clause(), std::move(msg), path(), map_.file_bit(pos)});
}

Status Reader::charge(uint64_t bytes, const char* what) {
  const Limits& l = limits();
  if (!fits_memory(bytes))
    return fail(
        fmt::format("{}: {} more would take the memory held for this stream to {} bytes, "
                    "over the limit of {} (raise it with {})",
                    what, describe_bytes(bytes), budget_->used + bytes,
                    describe_bytes(l.max_memory), kMaxMemoryOption));
  budget_->used += bytes;
  return {};
}

Status Reader::count_exceeded(uint64_t count, const char* what) const {
  return fail(fmt::format("{} count {} exceeds the limit of {} entries (raise it with {})", what,
                          count, limits().max_count, kMaxCountOption));
}

Status Reader::bytes(const Name& name, Bytes& field, uint64_t count) {
  const uint64_t start = br_.position();
  if (count > br_.bits_left() / 8)
    return fail(fmt::format("{} of {} bytes runs past the end: {} bytes left", to_string(name),
                            count, br_.bits_left() / 8));
  if (br_.byte_aligned()) {
    field = Bytes(std::span<const uint8_t>(br_.data() + start / 8, static_cast<size_t>(count)));
    br_.seek(start + count * 8);
  } else {
    std::vector<uint8_t> copy(static_cast<size_t>(count));
    for (auto& b : copy) b = static_cast<uint8_t>(br_.read(8));
    field = Bytes(std::move(copy));
  }
  if (sink_) {
    Element e;
    e.name = name;
    e.desc = Desc::bytes;
    e.width = 8;
    e.bit = map_.file_bit(start);
    e.len = count * 8;
    e.value = count;
    e.bytes = field.view();
    sink_->element(e);
  }
  return {};
}

Status Reader::byte_alignment() {
  bool one = false;
  TRY(fixed(1, "alignment_bit_equal_to_one", one, 1));
  const auto k = static_cast<unsigned>((8 - (br_.position() & 7)) & 7);
  uint64_t zeros = 0;
  if (k) TRY(fixed(k, "alignment_bit_equal_to_zero", zeros, 0));
  return {};
}

Status Reader::length_alignment(uint64_t start) {
  const auto k = static_cast<unsigned>((8 - ((br_.position() - start) & 7)) & 7);
  uint64_t zeros = 0;
  if (k) TRY(fixed(k, "alignment_zero_bit", zeros, 0));
  return {};
}

Status Reader::rbsp_trailing_bits() {
  trailing_ = TrailingBits::normal;
  if (br_.bits_left() == 0) {
    trailing_ = TrailingBits::absent;
    diagnose(Severity::error, "rbsp-trailing-bits-missing",
             "the RBSP ends without rbsp_trailing_bits (no rbsp_stop_one_bit)");
    return {};
  }
  const uint64_t start = br_.position();
  bool one = false;
  TRY(read_plain(1, "rbsp_stop_one_bit", one, Desc::f));
  if (!one) {
    trailing_ = TrailingBits::zero_stop;
    diagnose_at(
        start, Severity::error, "rbsp-trailing-bits-missing",
        "rbsp_stop_one_bit is 0: the RBSP ends with zero bits instead of rbsp_trailing_bits");
  }
  const auto k = static_cast<unsigned>((8 - (br_.position() & 7)) & 7);
  uint64_t zeros = 0;
  if (k) TRY(fixed(k, "rbsp_alignment_zero_bit", zeros, 0));
  return {};
}

Status Reader::take_raw(uint64_t count, std::span<const uint8_t>& out) {
  if (!br_.byte_aligned()) return fail("internal: a raw payload must start on a byte boundary");
  if (count > br_.bits_left() / 8)
    return fail(fmt::format("a payload of {} bytes runs past the end: {} bytes left", count,
                            br_.bits_left() / 8));
  out = std::span<const uint8_t>(br_.data() + br_.position() / 8, static_cast<size_t>(count));
  br_.seek(br_.position() + count * 8);
  return {};
}

Status Reader::enter(uint64_t n_bytes, const char* what, Range& r) {
  if (n_bytes > br_.bits_left() / 8)
    return fail(fmt::format("{} of {} bytes runs past the end of its container: {} bytes left",
                            what, n_bytes, br_.bits_left() / 8));
  r.what = what;
  r.start = br_.position();
  r.saved_end = br_.push_end(n_bytes * 8);
  r.end = br_.end();
  return {};
}

Status Reader::leave(Range& r) {
  if (br_.position() < r.end) {
    const uint64_t left = r.end - br_.position();
    diagnose(
        Severity::error, "trailing-data",
        fmt::format("{} bit{} left unread at the end of {}", left, left == 1 ? "" : "s", r.what));
    br_.seek(r.end);
  }
  br_.pop_end(r.saved_end);
  return {};
}

void Reader::abandon(Range& r) {
  br_.pop_end(r.saved_end);
  br_.seek(r.end);
}

// ---------------------------------------------------------------------------------------- Writer

std::string Writer::does_not_fit(const Name& name, uint64_t x, const std::string& desc) {
  return fmt::format("{} = {} does not fit in {}", to_string(name), x, desc);
}

Status Writer::bytes(const Name& name, const Bytes& field, uint64_t count) {
  if (field.size() != count)
    return fail(fmt::format("{}: the count says {} bytes but the structure holds {}",
                            to_string(name), count, field.size()));
  const uint64_t start = pos_;
  if (out_) out_->write_bytes(field.view());
  pos_ += count * 8;
  if (sink_) {
    Element e;
    e.name = name;
    e.desc = Desc::bytes;
    e.width = 8;
    e.bit = base_ + start;
    e.len = count * 8;
    e.value = count;
    e.bytes = field.view();
    sink_->element(e);
  }
  return {};
}

Status Writer::byte_alignment() {
  TRY(fixed(1, "alignment_bit_equal_to_one", 1u, 1));
  const auto k = static_cast<unsigned>((8 - (pos_ & 7)) & 7);
  if (k) TRY(fixed(k, "alignment_bit_equal_to_zero", 0u, 0));
  return {};
}

Status Writer::length_alignment(uint64_t start) {
  const auto k = static_cast<unsigned>((8 - ((pos_ - start) & 7)) & 7);
  if (k) TRY(fixed(k, "alignment_zero_bit", 0u, 0));
  return {};
}

Status Writer::rbsp_trailing_bits() {
  if (trailing_ == TrailingBits::absent) {
    if (!byte_aligned())
      return fail("an RBSP without rbsp_trailing_bits must end on a byte boundary");
    return {};
  }
  TRY(fixed(1, "rbsp_stop_one_bit", trailing_ == TrailingBits::normal ? 1u : 0u, 1));
  const auto k = static_cast<unsigned>((8 - (pos_ & 7)) & 7);
  if (k) TRY(fixed(k, "rbsp_alignment_zero_bit", 0u, 0));
  return {};
}

Status Writer::enter(uint64_t n_bytes, const char* what, Range& r) {
  r.what = what;
  r.start = pos_;
  r.end = pos_ + n_bytes * 8;
  return {};
}

Status Writer::leave(Range& r) {
  if (pos_ != r.end)
    return fail(fmt::format("{}: its size field says {} bytes but {} bits were written", r.what,
                            (r.end - r.start) / 8, pos_ - r.start));
  return {};
}

}  // namespace v3c
