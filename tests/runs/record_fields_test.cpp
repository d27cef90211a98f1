// The field tables (sim/record_field.hpp) against the documents that name
// the same fields: the JSON Schemas in docs/schemas (both ways: every field
// of a table is a property of its kind, every property of a kind a field of
// its tables, with agreeing types) and the replay page, which reads trace
// records by field name (every name it reads is a table's).
#include <doctest/doctest.h>

#include <cctype>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/leg_record.hpp"
#include "sim/trace_event.hpp"
#include "tools/experiments/comparison.hpp"
#include "tools/experiments/trial_record.hpp"
#include "tools/io/json.hpp"

namespace courier {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(std::string(COURIER_SOURCE_DIR) + "/" + path);
  REQUIRE_MESSAGE(in, "cannot open " << path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Json schema(const std::string& name) { return Json::parse(read("docs/schemas/" + name)); }

using Names = std::set<std::string>;

template <class Record>
Names names(FieldTable<Record> table) {
  Names out;
  for (const auto& field : table) out.insert(std::string(field.name));
  return out;
}

Names keys(const Json& properties) {
  Names out;
  for (auto it = properties.begin(); it != properties.end(); ++it) out.insert(it.key());
  return out;
}

Names operator+(Names a, const Names& b) {
  a.insert(b.begin(), b.end());
  return a;
}

// Whether the property's schema describes values of `type`; a property
// that only narrows a field declared elsewhere (`true`, a minimum) passes.
bool agrees(const Json& property, FieldType type) {
  if (!property.is_object() ||
      (!property.contains("type") && !property.contains("$ref") && !property.contains("enum") &&
       !property.contains("const") && !property.contains("oneOf")))
    return true;
  const std::string t = property.value("type", "");
  const std::string ref = property.value("$ref", "");
  switch (type) {
    case FieldType::flag:
      return t == "boolean";
    case FieldType::integer:
    case FieldType::count:
      return t == "integer";
    case FieldType::number:
      return t == "number" || ref == "#/$defs/seconds";
    case FieldType::allotment:  // seconds, or "until complete"
      return ref == "#/$defs/allotment" ||
             (property.contains("oneOf") &&
              property.dump().find("until complete") != std::string::npos);
    case FieldType::cell:
      return ref == "#/$defs/cell";
    case FieldType::text:
      return t == "string" || property.contains("enum") || property.contains("const");
    case FieldType::path:
      return t == "array";
  }
  return false;
}

template <class Record>
void check_types(const Json& properties, FieldTable<Record> table) {
  for (const auto& field : table) {
    CAPTURE(field.name);
    REQUIRE(properties.contains(std::string(field.name)));
    CHECK(agrees(properties[std::string(field.name)], field.type));
  }
}

// The `then` branch of the trace schema's event for `kind`.
const Json& kind_properties(const Json& trace, const std::string& kind) {
  for (const Json& branch : trace["$defs"]["event"]["allOf"])
    if (branch["if"]["properties"]["kind"]["const"] == kind) return branch["then"]["properties"];
  FAIL("the trace schema has no branch for kind " << kind);
  static const Json none;
  return none;
}

}  // namespace

TEST_CASE("every trace record kind's schema properties are exactly its field tables") {
  const Json trace = schema("trace.schema.json");
  const Json& common = trace["$defs"]["event"]["properties"];
  CHECK(keys(common) == names(trace_event_fields()));
  check_types(common, trace_event_fields());
  const Names all = names(trace_event_fields());
  const Json& slice = kind_properties(trace, "slice_end");
  CHECK(keys(slice) == all + names(path_slice_end_fields()) + names(tour_slice_end_fields()));
  check_types(slice, path_slice_end_fields());
  check_types(slice, tour_slice_end_fields());
  const Json& depart = kind_properties(trace, "depart");
  CHECK(keys(depart) == all + names(departure_fields()));
  check_types(depart, departure_fields());
  const Json& move = kind_properties(trace, "move");
  CHECK(keys(move) == all + names(move_fields()));
  check_types(move, move_fields());
  const Json& arrival = kind_properties(trace, "arrival");
  CHECK(keys(arrival) == all + names(arrival_fields()));
  check_types(arrival, arrival_fields());
}

TEST_CASE("the run schema's leg properties are exactly the leg record's table") {
  const Json run = schema("run.schema.json");
  const Json& legs = run["properties"]["simulation"]["properties"]["legs"]["items"];
  CHECK(keys(legs["properties"]) == names(leg_record_fields()));
  check_types(legs["properties"], leg_record_fields());
}

// Every NAME the page reads as e.NAME, ev.NAME, mv.NAME or rec.NAME, each a
// whole word (the regex \b(?:e|ev|mv|rec)\.([A-Za-z_]+)\b, scanned by hand:
// g++ 12 warns falsely inside std::regex under the sanitizers).
namespace {

std::vector<std::string> record_reads(const std::string& page) {
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  const auto letter = [](char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
  };
  std::vector<std::string> reads;
  for (std::size_t i = 0; i < page.size(); ++i) {
    if (i > 0 && word(page[i - 1])) continue;
    for (const std::string_view record : {"e.", "ev.", "mv.", "rec."}) {
      if (page.compare(i, record.size(), record) != 0) continue;
      const std::size_t begin = i + record.size();
      std::size_t end = begin;
      while (end < page.size() && letter(page[end])) ++end;
      if (end > begin && (end == page.size() || !word(page[end])))
        reads.push_back(page.substr(begin, end - begin));
    }
  }
  return reads;
}

}  // namespace

TEST_CASE("every trace field the replay page reads is a field of a trace table") {
  const std::string page = read("tools/runs/replay_page.html");
  // Records are read as e.NAME (E's events), ev.NAME, mv.NAME and rec.NAME;
  // `e` is also the DOM event of the page's listeners, whose members these are.
  const Names dom{"target", "key", "preventDefault", "deltaY", "clientX", "clientY"};
  const Names fields = names(trace_event_fields()) + names(path_slice_end_fields()) +
                       names(tour_slice_end_fields()) + names(departure_fields()) +
                       names(move_fields()) + names(arrival_fields());
  std::size_t reads = 0;
  for (const std::string& name : record_reads(page)) {
    if (dom.contains(name)) continue;
    CAPTURE(name);
    CHECK(fields.contains(name));
    ++reads;
  }
  CHECK(reads >= 15);  // the page reads its records this way; a rewrite must keep the test honest
}

TEST_CASE("a table's field types match the values its accessors return") {
  const auto type_of = [](const FieldValue& v) -> int { return static_cast<int>(v.index()); };
  const auto expected = [](FieldType t) -> int {
    switch (t) {
      case FieldType::flag:
        return 1;
      case FieldType::integer:
        return 2;
      case FieldType::count:
        return 3;
      case FieldType::number:
      case FieldType::allotment:
        return 4;
      case FieldType::cell:
        return 5;
      case FieldType::text:
        return 6;
      case FieldType::path:
        return 7;
    }
    return -1;
  };
  for (const auto& f : leg_record_fields()) CHECK(type_of(f.get(LegRecord{})) == expected(f.type));
  const TraceEvent event;
  for (const auto& f : trace_event_fields()) CHECK(type_of(f.get(event)) == expected(f.type));
  PathSliceEnd path;
  path.predicted_completion = 1.0;
  for (const auto& f : path_slice_end_fields()) CHECK(type_of(f.get(path)) == expected(f.type));
  TourSliceEnd tour;
  tour.predicted_completion = 1.0;
  for (const auto& f : tour_slice_end_fields()) CHECK(type_of(f.get(tour)) == expected(f.type));
  for (const auto& f : departure_fields()) CHECK(type_of(f.get(Departure{})) == expected(f.type));
  Move move;
  move.predicted_completion = 1.0;
  for (const auto& f : move_fields()) CHECK(type_of(f.get(move)) == expected(f.type));
  for (const auto& f : arrival_fields()) CHECK(type_of(f.get(Arrival{})) == expected(f.type));
}

TEST_CASE("a trial record reads back from its text field by field, and names the CSV's columns") {
  std::vector<TrialRecord> records(2);
  double x = 0.1;
  for (TrialRecord& r : records)
    for (const TrialField& f : trial_record_fields()) {
      f.at(r) = x;
      x = x * 3.7 + 1.0 / 3;  // distinct values, most with long expansions
    }
  const std::string text = trial_records_text(records);
  const std::vector<TrialRecord> back = parse_trial_records(text, 2);
  for (std::size_t i = 0; i < 2; ++i)
    for (const TrialField& f : trial_record_fields()) {
      CAPTURE(f.name);
      CHECK(f.value(back[i]) == f.value(records[i]));
    }
  CHECK_THROWS_AS(parse_trial_records(text, 3), std::invalid_argument);
  Names unique;
  for (const TrialField& f : trial_record_fields())
    CHECK(unique.insert(std::string(f.name)).second);
  CHECK(comparison_csv_columns() == kComparisonCsvColumns);
}

}  // namespace courier
