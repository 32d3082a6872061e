// Two V3C sample streams compared unit by unit and element by element, with the bit cost of
// each unit type and syntax structure in both. The streams are parsed in lockstep, one unit of
// each at a time, so memory is bounded by the larger unit, not by the files.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "v3c/syntax/limits.hpp"
#include "v3c/syntax/sinks/json_sink.hpp"
#include "v3c/syntax/status.hpp"

namespace v3c::analyzer {

enum class Side : uint8_t { a, b };
const char* to_string(Side s);  // "a", "b"

struct DiffOptions {
  // How many differing units `DiffResult::differences` keeps; 0 keeps all. Counts are exact.
  uint64_t max_differences = 20;
  // Called after each unit (pair) with the byte positions the two parsers have reached: nothing
  // before them is looked at again, so a caller may release those pages of mapped files.
  std::function<void(uint64_t a_byte, uint64_t b_byte)> consumed;
  // What each parser may take (docs/limits.md).
  Limits limits = {};
};

// Where one stream stands at a difference: an element, or the start or end of a structure, or
// the end of the unit when the other stream goes on.
struct DiffEvent {
  enum class Kind : uint8_t { element, structure, structure_end, unit_end };
  Kind kind = Kind::element;
  std::string path;  // with subscripts: "units[0].v3c_parameter_set.vps_atlas_count_minus1"
  uint64_t bit = 0;  // absolute position in the file (of the next element, for structures)
  // Elements only.
  std::string desc;  // "u(8)", "ue(v)", "b(8)", ...
  uint64_t len = 0;
  uint64_t value = 0;  // two's complement when is_signed; the byte count of b(8) payloads
  bool is_signed = false;
  std::string value_name;  // empty when the value has no name
};
const char* to_string(DiffEvent::Kind k);

struct Difference {
  enum class Kind : uint8_t {
    value,      // the same element with another descriptor, length, value or payload
    structure,  // the paths part: an element or structure in one stream only
    only_in_a,  // a unit that stream B does not have
    only_in_b,
    moved,  // a unit equal to B's unit `unit_b`, which B has before a unit it pairs earlier
  };
  Kind kind = Kind::value;
  std::optional<uint64_t> unit;  // nullopt: the sample_stream_v3c_header
  // B's unit compared with A's unit `unit`, where its index differs (units are matched by type,
  // atlas, attribute and map, then by order).
  std::optional<uint64_t> unit_b;
  std::string type;  // V3C unit type name (A's; B's for a unit only in B)
  std::string path;  // where the streams part (A's path; B's for only_in_b)
  std::optional<DiffEvent> a, b;
  std::optional<uint64_t> first_differing_byte;  // b(8) payloads of equal length
  // Elements of this unit that differ, plus one where the paths part.
  uint64_t differing_elements = 0;
  // Where the paths part inside the unit (the rest of it is not compared): the first
  // difference itself when it is structural, else a later point or none.
  struct Divergence {
    DiffEvent a, b;
  };
  std::optional<Divergence> divergence;
};
const char* to_string(Difference::Kind k);

struct BitPair {
  uint64_t a = 0;
  uint64_t b = 0;
  int64_t delta() const { return static_cast<int64_t>(b) - static_cast<int64_t>(a); }
};

struct ParseFailure {
  Side side = Side::a;
  Error error;
};

struct DiffResult {
  uint64_t units_a = 0;
  uint64_t units_b = 0;
  uint64_t units_compared = 0;  // units present in both streams
  uint64_t differing_units = 0;
  uint64_t differing_elements = 0;
  std::optional<Difference> first_difference;
  std::vector<Difference> differences;          // one per differing unit, up to max_differences
  BitPair bits;                                 // every element of each stream, header included
  std::map<std::string, BitPair> by_unit_type;  // 8 * (size field + ssvu_v3c_unit_size)
  std::map<std::string, BitPair> by_structure;  // StatsSink structure keys
  std::vector<ParseFailure> failures;           // the comparison stopped at the first

  bool complete() const { return failures.empty(); }
  bool identical() const { return complete() && differing_units == 0; }
};

// Compares A with B. Fails (with `result` filled up to there) when either stream cannot be
// parsed; result.failures says which and where.
[[nodiscard]] Status diff_streams(std::span<const uint8_t> a, std::span<const uint8_t> b,
                                  const DiffOptions& options, DiffResult& result);

// What the reports say about the inputs.
struct DiffInputs {
  std::string a_name, b_name;
  uint64_t a_bytes = 0, b_bytes = 0;
};

// Rows of a bit table that differ, largest |delta| first (then by key).
std::vector<std::pair<std::string, BitPair>> differing_rows(
    const std::map<std::string, BitPair>& table);

Json diff_json(const DiffResult& r, const DiffInputs& in, uint64_t max_differences);
// For the terminal; one line when the streams are identical.
std::string diff_text(const DiffResult& r, const DiffInputs& in);

}  // namespace v3c::analyzer
