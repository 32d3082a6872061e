// The three visitors that drive every descriptor: Reader fills a structure from bits, Writer
// writes it back, Measurer counts the bits a structure takes. Descriptors are templates over
// them (see ARCHITECTURE.md); `V::reading` selects the rare direction-specific line.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "v3c/syntax/bit_reader.hpp"
#include "v3c/syntax/bit_writer.hpp"
#include "v3c/syntax/bytes.hpp"
#include "v3c/syntax/event.hpp"
#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/sink.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c {

// A nested byte range entered with enter() and closed with leave(): a unit payload, a NAL unit,
// an extension of signalled length.
struct Range {
  uint64_t start = 0;
  uint64_t end = 0;
  uint64_t saved_end = 0;
  const char* what = "";
};

namespace detail {
template <class T>
constexpr bool fits_unsigned(uint64_t x) {
  if constexpr (std::is_same_v<T, bool>) {
    return x <= 1;
  } else {
    return x <= static_cast<uint64_t>(std::numeric_limits<T>::max());
  }
}
template <class T>
constexpr uint64_t as_u64(const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return v ? 1u : 0u;
  } else {
    return static_cast<uint64_t>(v);
  }
}
}  // namespace detail

// How an RBSP ended. Some encoders write byte alignment (zero bits) where rbsp_trailing_bits
// belong; the reader records what it found so that the writer can reproduce it exactly.
enum class TrailingBits : uint8_t {
  normal,     // rbsp_stop_one_bit, then zero bits
  zero_stop,  // a zero bit where rbsp_stop_one_bit belongs, then zero bits
  absent,     // the RBSP ended on a byte boundary with no trailing bits
};

// What the three visitors share: the scope stack (the path), diagnostics and event emission.
class Visitor {
 public:
  class Scope {
   public:
    explicit Scope(Visitor* v) : v_(v) {}
    Scope(Scope&& o) noexcept : v_(std::exchange(o.v_, nullptr)) {}
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    Scope& operator=(Scope&&) = delete;
    ~Scope() {
      if (v_) v_->close_scope();
    }

   private:
    Visitor* v_;
  };

  Visitor(const Visitor&) = delete;
  Visitor& operator=(const Visitor&) = delete;

  // Opens a structure. `clause` names the spec clause for diagnostics raised inside it.
  [[nodiscard]] Scope scope(const Name& n, const char* clause = nullptr) {
    path_.push_back({n, clause ? clause : current_clause()});
    if (sink_) sink_->begin(n);
    return Scope(this);
  }

  // A conformance finding that does not stop parsing.
  void diagnose(Severity severity, const char* code, std::string message);
  // The same at an absolute bit of the file.
  void diagnose_at_file_bit(uint64_t file_bit, Severity severity, const char* code,
                            std::string message);
  // A failure the framing went on past (a NAL unit after which the next one is read): an error
  // diagnostic with its message, path and position.
  void report(const Status& failure, const char* code);
  // A plain fact about the structure being visited (not a syntax element).
  void attribute(std::string_view key, uint64_t value) {
    if (sink_) sink_->attribute(key, value);
  }
  void attribute(std::string_view key, std::string_view value) {
    if (sink_) sink_->attribute(key, value);
  }

  std::string path() const;
  const char* current_clause() const { return path_.empty() ? "" : path_.back().clause; }
  // A visitor of a nested buffer (an RBSP) continues the path and the sink of its parent.
  void continue_from(const Visitor& parent) {
    path_ = parent.path_;
    sink_ = parent.sink_;
  }
  Sink* sink() const { return sink_; }
  void set_sink(Sink* s) { sink_ = s; }
  // Absolute position in the file of the next bit to be visited.
  virtual uint64_t file_bit() const = 0;

