// The JSON form of a diff (schema in docs/json-schema.md).
#include <algorithm>

#include "v3c/analyzer/stream_diff.hpp"

namespace v3c::analyzer {

namespace {

Json value_json(const DiffEvent& e) {
  return e.is_signed ? Json(static_cast<int64_t>(e.value)) : Json(e.value);
}

Json event_json(const std::optional<DiffEvent>& e) {
  if (!e) return nullptr;
  Json j = Json::object();
  j["event"] = to_string(e->kind);
  j["path"] = e->path;
  if (e->kind == DiffEvent::Kind::element) {
    j["desc"] = e->desc;
    j["value"] = value_json(*e);
    if (!e->value_name.empty()) j["name"] = e->value_name;
  }
  j["byte"] = e->bit / 8;
  j["bit_in_byte"] = e->bit % 8;
  j["bit"] = e->bit;
  if (e->kind == DiffEvent::Kind::element) j["len"] = e->len;
  return j;
}

Json difference_json(const Difference& d) {
  Json j = Json::object();
  j["unit"] = d.unit ? Json(*d.unit) : Json(nullptr);
  if (d.unit_b) j["unit_b"] = *d.unit_b;
  j["type"] = d.type;
  j["kind"] = to_string(d.kind);
  j["path"] = d.path;
  j["differing_elements"] = d.differing_elements;
  j["a"] = event_json(d.a);
  j["b"] = event_json(d.b);
  if (d.first_differing_byte) j["first_differing_byte"] = *d.first_differing_byte;
  j["paths_part"] =
      d.divergence ? Json{{"a", event_json(d.divergence->a)}, {"b", event_json(d.divergence->b)}}
                   : Json(nullptr);
  return j;
}

Json bits_json(const BitPair& p) { return Json{{"a", p.a}, {"b", p.b}, {"delta", p.delta()}}; }

Json rows_json(const std::map<std::string, BitPair>& table, const char* key) {
  Json rows = Json::array();
  for (const auto& [name, bits] : differing_rows(table)) {
    Json row = Json::object();
    row[key] = name;
    row["a"] = bits.a;
    row["b"] = bits.b;
    row["delta"] = bits.delta();
    rows.push_back(std::move(row));
  }
  return rows;
}

Json failure_json(const ParseFailure& f) {
  return Json{{"stream", to_string(f.side)},
              {"message", f.error.message},
              {"path", f.error.path},
              {"byte", f.error.bit / 8},
              {"bit", f.error.bit}};
}

}  // namespace

Json diff_json(const DiffResult& r, const DiffInputs& in, uint64_t max_differences) {
  Json j = Json::object();
  j["schema_version"] = 2;
  j["a"] = Json{{"file", {{"name", in.a_name}, {"size", in.a_bytes}}}, {"units", r.units_a}};
  j["b"] = Json{{"file", {{"name", in.b_name}, {"size", in.b_bytes}}}, {"units", r.units_b}};
  j["identical"] = r.identical();
  j["complete"] = r.complete();
  Json errors = Json::array();
  for (const ParseFailure& f : r.failures) errors.push_back(failure_json(f));
  j["errors"] = std::move(errors);
  j["units_compared"] = r.units_compared;
  j["differing_units"] = r.differing_units;
  j["differing_elements"] = r.differing_elements;
  j["first_difference"] = r.first_difference ? difference_json(*r.first_difference) : Json(nullptr);
  j["max_differences"] = max_differences;
  Json list = Json::array();
  for (const Difference& d : r.differences) list.push_back(difference_json(d));
  j["differences"] = std::move(list);
  j["bits"] = bits_json(r.bits);
  j["by_unit_type"] = rows_json(r.by_unit_type, "unit_type");
  j["by_structure"] = rows_json(r.by_structure, "structure");
  return j;
}

}  // namespace v3c::analyzer
