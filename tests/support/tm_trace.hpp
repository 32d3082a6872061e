// Reading the bitstream traces of the V-DMC test model (TM v14) and comparing them with the
// element events of our Reader.
//
// A trace line is `[  byte-bit]text`: the position is where the line's element ENDS, relative to
// the structure being traced (it restarts at 0 for each V3C unit, each NAL unit and each VPS
// extension payload). The text is one of
//   - an element:     `Name ............ = value   u(5)`   (the model's CamelCase names);
//   - a scope opener: `profileTierLevel(){`, `v3cUnit(V3C_VPS)(){`;
//   - a scope closer: `} //~profileTierLevel`, `} //~sampleStreamV3CUnit type = V3C_VPS`;
//   - anything else, a comment: `atlasID : 0`, `Data stream: Bitstream size = 75`.
// Every scope opened at depth 0 is a block: a `v3cUnit(V3C_xxx)` of the HLS trace, the
// `SampleStreamV3CUnits` of the sample-stream trace.
//
// The model does not always close what it opens (e.g. vpsPackedVideoExtension,
// meshpatchDataUnit): a closer pops the scopes above the one it names, which are then marked as
// closed implicitly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "v3c/syntax/event.hpp"
#include "v3c/syntax/sink.hpp"

namespace v3c::test::tm {

inline constexpr size_t npos = static_cast<size_t>(-1);

// "12-3" for bit 12 * 8 + 3.
std::string position_string(uint64_t bits);

// A descriptor "u(5)", "ue(v)", "se(v)", "f(1)": its kind and, for n-bit kinds, n.
struct Descriptor {
  std::string kind;
  std::optional<unsigned> width;  // empty for "(v)"
};
std::optional<Descriptor> parse_descriptor(std::string_view s);

struct TraceElement {
  std::string name;        // as traced, trimmed: "FrameWidth", "zero"
  int64_t value = 0;       // as printed
  std::string desc;        // as printed: "u(5)", "ue(v)"
  std::string scope;       // scope names from the block down, joined by '/'
  size_t scope_index = 0;  // innermost scope, index into TraceBlock::scopes
  uint64_t end = 0;        // end position in bits, relative to the structure being traced
  size_t line = 0;         // 1-based line of the file

  // The innermost scope name: "profileTierLevel".
  std::string_view innermost() const;
  // Whether a scope of this name encloses the element.
  bool within(std::string_view scope_name) const;
};

struct TraceScope {
  std::string name;          // "profileTierLevel", "v3cUnit(V3C_VPS)"
  std::string path;          // from the block down, this scope included, joined by '/'
  std::string close_note;    // what follows the name on the closing line: "type = V3C_VPS"
  size_t parent = npos;      // index in TraceBlock::scopes; npos for the block itself
  uint64_t open = 0;         // position of the opening line, in bits
  uint64_t close = 0;        // position of the closing line, in bits
  size_t first_element = 0;  // elements [first_element, end_element) are inside the scope
  size_t end_element = 0;
  bool closed_explicitly = false;  // false: an outer closer or the end of the file closed it
  size_t line = 0;

  size_t element_count() const { return end_element - first_element; }
};

struct TraceComment {
  std::string text;  // trimmed
  uint64_t pos = 0;  // bits
  size_t scope_index = 0;
  size_t element_index = 0;  // number of elements of the block before it
  size_t line = 0;
};

struct TraceBlock {
  std::vector<TraceScope> scopes;  // scopes[0] is the block itself, in opening order
  std::vector<TraceElement> elements;
  std::vector<TraceComment> comments;

  const std::string& name() const { return scopes.front().name; }
  // The first scope of this name, or nullptr.
  const TraceScope* find_scope(std::string_view scope_name) const;
  // Every scope of this name, in order.
  std::vector<const TraceScope*> scopes_named(std::string_view scope_name) const;
  // The elements inside any scope of this name, in order.
  std::vector<TraceElement> elements_within(std::string_view scope_name) const;
};

struct Trace {
  std::vector<TraceBlock> blocks;
  std::vector<std::string> problems;  // unreadable lines, closers naming no open scope, I/O
  std::vector<std::string> notes;     // scopes the model left open (closed implicitly)

