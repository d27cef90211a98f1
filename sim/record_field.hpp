// RecordField: one field of a record (a leg record, a trace event, a trial
// record), named once, with its type and how to read it. Each record lists
// its fields in one table, and every writer walks that table: the JSON of
// `run --json` and `--trace`, compare's CSV, Python's NumPy columns; the
// JSON Schemas in docs/schemas are tested against the same tables
// (tests/runs/record_fields_test.cpp). A field added to a table reaches
// every writer at once.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sim/grid.hpp"

namespace courier {

// What a field holds: the writers that need a type before any value (a
// NumPy column's dtype, a schema's type) read it here.
enum class FieldType {
  flag,       // bool
  integer,    // int
  count,      // std::uint64_t, >= 0
  number,     // double
  allotment,  // double seconds, infinite for "until complete"
  cell,       // Cell, [x, y]
  text,       // std::string
  path,       // std::vector<Cell>
};

// A field's value; std::monostate: the field is absent from this record
// (an optional one, such as a closed-loop decision's prediction).
using FieldValue = std::variant<std::monostate, bool, int, std::uint64_t, double, Cell, std::string,
                                std::vector<Cell>>;

template <class Record>
struct RecordField {
  std::string_view name;
  FieldType type;
  FieldValue (*get)(const Record&);
};

// A record's table, in the order its writers print the fields.
template <class Record>
using FieldTable = std::span<const RecordField<Record>>;

}  // namespace courier