  // An element that is not read through this visitor but is part of what it covers, such as an
  // emulation_prevention_three_byte removed before the RBSP was parsed.
  void note_element(const Name& name, Desc desc, unsigned width, uint64_t bit, uint64_t len,
                    uint64_t value) {
    emit(name, desc, width, bit, len, value, false, nullptr);
  }
  // The emulation_prevention_three_bytes removed (Rbsp::map.removed_before) from a payload that
  // starts at file bit `start`, each where it stands; only those before file bit `end`.
  void note_emulation_prevention(uint64_t start, const std::vector<uint64_t>& removed_before,
                                 uint64_t end = UINT64_MAX) {
    for (size_t i = 0; i < removed_before.size(); ++i) {
      const uint64_t bit = start + 8 * (removed_before[i] + i);
      if (bit < end)
        note_element(Name("emulation_prevention_three_byte", i), Desc::f, 8, bit, 8, 3);
    }
  }
  // The same for bytes (a payload shown as bytes after it was read).
  void note_bytes(const Name& name, uint64_t bit, std::span<const uint8_t> bytes) {
    if (!sink_) return;
    Element e;
    e.name = name;
    e.desc = Desc::bytes;
    e.width = 8;
    e.bit = bit;
    e.len = 8 * uint64_t{bytes.size()};
    e.value = bytes.size();
    e.bytes = bytes;
    sink_->element(e);
  }

  // A failure at the current position, with the current path.
  Status fail(std::string message) const { return fail_at(file_bit(), std::move(message)); }
  // The same, reported first as an error diagnostic with `code` (for a failure that tools
  // filter on, such as a missing parameter set).
  Status fail(const char* code, std::string message) {
    diagnose(Severity::error, code, message);
    return fail(std::move(message));
  }
  Status fail_at(uint64_t bit, std::string message) const;

  // Mesh-codec varints written in more bytes than their value needs (meshcodec/varint.hpp).
  // While a payload is visited, the Reader records each one by its ordinal among the payload's
  // varints and the Writer gives it the same length again, so that rewriting is exact.
  struct LongVarint {
    uint32_t ordinal = 0;
    uint8_t bytes = 0;
  };
  void record_long_varints(std::vector<LongVarint>* out) {
    long_varints_out_ = out;
    long_varints_in_ = nullptr;
    varint_ordinal_ = 0;
  }
  void replay_long_varints(const std::vector<LongVarint>* in) {
    long_varints_in_ = in;
    long_varints_out_ = nullptr;
    varint_ordinal_ = 0;
  }
  // Reading: a varint of `bytes` bytes was read, longer than needed or not.
  void varint_read(unsigned bytes, bool longer_than_needed) {
    const uint32_t ordinal = varint_ordinal_++;
    if (longer_than_needed && long_varints_out_)
      long_varints_out_->push_back({ordinal, static_cast<uint8_t>(bytes)});
  }
  // Writing: the length the next varint had when read if longer than needed, else 0.
  unsigned varint_written_length() {
    const uint32_t ordinal = varint_ordinal_++;
    if (!long_varints_in_) return 0;
    const auto& in = *long_varints_in_;
    const auto it = std::lower_bound(in.begin(), in.end(), ordinal,
                                     [](const LongVarint& l, uint32_t o) { return l.ordinal < o; });
    return it != in.end() && it->ordinal == ordinal ? it->bytes : 0;
  }

 protected:
  explicit Visitor(Sink* sink) : sink_(sink) {}
  ~Visitor() = default;

  void close_scope() {
    path_.pop_back();
    if (sink_) sink_->end();
  }
  void emit(const Name& name, Desc desc, unsigned width, uint64_t bit, uint64_t len, uint64_t value,
            bool is_signed, NameFn names) {
    if (!sink_) return;
    Element e;
    e.name = name;
    e.desc = desc;
    e.width = static_cast<uint8_t>(width);
    e.bit = bit;
    e.len = len;
    e.value = value;
    e.is_signed = is_signed;
    e.value_name = names ? names(value) : nullptr;
    sink_->element(e);
  }