  std::vector<const TraceBlock*> blocks_named(std::string_view block_name) const;
};

Trace parse_trace(std::istream& in, std::string_view source_name = "trace");
Trace read_trace(const std::filesystem::path& p);

// ---------------------------------------------------------------------------------------------
// Our side: the element events of a visitor, with their scope paths.

struct RecordedElement {
  std::string name;  // with subscripts: "vps_frame_width[0]"
  std::string base;  // without: "vps_frame_width"
  std::string desc;  // desc_string(): "u(5)", "ue(v)", "f(3)", "inferred"
  Desc kind = Desc::u;
  unsigned width = 0;
  uint64_t bit = 0;  // absolute position of the first bit
  uint64_t len = 0;  // bits
  uint64_t raw = 0;
  int64_t value = 0;  // raw read as two's complement when signed
  bool inferred = false;
  std::string value_name;  // names the coded value where it has a name
  std::string path;        // scope names with subscripts, outermost first, joined by '/'

  uint64_t end() const { return bit + len; }
  // Whether a scope encloses the element: `scope_name` is compared with each path component as
  // is ("vps_extension[1]") and without its subscripts ("vps_extension").
  bool within(std::string_view scope_name) const;
  // The path up to and including the first component matching `scope_name` as within() does;
  // empty when none does.
  std::string path_to(std::string_view scope_name) const;
};

// The elements under one outermost scope ("sample_stream_v3c_header", "units[3]"); elements
// emitted outside any scope form a group with an empty scope name.
struct RecordedGroup {
  std::string scope;
  std::vector<RecordedElement> elements;
};

// A Sink that keeps every element event (and diagnostic), grouped by outermost scope.
class RecordingSink final : public Sink {
 public:
  void begin(const Name& scope) override;
  void end() override;
  void element(const Element& e) override;
  void diagnostic(const Diagnostic& d) override { diagnostics_.push_back(d); }

  const std::vector<RecordedGroup>& groups() const { return groups_; }
  // The groups whose scope is "units[i]", in order.
  std::vector<const RecordedGroup*> units() const;
  const RecordedGroup* group(std::string_view scope) const;
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<std::string> path_;
  std::vector<RecordedGroup> groups_;
  std::vector<Diagnostic> diagnostics_;
};

// The elements our Reader emits as one event of k bits where the model traces k one-bit lines.
inline constexpr std::string_view kSplitAlignmentNames[] = {
    "alignment_zero_bit", "alignment_bit_equal_to_zero", "rbsp_alignment_zero_bit"};

// The elements as the model would trace them: inferred elements dropped, and the elements named
// in `split` (compared by base name) expanded into one f(1) element per bit.
std::vector<RecordedElement> coded_elements(
    std::span<const RecordedElement> elements,
    std::span<const std::string_view> split = kSplitAlignmentNames);

// ---------------------------------------------------------------------------------------------
// Comparison of a traced element sequence with ours.

// A trace name (in the innermost trace scope `trace_scope`, or in any scope when it is "*") and
// the base name of ours; `ours` may list alternatives separated by '|'.
struct NameRule {
  std::string_view trace_scope;
  std::string_view trace_name;
  std::string_view ours;
};

struct CompareOptions {
  std::string context;              // leads every failure: "s1_ai_gvd unit 0 VPS"
  std::span<const NameRule> names;  // empty: names are not checked
  bool require_names = true;        // a trace name without a rule is reported in `unmapped`
  // Returns the bit our position is relative to, for the trace's end positions; when empty,
  // positions are not compared.
  std::function<uint64_t(const RecordedElement&)> origin;
  size_t max_failures = 20;
};

struct Comparison {
  size_t compared = 0;
  std::vector<std::string> failures;
  std::vector<std::string> unmapped;  // "scope/name" of trace names no rule covers, unique

  bool ok() const { return failures.empty() && unmapped.empty(); }
};

// Compares, element by element in order: the value; the descriptor (u(n) and f(n) both as n
// fixed bits, ue(v) and se(v) as themselves); the name, where a rule covers the trace name; the
// end position, where options.origin is set; and the element counts.
Comparison compare_elements(std::span<const TraceElement> trace,
                            std::span<const RecordedElement> ours, const CompareOptions& options);

// "FrameWidth = 256 ue(v) at 18-1 (line 27, v3cUnit(V3C_VPS)/.../v3cParameterSet)"
std::string describe(const TraceElement& e);
// "vps_frame_width[0] = 256 ue(v) at bit 184 (units[0]/v3c_parameter_set)"
std::string describe(const RecordedElement& e);

}  // namespace v3c::test::tm
