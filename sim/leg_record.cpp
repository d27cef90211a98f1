#include "sim/leg_record.hpp"

#include <array>

namespace courier {

FieldTable<LegRecord> leg_record_fields() {
  using F = RecordField<LegRecord>;
  using L = const LegRecord&;
  static constexpr std::array kFields{
      F{"from", FieldType::cell, [](L l) -> FieldValue { return l.from; }},
      F{"to", FieldType::cell, [](L l) -> FieldValue { return l.to; }},
      F{"distance", FieldType::integer, [](L l) -> FieldValue { return l.distance; }},
      F{"scheduled_deliberation", FieldType::allotment,
        [](L l) -> FieldValue { return l.scheduled_allotment; }},
      F{"realised_deliberation", FieldType::number,
        [](L l) -> FieldValue { return l.realised_deliberation(); }},
      F{"expansions", FieldType::count, [](L l) -> FieldValue { return l.expansions; }},
      F{"path_complete", FieldType::flag, [](L l) -> FieldValue { return l.path_complete; }},
      F{"planned_cells", FieldType::integer, [](L l) -> FieldValue { return l.planned_cells; }},
      F{"fallback_cells", FieldType::integer, [](L l) -> FieldValue { return l.fallback_cells; }},
      F{"predicted_begin", FieldType::number, [](L l) -> FieldValue { return l.predicted_begin; }},
      F{"predicted_end", FieldType::number, [](L l) -> FieldValue { return l.predicted_end; }},
      F{"begin", FieldType::number, [](L l) -> FieldValue { return l.begin; }},
      F{"end", FieldType::number, [](L l) -> FieldValue { return l.end; }},
  };
  return kFields;
}

}  // namespace courier