  void emit_inferred(const Name& name, uint64_t value, bool is_signed, NameFn names = nullptr) {
    if (!sink_) return;
    Element e;
    e.name = name;
    e.desc = Desc::inferred;
    e.bit = file_bit();
    e.value = value;
    e.is_signed = is_signed;
    e.inferred = true;
    e.value_name = names ? names(value) : nullptr;
    sink_->element(e);
  }

  struct PathEntry {
    Name name;
    const char* clause;
  };
  Sink* sink_;
  std::vector<PathEntry> path_;
  std::vector<LongVarint>* long_varints_out_ = nullptr;
  const std::vector<LongVarint>* long_varints_in_ = nullptr;
  uint32_t varint_ordinal_ = 0;
};

class Reader final : public Visitor {
 public:
  static constexpr bool reading = true;

  Reader(BitReader& bits, const PositionMap& map, Sink* sink = nullptr)
      : Visitor(sink), br_(bits), map_(map) {}

  // The limits and the memory tally this reader honours; by default its own, with the default
  // limits. A reader of a nested buffer shares its parent's (continue_from).
  void set_budget(MemoryBudget* budget) { budget_ = budget ? budget : &own_budget_; }
  const Limits& limits() const { return budget_->limits; }
  using Visitor::continue_from;
  void continue_from(const Reader& parent) {
    Visitor::continue_from(parent);
    budget_ = parent.budget_;
  }

  template <class T>
  Status u(unsigned n, const Name& name, T& field, NameFn names = nullptr) {
    const uint64_t start = br_.position();
    const uint64_t x = br_.read(n);
    if (br_.error()) return truncated(name, desc_string(Desc::u, n), start);
    TRY(store(name, field, x, start));
    if (sink_) emit(name, Desc::u, n, map_.file_bit(start), n, x, false, names);
    return {};
  }

  template <class T>
  Status ue(const Name& name, T& field, NameFn names = nullptr) {
    const uint64_t start = br_.position();
    const uint64_t x = br_.read_ue();
    if (br_.error()) return truncated(name, "ue(v)", start);
    TRY(store(name, field, x, start));
    if (sink_)
      emit(name, Desc::ue, 0, map_.file_bit(start), br_.position() - start, x, false, names);
    return {};
  }

  template <class T>
  Status se(const Name& name, T& field) {
    static_assert(std::is_signed_v<T>, "se(v) needs a signed field");
    const uint64_t start = br_.position();
    const uint64_t k = br_.read_ue();
    if (br_.error()) return truncated(name, "se(v)", start);
    const int64_t x = (k & 1) ? static_cast<int64_t>((k + 1) / 2) : -static_cast<int64_t>(k / 2);
    if (x < std::numeric_limits<T>::min() || x > std::numeric_limits<T>::max())
      return fail_at(map_.file_bit(start), value_too_large(name, static_cast<uint64_t>(x)));
    field = static_cast<T>(x);
    if (sink_)
      emit(name, Desc::se, 0, map_.file_bit(start), br_.position() - start,
           static_cast<uint64_t>(x), true, nullptr);
    return {};
  }

  // f(n): a fixed-pattern field. A mismatch is an error diagnostic; the value read is kept.
  template <class T>
  Status fixed(unsigned n, const Name& name, T& field, uint64_t expected) {
    const uint64_t start = br_.position();
    TRY(read_plain(n, name, field, Desc::f));
    if (detail::as_u64(field) != expected)
      diagnose_at(start, Severity::error, "fixed-bit-mismatch",
                  to_string(name) + " is " + std::to_string(detail::as_u64(field)) + ", shall be " +
                      std::to_string(expected));
    return {};
  }

  // A reserved field: read and kept (so rewriting is exact); a value other than `expected` is a
  // warning, since decoders shall ignore it.
  template <class T>
  Status reserved(unsigned n, const Name& name, T& field, uint64_t expected = 0) {
    const uint64_t start = br_.position();
    TRY(read_plain(n, name, field, Desc::u));
    if (detail::as_u64(field) != expected)
      diagnose_at(start, Severity::warning, "reserved-value",
                  to_string(name) + " is " + std::to_string(detail::as_u64(field)) + ", shall be " +
                      std::to_string(expected));
    return {};
  }

