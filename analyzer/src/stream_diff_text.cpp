// The text form of a diff: the first difference, the units, the tables of bits.
#include <fmt/format.h>

#include <string>

#include "v3c/analyzer/stream_diff.hpp"

namespace v3c::analyzer {

namespace {

std::string position(uint64_t bit) { return fmt::format("{}.{}", bit / 8, bit % 8); }

std::string value_text(const DiffEvent& e) {
  if (e.desc == "b(8)") return fmt::format("{} bytes", e.value);
  std::string s =
      e.is_signed ? std::to_string(static_cast<int64_t>(e.value)) : std::to_string(e.value);
  if (!e.value_name.empty()) s += " (" + e.value_name + ")";
  return s;
}

// "element P = 3 u(8) at 12.3, 8 bits", "structure P at 12.3", "end of P at 12.3".
std::string event_text(const DiffEvent& e) {
  switch (e.kind) {
    case DiffEvent::Kind::element:
      return fmt::format("element {} = {} {} at {}, {} bits", e.path, value_text(e), e.desc,
                         position(e.bit), e.len);
    case DiffEvent::Kind::structure:
      return fmt::format("structure {} at {}", e.path, position(e.bit));
    case DiffEvent::Kind::structure_end:
    case DiffEvent::Kind::unit_end:
      return fmt::format("end of {} at {}", e.path, position(e.bit));
  }
  return {};
}

// The same, short, for the table of units: the last name of the path, without the value.
std::string event_brief(const DiffEvent& e) {
  const size_t dot = e.path.rfind('.');
  const std::string name = dot == std::string::npos ? e.path : e.path.substr(dot + 1);
  switch (e.kind) {
    case DiffEvent::Kind::element:
      return name;
    case DiffEvent::Kind::structure:
      return "structure " + name;
    case DiffEvent::Kind::structure_end:
    case DiffEvent::Kind::unit_end:
      return "end of " + name;
  }
  return {};
}

std::string parting_text(const DiffEvent& a, const DiffEvent& b) {
  return fmt::format("paths part: A {} at {} / B {} at {}", event_brief(a), position(a.bit),
                     event_brief(b), position(b.bit));
}

std::string unit_label(const Difference& d) {
  if (!d.unit) return d.type;  // the sample stream header
  if (d.unit_b) return fmt::format("unit {} ({}; B's unit {})", *d.unit, d.type, *d.unit_b);
  return fmt::format("unit {} ({})", *d.unit, d.type);
}

void first_difference_text(std::string& out, const Difference& d) {
  switch (d.kind) {
    case Difference::Kind::value: {
      out += fmt::format("first difference, in {}:\n  {}\n", unit_label(d), d.path);
      const size_t width = std::max(value_text(*d.a).size(), value_text(*d.b).size());
      for (const auto& [side, e] : {std::pair{'A', &*d.a}, std::pair{'B', &*d.b}})
        out += fmt::format("    {}: {:<{}}  {} at {}, {} bits\n", side, value_text(*e), width,
                           e->desc, position(e->bit), e->len);
      if (d.first_differing_byte)
        out += fmt::format("    the payloads differ from byte {} on\n", *d.first_differing_byte);
      if (d.divergence)
        out += fmt::format("  then the paths part:\n    A: {}\n    B: {}\n",
                           event_text(d.divergence->a), event_text(d.divergence->b));
      return;
    }
    case Difference::Kind::structure:
      out += fmt::format("first difference, in {}: the paths part\n    A: {}\n    B: {}\n",
                         unit_label(d), event_text(*d.a), event_text(*d.b));
      return;
    case Difference::Kind::only_in_a:
      out += fmt::format("first difference: {} is only in A\n    A: {}\n", unit_label(d),
                         event_text(*d.a));
      return;
    case Difference::Kind::only_in_b:
      out += fmt::format("first difference: {} is only in B\n    B: {}\n", unit_label(d),
                         event_text(*d.b));
      return;
    case Difference::Kind::moved:
      out += fmt::format("first difference: unit {} ({}) is B's unit {}: the same unit, moved\n",
                         *d.unit, d.type, *d.unit_b);
      return;
  }
}

std::string summary_text(const Difference& d) {
  switch (d.kind) {
    case Difference::Kind::value:
      return fmt::format("{}: {} -> {}", d.path, value_text(*d.a), value_text(*d.b));
    case Difference::Kind::structure:
      return parting_text(*d.a, *d.b);
    case Difference::Kind::only_in_a:
      return "only in A";
    case Difference::Kind::only_in_b:
      return "only in B";
    case Difference::Kind::moved:
      return fmt::format("the same as B's unit {}: moved", *d.unit_b);
  }
  return {};
}

void units_text(std::string& out, const DiffResult& r) {
  out += fmt::format("\ndiffering units ({} of {} listed):\n", r.differences.size(),
                     r.differing_units + (r.first_difference && !r.first_difference->unit));
  size_t width = std::strlen("type");
  for (const Difference& d : r.differences) width = std::max(width, d.type.size());
  const auto row = [&](const std::string& unit, const std::string& type,
                       const std::string& elements, const std::string& text) {
    out += fmt::format("  {:>6}  {:<{}}  {:>8}  {}\n", unit, type, width, elements, text);
  };
  row("unit", "type", "elements", "first difference");
  for (const Difference& d : r.differences) {
    row(d.unit ? std::to_string(*d.unit) + (d.unit_b ? fmt::format("/{}", *d.unit_b) : "")
               : std::string("header"),
        d.type, std::to_string(d.differing_elements), summary_text(d));
    if (d.kind == Difference::Kind::value && d.divergence)
      row("", "", "", "then " + parting_text(d.divergence->a, d.divergence->b));
  }
}

void table_text(std::string& out, const char* title, const char* column,
                const std::map<std::string, BitPair>& table, const BitPair& total) {
  const auto rows = differing_rows(table);
  if (rows.empty()) return;
  out += fmt::format("\n{} (rows that differ, largest |delta| first):\n", title);
  out += fmt::format("  {:>12} {:>12} {:>12}  {}\n", "A bits", "B bits", "delta", column);
  for (const auto& [key, bits] : rows)
    out += fmt::format("  {:>12} {:>12} {:>+12}  {}\n", bits.a, bits.b, bits.delta(), key);
  out += fmt::format("  {:>12} {:>12} {:>+12}  {}\n", total.a, total.b, total.delta(), "total");
}

}  // namespace

std::string diff_text(const DiffResult& r, const DiffInputs& in) {
  if (r.identical())
    return fmt::format("identical: {} and {} have the same syntax ({} units, {} bits)\n", in.a_name,
                       in.b_name, r.units_a, r.bits.a);
  std::string out;
  out += fmt::format("A: {} ({} bytes, {} units)\n", in.a_name, in.a_bytes, r.units_a);
  out += fmt::format("B: {} ({} bytes, {} units)\n", in.b_name, in.b_bytes, r.units_b);
  for (const ParseFailure& f : r.failures)
    out += fmt::format("stream {} cannot be parsed: {}\n", f.side == Side::a ? 'A' : 'B',
                       Status(f.error).describe());
  if (!r.first_difference) {
    out += fmt::format("no difference in the {} units compared{}\n", r.units_compared,
                       r.complete() ? "" : " up to there");
  } else {
    out += fmt::format(
        "streams differ: {} of {} units compared differ{}, {} differing element{}\n",
        r.differing_units, r.units_compared,
        r.units_a != r.units_b ? fmt::format(" (A has {} units, B {})", r.units_a, r.units_b) : "",
        r.differing_elements, r.differing_elements == 1 ? "" : "s");
    out += '\n';
    first_difference_text(out, *r.first_difference);
    units_text(out, r);
  }
  BitPair units_total;
  for (const auto& [type, bits] : r.by_unit_type) {
    units_total.a += bits.a;
    units_total.b += bits.b;
  }
  table_text(out, "bits by unit type", "unit type", r.by_unit_type, units_total);
  table_text(out, "bits by structure", "structure", r.by_structure, r.bits);
  return out;
}

}  // namespace v3c::analyzer
