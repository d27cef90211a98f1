// Writing records by their field tables (sim/record_field.hpp): one value as
// JSON or as CSV text, and a record's table appended to a JSON object. The
// JSON of `run --json`'s legs and of `--trace`, the leg table's CSV and
// compare's CSV all go through here, so a field prints the same everywhere:
// an allotment that is infinite as "until complete", a number in the
// shortest form that reads back to the same double.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <variant>

#include "sim/record_field.hpp"
#include "tools/io/json.hpp"

namespace courier {

inline Json field_json(const FieldValue& value, FieldType type) {
  return std::visit(
      [type](const auto& v) -> Json {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::monostate>) {
          return nullptr;
        } else if constexpr (std::is_same_v<V, Cell>) {
          return to_json(v);
        } else if constexpr (std::is_same_v<V, std::vector<Cell>>) {
          Json cells = Json::array();
          for (const Cell& c : v) cells.push_back(to_json(c));
          return cells;
        } else if constexpr (std::is_same_v<V, double>) {
          if (type == FieldType::allotment && std::isinf(v)) return "until complete";
          return v;
        } else {
          return v;
        }
      },
      value);
}

// The CSV text of a value that is not a cell or a path (those take more than
// one column): a flag as 0 or 1.
inline std::string field_csv(const FieldValue& value, FieldType type) {
  return std::visit(
      [type](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, bool>) {
          return v ? "1" : "0";
        } else if constexpr (std::is_same_v<V, double>) {
          if (type == FieldType::allotment && std::isinf(v)) return "until complete";
          return fmt::format("{}", v);
        } else if constexpr (std::is_same_v<V, int> || std::is_same_v<V, std::uint64_t>) {
          return fmt::format("{}", v);
        } else if constexpr (std::is_same_v<V, std::string>) {
          return v;
        } else {
          return "";
        }
      },
      value);
}

// Appends every field of `record` that is present to `object`, in table order.
template <class Record>
void append_fields(Json& object, FieldTable<Record> table, const Record& record) {
  for (const RecordField<Record>& field : table) {
    const FieldValue value = field.get(record);
    if (!std::holds_alternative<std::monostate>(value))
      object[std::string(field.name)] = field_json(value, field.type);
  }
}

}  // namespace courier