  // `count` opaque bytes, one event. A view into the input where byte aligned, else a copy.
  Status bytes(const Name& name, Bytes& field, uint64_t count);

  template <class T, class U>
  Status infer(const Name& name, T& field, U value, NameFn names = nullptr) {
    field = static_cast<T>(value);
    emit_inferred(name, detail::as_u64(field), std::is_signed_v<T> && !std::is_same_v<T, bool>,
                  names);
    return {};
  }

  Status byte_alignment();                  // alignment_bit_equal_to_one, then zero bits
  Status length_alignment(uint64_t start);  // zero bits up to a byte boundary counted from start
  Status rbsp_trailing_bits();              // rbsp_stop_one_bit, then rbsp_alignment_zero_bits
  TrailingBits trailing_bits() const { return trailing_; }  // of the last rbsp_trailing_bits

  // Resizes a container to a count read from the stream, after checking that the bits left can
  // hold `count` entries of at least `min_bits` each, and the count and memory limits.
  template <class Vec>
  Status resize(Vec& vec, uint64_t count, uint64_t min_bits, const char* what) {
    TRY(check_count(count, what));
    // Entries that may take no bits (inferred ones, min_bits 0) have a fixed bound instead.
    if (min_bits == 0 ? count > kMaxUncodedEntries : count > br_.bits_left() / min_bits)
      return fail(std::string(what) + " count " + std::to_string(count) + " needs at least " +
                  std::to_string(min_bits) + " bits each, but only " +
                  std::to_string(br_.bits_left()) + " bits are left");
    TRY(charge(count * sizeof(typename Vec::value_type), what));
    vec.resize(static_cast<size_t>(count));
    return {};
  }
  static constexpr uint64_t kMaxUncodedEntries = uint64_t{1} << 16;

  // Appends an entry to a list that the stream ends by a marker or by the end of its range (the
  // patches of a tile, the NAL units of a unit), within the count and memory limits.
  template <class Vec>
  Status append(Vec& vec, const char* what) {
    if (vec.size() >= limits().max_count) return count_exceeded(vec.size() + 1, what);
    // Growth is explicit so that the buffer charged is the one allocated; the old one lives on
    // while the entries move, which charging every buffer (twice the last) accounts for.
    if (vec.size() == vec.capacity()) {
      const uint64_t grown = vec.capacity() ? 2 * uint64_t{vec.capacity()} : 1;
      TRY(charge(grown * sizeof(typename Vec::value_type), what));
      vec.reserve(static_cast<size_t>(grown));
    }
    vec.emplace_back();
    return {};
  }
  // Allocates at once a list that append() then fills, when its length is known beforehand
  // (counted from the size fields ahead), so that no entry moves. Within the count and memory
  // limits only: past them, append() grows the list and fails where a limit is reached.
  template <class Vec>
  void reserve(Vec& vec, uint64_t count) {
    if (count > limits().max_count || count <= vec.capacity()) return;
    const uint64_t bytes = count * sizeof(typename Vec::value_type);
    if (!fits_memory(bytes)) return;
    budget_->used += bytes;
    vec.reserve(static_cast<size_t>(count));
  }

  // Checks a count read from the stream against Limits::max_count.
  Status check_count(uint64_t count, const char* what) const {
    return count > limits().max_count ? count_exceeded(count, what) : Status{};
  }
  // Charges `bytes` that are about to be allocated against Limits::max_memory.
  Status charge(uint64_t bytes, const char* what);

  // The next `count` bytes without an event (byte aligned): a payload that is parsed further
  // in a buffer of its own, such as a NAL unit's RBSP.
  Status take_raw(uint64_t count, std::span<const uint8_t>& out);

  // Enters a nested range of n_bytes; fails when it runs past the enclosing range.
  Status enter(uint64_t n_bytes, const char* what, Range& r);
  // Leaves it: unread bits are a diagnostic (error) and are skipped.
  Status leave(Range& r);
  // Leaves a range after a failure inside it, positioned at its end.
  void abandon(Range& r);

