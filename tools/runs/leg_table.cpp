#include "tools/runs/leg_table.hpp"

#include "tools/io/record_writer.hpp"

namespace courier {

// The leg record's fields in table order (sim/leg_record.hpp), a cell as
// NAME_x,NAME_y.
std::string leg_table_csv(const PreparedRun& run) {
  std::string out = "leg";
  for (const RecordField<LegRecord>& field : leg_record_fields()) {
    const std::string name(field.name);
    out += field.type == FieldType::cell ? "," + name + "_x," + name + "_y" : "," + name;
  }
  out += '\n';
  int i = 1;
  for (const LegRecord& leg : run.execution->legs()) {
    out += std::to_string(i++);
    for (const RecordField<LegRecord>& field : leg_record_fields()) {
      const FieldValue value = field.get(leg);
      if (const Cell* c = std::get_if<Cell>(&value))
        out += "," + std::to_string(c->x) + "," + std::to_string(c->y);
      else
        out += "," + field_csv(value, field.type);
    }
    out += '\n';
  }
  return out;
}

}  // namespace courier