  // more_rbsp_data() of the spec: whether syntax follows before rbsp_trailing_bits. Reading
  // records the answer in `present`, so that writing reproduces the same structure.
  bool more_rbsp_data(bool& present) const {
    present = br_.more_rbsp_data();
    return present;
  }

  // After an RBSP's rbsp_trailing_bits: bits left over are an error diagnostic (trailing-data).
  void diagnose_bits_after_trailing_bits() {
    if (br_.bits_left() > 0)
      diagnose(Severity::error, "trailing-data",
               std::to_string(br_.bits_left()) + " bits follow the rbsp_trailing_bits");
  }

  uint64_t position() const { return br_.position(); }
  uint64_t bits_left() const { return br_.bits_left(); }
  bool byte_aligned() const { return br_.byte_aligned(); }
  const BitReader& bits() const { return br_; }
  uint64_t file_bit() const override { return map_.file_bit(br_.position()); }

 private:
  // Whether `bytes` more stay within Limits::max_memory (charge() and reserve()).
  bool fits_memory(uint64_t bytes) const {
    const Limits& l = limits();
    return bytes <= l.max_memory - std::min(budget_->used, l.max_memory);
  }
  template <class T>
  Status read_plain(unsigned n, const Name& name, T& field, Desc d) {
    const uint64_t start = br_.position();
    const uint64_t x = br_.read(n);
    if (br_.error()) return truncated(name, desc_string(d, n), start);
    TRY(store(name, field, x, start));
    if (sink_) emit(name, d, n, map_.file_bit(start), n, x, false, nullptr);
    return {};
  }
  template <class T>
  Status store(const Name& name, T& field, uint64_t x, uint64_t start) {
    if (!detail::fits_unsigned<T>(x))
      return fail_at(map_.file_bit(start), value_too_large(name, x));
    if constexpr (std::is_same_v<T, bool>) {
      field = x != 0;
    } else {
      field = static_cast<T>(x);
    }
    return {};
  }
  // The read of `name` from `start` on ran past the end, or was an Exp-Golomb code too long.
  Status truncated(const Name& name, const std::string& desc, uint64_t start);
  static std::string value_too_large(const Name& name, uint64_t x);
  void diagnose_at(uint64_t pos, Severity s, const char* code, std::string msg);
  Status count_exceeded(uint64_t count, const char* what) const;

  BitReader& br_;
  const PositionMap& map_;
  TrailingBits trailing_ = TrailingBits::normal;
  MemoryBudget own_budget_;
  MemoryBudget* budget_ = &own_budget_;
};

// Writes a structure back to bits. With no BitWriter it only counts: that is the Measurer.
class Writer : public Visitor {
 public:
  static constexpr bool reading = false;

  explicit Writer(BitWriter* out, uint64_t base_bit = 0, Sink* sink = nullptr)
      : Visitor(sink), out_(out), base_(base_bit) {}
  virtual ~Writer() = default;

  // For structure-aware fuzzing: changes the value of one element, and the structure with it, so
  // that what follows is written from the changed structure. Only fields the structure lets
  // change (non-const lvalues) count; `index` counts them in writing order, across the writers
  // of nested buffers (continue_from). Once it is done, inferred fields take their inferred
  // values and containers their signalled counts, as reading the changed bits would give.
  struct ElementEdit {
    uint64_t index = UINT64_MAX;
    uint64_t value = 0;  // u(n), f(n): modulo 2^n; ue(v): modulo 2^32 - 1; se(v): as int64_t
    bool add = false;    // `value` is added to the old value (modulo the same range)
    uint64_t count = 0;  // editable elements visited so far
    bool done() const { return count > index; }
  };
  void set_edit(ElementEdit* edit) { edit_ = edit; }
  using Visitor::continue_from;
  void continue_from(const Writer& parent) {
    Visitor::continue_from(parent);
    edit_ = parent.edit_;
  }

  template <class T>
  Status u(unsigned n, const Name& name, T&& field, NameFn names = nullptr) {
    uint64_t x = detail::as_u64(field);
    if (edit_) x = edited_unsigned(field, x, n < 64 ? (uint64_t{1} << n) - 1 : UINT64_MAX);
    if (n < 64 && (x >> n) != 0) return fail(does_not_fit(name, x, desc_string(Desc::u, n)));
    put(name, Desc::u, n, x, n, false, names);
    return {};
  }
  template <class T>
  Status ue(const Name& name, T&& field, NameFn names = nullptr) {
    uint64_t x = detail::as_u64(field);
    if (edit_) x = edited_unsigned(field, x, (uint64_t{1} << 32) - 2);
    if (x > (uint64_t{1} << 32) - 2) return fail(does_not_fit(name, x, "ue(v)"));
    const uint64_t start = pos_;
    if (out_) out_->write_ue(x);
    pos_ += ue_bits(x);
    if (sink_) emit(name, Desc::ue, 0, base_ + start, pos_ - start, x, false, names);
    return {};
  }
  template <class T>
  Status se(const Name& name, T&& field) {
    int64_t x = static_cast<int64_t>(field);
    if (edit_) x = edited_signed(field, x);
    const uint64_t k = x > 0 ? 2 * static_cast<uint64_t>(x) - 1 : 2 * static_cast<uint64_t>(-x);
    if (k > (uint64_t{1} << 32) - 2) return fail(does_not_fit(name, k, "se(v)"));
    const uint64_t start = pos_;
    if (out_) out_->write_ue(k);
    pos_ += ue_bits(k);
    if (sink_)
      emit(name, Desc::se, 0, base_ + start, pos_ - start, static_cast<uint64_t>(x), true, nullptr);
    return {};
  }
  template <class T>
  Status fixed(unsigned n, const Name& name, T&& field, uint64_t /*expected*/) {
    uint64_t x = detail::as_u64(field);
    if (edit_) x = edited_unsigned(field, x, n < 64 ? (uint64_t{1} << n) - 1 : UINT64_MAX);
    if (n < 64 && (x >> n) != 0) return fail(does_not_fit(name, x, desc_string(Desc::f, n)));
    put(name, Desc::f, n, x, n, false, nullptr);
    return {};
  }
  template <class T>
  Status reserved(unsigned n, const Name& name, T&& field, uint64_t /*expected*/ = 0) {
    return u(n, name, std::forward<T>(field));
  }
  Status bytes(const Name& name, const Bytes& field, uint64_t count);
  // After an edit, a count that changed gives zero bytes more, or fewer bytes.
  Status bytes(const Name& name, Bytes& field, uint64_t count) {
    if (edit_ && edit_->done() && field.size() != count && count <= kMaxEditedEntries) {
      std::vector<uint8_t> resized(field.view().begin(), field.view().end());
      resized.resize(static_cast<size_t>(count));
      field = Bytes(std::move(resized));
    }
    return bytes(name, std::as_const(field), count);
  }

  template <class T, class U>
  Status infer(const Name& name, T&& field, U value, NameFn names = nullptr) {
    using F = std::remove_cvref_t<T>;
    if constexpr (editable<T>) {
      if (edit_ && edit_->done()) field = static_cast<F>(value);
    }
    if (detail::as_u64(field) != detail::as_u64(static_cast<F>(value)))
      return fail(to_string(name) + " is inferred to be " +
                  std::to_string(detail::as_u64(static_cast<F>(value))) +
                  " but the structure holds " + std::to_string(detail::as_u64(field)));
    emit_inferred(name, detail::as_u64(field), std::is_signed_v<F> && !std::is_same_v<F, bool>,
                  names);
    return {};
  }

  Status byte_alignment();
  Status length_alignment(uint64_t start);
  Status rbsp_trailing_bits();
  // What rbsp_trailing_bits() writes: normal, or what the reader found in the input.
  void set_trailing_bits(TrailingBits t) { trailing_ = t; }

  template <class Vec>
  Status resize(Vec&& vec, uint64_t count, uint64_t /*min_bits*/, const char* what) {
    if constexpr (editable<Vec> && requires { vec.resize(size_t{}); }) {
      if (edit_ && edit_->done() && count <= kMaxEditedEntries)
        vec.resize(static_cast<size_t>(count));
    }
    if (vec.size() != count)
      return fail(std::string(what) + ": the count says " + std::to_string(count) +
                  " but the structure holds " + std::to_string(vec.size()));
    return {};
  }

  Status enter(uint64_t n_bytes, const char* what, Range& r);
  Status leave(Range& r);
  // Writes bytes without an event (the counterpart of Reader::take_raw).
  void put_raw(std::span<const uint8_t> bytes) {
    if (out_) out_->write_bytes(bytes);
    pos_ += 8 * static_cast<uint64_t>(bytes.size());
  }

  bool more_rbsp_data(const bool& present) const { return present; }

  uint64_t position() const { return pos_; }
  bool byte_aligned() const { return (pos_ & 7) == 0; }
  uint64_t file_bit() const override { return base_ + pos_; }

 private:
  void put(const Name& name, Desc d, unsigned width, uint64_t x, unsigned n, bool is_signed,
           NameFn names) {
    const uint64_t start = pos_;
    if (out_) out_->write(x, n);
    pos_ += n;
    if (sink_) emit(name, d, width, base_ + start, n, x, is_signed, names);
  }
  static std::string does_not_fit(const Name& name, uint64_t x, const std::string& desc);

  // Bounds the entries an edit may add to a container.
  static constexpr uint64_t kMaxEditedEntries = 4096;
  template <class T>
  static constexpr bool editable =
      std::is_lvalue_reference_v<T> && !std::is_const_v<std::remove_reference_t<T>>;

  // The value to write for the next element: the edit's when it is this one, stored into the
  // field when the field can take it.
  template <class T>
  uint64_t edited_unsigned(T&& field, uint64_t x, uint64_t max) {
    using F = std::remove_cvref_t<T>;
    if constexpr (!editable<T> || !std::is_integral_v<F>) {
      return x;
    } else {
      if (edit_->count++ != edit_->index) return x;
      const uint64_t range = max == UINT64_MAX ? 0 : max + 1;  // 0: all of uint64_t
      uint64_t y = edit_->add ? x + edit_->value : edit_->value;
      if (range) y %= range;
      if (!detail::fits_unsigned<F>(y) || detail::as_u64(static_cast<F>(y)) != y) return x;
      field = static_cast<F>(y);
      return y;
    }
  }
  template <class T>
  int64_t edited_signed(T&& field, int64_t x) {
    using F = std::remove_cvref_t<T>;
    if constexpr (!editable<T> || !std::is_integral_v<F> || std::is_same_v<F, bool>) {
      return x;
    } else {
      if (edit_->count++ != edit_->index) return x;
      constexpr int64_t kMax = (int64_t{1} << 31) - 1;  // what se(v) can code
      const auto v = static_cast<int64_t>(edit_->value);
      const int64_t d = v > kMax ? kMax : v < -kMax ? -kMax : v;
      int64_t y = edit_->add ? x + d : d;
      if (y > kMax || y < -kMax) y = 0;
      if (!std::in_range<F>(y)) return x;
      field = static_cast<F>(y);
      return y;
    }
  }

  BitWriter* out_;
  uint64_t base_;
  uint64_t pos_ = 0;
  TrailingBits trailing_ = TrailingBits::normal;
  ElementEdit* edit_ = nullptr;
};

// Counts the bits a structure takes, without writing them.
class Measurer final : public Writer {
 public:
  explicit Measurer(Sink* sink = nullptr) : Writer(nullptr, 0, sink) {}
  uint64_t bits() const { return position(); }
};

}  // namespace v3c
